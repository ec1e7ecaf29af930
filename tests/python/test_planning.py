# SPDX-License-Identifier: BSD-3-Clause
"""twinmcs.plan and friends: the plans of the CLI, the same seed the same plan (also in parallel threads), the
GIL released while planning, and the caller's mistakes as ValueError."""
import json
import threading

import numpy as np
import pytest

import twinmcs


def test_planners_and_their_parameters_are_those_of_the_cli(cli):
    names = twinmcs.planners()
    assert {"twin-mcs", "rrtconnect", "rrtstar", "cs", "icfa", "abco", "sda"} <= set(names)
    listing = cli("planners").stdout
    assert [line.split()[0] for line in listing.splitlines() if not line.startswith(" ")] == names
    params = twinmcs.planner_params("RRTConnect")
    assert params["range"]["range"] == "0.:1.:10000."
    assert f"    range = {params['range']['default']}  (range 0.:1.:10000.)" in listing
    assert "step_size" in twinmcs.planner_params("twin-mcs")
    with pytest.raises(ValueError, match="unknown planner 'nope'"):
        twinmcs.planner_params("nope")


def test_a_plan_has_the_documented_shape(paper_static):
    plan = twinmcs.plan(paper_static, planner="twin-mcs", seed=1, time_limit=30.0)
    assert plan.status == "exact"
    assert (plan.planner, plan.seed, plan.scenario) == ("twin-mcs", 1, "paper-static-10")
    assert plan.planning_time > 0
    assert [p.name for p in plan.pairs] == ["pair1", "pair2"]
    for pair in plan.pairs:
        w = pair.waypoints
        assert isinstance(w, np.ndarray) and w.ndim == 2 and w.shape[1] == 5 and w.shape[0] >= 2
        assert w[0, 0] == 0.0 and np.all(np.diff(w[:, 0]) > 0)
        assert tuple(w[0, 1:]) == paper_static.start(pair.name)
    assert set(plan.metrics) == {"pair1", "pair2"}
    assert plan.metrics["pair1"]["path_length"] > 0
    assert twinmcs.validate(paper_static, plan).valid


def test_the_same_seed_gives_the_cli_plan(paper_static, cli, tmp_path):
    plan = twinmcs.plan(paper_static, planner="rrtconnect", seed=5, time_limit=30.0)
    out = tmp_path / "cli.json"
    result = cli("plan", "scenarios/paper-static-10.yaml", "--planner", "rrtconnect", "--seed", "5", "--out", str(out))
    assert result.returncode == 0, result.stderr
    from_cli = twinmcs.load_plan(str(out))
    assert [p.waypoints.tolist() for p in plan.pairs] == [p.waypoints.tolist() for p in from_cli.pairs]
    other = twinmcs.plan(paper_static, planner="rrtconnect", seed=6, time_limit=30.0)
    assert [p.waypoints.tolist() for p in other.pairs] != [p.waypoints.tolist() for p in plan.pairs]


def _waypoints(plan):
    return [p.waypoints.tolist() for p in plan.pairs]


def test_two_threads_planning_at_once_give_the_plans_of_one_thread(paper_static, paper_dynamic):
    jobs = [(paper_static, "twin-mcs"), (paper_static, "rrtconnect"), (paper_dynamic, "twin-mcs"),
            (paper_dynamic, "rrtconnect")]
    alone = [twinmcs.plan(s, planner=name, seed=3, time_limit=30.0) for s, name in jobs]
    for first in range(0, len(jobs), 2):
        together = [None, None]

        def run(k):
            s, name = jobs[first + k]
            together[k] = twinmcs.plan(s, planner=name, seed=3, time_limit=30.0)

        threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for k in range(2):
            assert together[k].status == alone[first + k].status == "exact"
            assert _waypoints(together[k]) == _waypoints(alone[first + k]), jobs[first + k][1]


def test_planning_releases_the_gil(paper_static):
    # RRT* runs 3000 iterations (a budget of work, not of time: the 600 s limit is a backstop); meanwhile this
    # thread keeps running Python only if the GIL is free.
    worker = threading.Thread(target=twinmcs.plan, args=(paper_static,),
                              kwargs={"planner": "rrtstar", "time_limit": 600.0, "iterations": 3000})
    loops = 0
    worker.start()
    while worker.is_alive():
        loops += 1
    worker.join()
    assert loops > 1000


def test_mistakes_raise_value_error_naming_the_value(paper_static):
    with pytest.raises(ValueError, match="unknown planner 'rrt-connect'"):
        twinmcs.plan(paper_static, planner="rrt-connect")
    with pytest.raises(ValueError, match="seed must be 0 to 2\\*\\*63 - 1, got -1"):
        twinmcs.plan(paper_static, seed=-1)
    with pytest.raises(ValueError, match="has no parameter 'rangee'"):
        twinmcs.plan(paper_static, planner="rrtconnect", params={"rangee": 5})
    with pytest.raises(ValueError, match="refused range=fast"):
        twinmcs.plan(paper_static, planner="rrtconnect", params={"range": "fast"})
    with pytest.raises(ValueError) as refused:
        twinmcs.plan(paper_static, planner="twin-mcs", params={"nests": 0})
    assert str(refused.value) == ("planner 'twin-mcs' refused nests=0: nestCount must be at least 3, given 0 "
                                  "(suggested range 3:1:1000)")
    with pytest.raises(ValueError, match="time limit must be finite and positive"):
        twinmcs.plan(paper_static, time_limit=0.0)
    with pytest.raises(TypeError, match=r"params\['range'\] must be"):
        twinmcs.plan(paper_static, planner="rrtconnect", params={"range": [1]})


def test_params_and_iterations_reach_the_planner(paper_static):
    a = twinmcs.plan(paper_static, planner="rrtstar", seed=2, time_limit=60.0, iterations=300,
                     params={"range": 40.0, "goal_bias": 0.1})
    b = twinmcs.plan(paper_static, planner="rrtstar", seed=2, time_limit=60.0, iterations=300,
                     params={"range": 40.0, "goal_bias": 0.1})
    c = twinmcs.plan(paper_static, planner="rrtstar", seed=2, time_limit=60.0, iterations=300,
                     params={"range": 80.0, "goal_bias": 0.1})
    assert _waypoints(a) == _waypoints(b)
    assert _waypoints(a) != _waypoints(c)


def test_save_and_load_round_trip(paper_static, tmp_path, cli):
    plan = twinmcs.plan(paper_static, planner="sda", seed=1, time_limit=30.0)
    path = tmp_path / "plan.json"
    plan.save(str(path))
    again = twinmcs.load_plan(str(path))
    assert again.status == plan.status and again.planner == "sda"
    assert _waypoints(again) == _waypoints(plan)
    assert json.loads(plan.to_json())["format"] == "twinmcs-plan/1"
    result = cli("validate", "scenarios/paper-static-10.yaml", str(path))
    assert result.returncode == 0 and "valid" in result.stdout, result.stdout + result.stderr
    with pytest.raises(ValueError, match="no-such.json"):
        twinmcs.load_plan(str(tmp_path / "no-such.json"))
