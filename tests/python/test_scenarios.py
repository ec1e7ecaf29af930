# SPDX-License-Identifier: BSD-3-Clause
"""twinmcs.load_scenario / parse_scenario: the values of a scenario file, and the CLI's messages for bad ones."""
import pathlib

import numpy as np
import pytest

import twinmcs


def test_a_paper_scenario_reads_as_its_file_says(paper_static):
    s = paper_static
    assert s.name == "paper-static-10"
    assert s.pairs == ["pair1", "pair2"]
    assert s.bounds == (0.0, 0.0, 550.0, 400.0)
    assert len(s.obstacles) == 10
    assert not s.has_moving_obstacles
    assert s.start("pair1") == (40.0, 60.0, 60.0, 60.0)
    assert s.robot_radius > 0 and s.stick_length > 0 and s.max_speed > 0
    with pytest.raises(KeyError, match="no pair 'pair9'"):
        s.goal("pair9")


def test_obstacles_expose_their_shape():
    s = twinmcs.parse_scenario(
        """
name: shapes
world: {bounds: [0, 0, 200, 100]}
robot: {radius: 5}
stick: {length: 20, width: 2}
obstacles:
  - {type: circle, center: [50, 50], radius: 10}
  - {type: rectangle, center: [100, 50], size: [20, 10], angle: 0.5}
  - {type: polygon, points: [[150, 40], [170, 40], [160, 60]], motion: {type: linear, velocity: [1, 0]}}
pairs:
  - {name: a, start: {i: [10, 10], j: [30, 10]}, goal: {i: [10, 90], j: [30, 90]}}
"""
    )
    circle, rectangle, polygon = s.obstacles
    assert (circle.shape, circle.center, circle.radius, circle.moving) == ("circle", (50.0, 50.0), 10.0, False)
    assert (rectangle.shape, rectangle.size, rectangle.angle) == ("rectangle", (20.0, 10.0), 0.5)
    assert polygon.shape == "polygon" and polygon.moving
    assert isinstance(polygon.outline, np.ndarray) and polygon.outline.shape == (3, 2)
    assert s.has_moving_obstacles


@pytest.mark.parametrize(
    "bad", sorted(p.name for p in pathlib.Path("tests/data/bad").iterdir() if p.suffix in (".yaml", ".json"))[:12]
)
def test_a_bad_file_raises_value_error_with_the_cli_message(bad, cli):
    path = f"tests/data/bad/{bad}"
    with pytest.raises(ValueError) as raised:
        twinmcs.load_scenario(path)
    message = str(raised.value)
    assert message.startswith(path), message
    result = cli("plan", path, "--planner", "rrtconnect")
    assert result.returncode == 2
    assert message in result.stderr, (message, result.stderr)


def test_parse_scenario_names_its_source_in_messages():
    with pytest.raises(ValueError, match=r"^my-text: .*name"):
        twinmcs.parse_scenario("world: {bounds: [0, 0, 1, 1]}", "my-text")
