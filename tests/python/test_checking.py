# SPDX-License-Identifier: BSD-3-Clause
"""twinmcs.validate (the checker of 'twinmcs validate'), twinmcs.render and twinmcs.Setup."""
import json

import pytest

import twinmcs


@pytest.fixture(scope="module")
def planned(paper_static):
    return twinmcs.plan(paper_static, planner="rrtconnect", seed=1, time_limit=30.0)


def test_a_plan_that_breaks_the_rules_is_reported_as_the_cli_reports_it(paper_static, planned, tmp_path, cli):
    document = json.loads(planned.to_json())
    # pair1 jumps to the far corner at once: faster than the robots can go, and through obstacles.
    first = document["pairs"][0]["waypoints"]
    first.insert(1, [first[0][0] + 0.01, 500.0, 350.0, 520.0, 350.0])
    for k in range(2, len(first)):
        first[k][0] += 0.01
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(document))
    bad = twinmcs.load_plan(str(path))
    result = twinmcs.validate(paper_static, bad)
    assert not result.valid and not result
    assert result.violations and all(v.what for v in result.violations)
    assert any(v.pair == "pair1" for v in result.violations)
    printed = cli("validate", "scenarios/paper-static-10.yaml", str(path))
    assert printed.returncode == 1
    assert [f"{path}: {v.what}" for v in result.violations] == printed.stdout.splitlines()


def test_a_plan_for_another_scenario_is_invalid(planned):
    other = twinmcs.load_scenario("scenarios/open.yaml")
    assert not twinmcs.validate(other, planned).valid


def test_render_writes_png_and_svg(paper_static, planned, tmp_path):
    png, svg = tmp_path / "plan.png", tmp_path / "world.svg"
    twinmcs.render(paper_static, planned, str(png))
    twinmcs.render(paper_static, None, str(svg), scale=1.0, time=2.0)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "<svg" in svg.read_text()
    with pytest.raises(ValueError, match=r"\.gif"):
        twinmcs.render(paper_static, planned, str(tmp_path / "plan.gif"))
    assert not (tmp_path / "plan.gif").exists()


def test_setup_checks_states_and_motions_as_the_planners_do(paper_static, paper_dynamic):
    setup = twinmcs.Setup(paper_static)
    assert not setup.timed and setup.dimension == 8
    start, goal = setup.start(), setup.goal()
    assert start[0] == pytest.approx(paper_static.start("pair1"))
    assert setup.is_valid(start) and setup.is_valid(goal)
    # The two pairs on top of each other, and a stick stretched past its length, are not valid.
    assert not setup.is_valid([start[0], start[0]])
    x, y = start[0][0], start[0][1]
    assert not setup.is_valid([(x, y, x + 3 * paper_static.stick_length, y), start[1]])
    # Straight from start to goal crosses the obstacles; a tiny move away from the start does not.
    assert not setup.check_motion(start, 0.0, goal, 0.0)
    nudged = [(a + 0.5, b, c + 0.5, d) for a, b, c, d in start]
    assert setup.check_motion(start, 0.0, nudged, 0.0)
    with pytest.raises(ValueError, match="has 2 pair"):
        setup.is_valid([start[0]])
    timed = twinmcs.Setup(paper_dynamic)
    assert timed.timed and timed.horizon > 0 and timed.dimension == 9
