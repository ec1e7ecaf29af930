# SPDX-License-Identifier: BSD-3-Clause
"""twinmcs: motion planning for robot pairs that carry a stick between them.

Load a scenario, plan it with Twin-MCS or any of OMPL's planners, validate the plan with the independent
checker and draw it::

    import twinmcs
    scenario = twinmcs.load_scenario("scenarios/paper-static-10.yaml")
    plan = twinmcs.plan(scenario, planner="twin-mcs", seed=1, time_limit=10.0)
    assert twinmcs.validate(scenario, plan).valid
    twinmcs.render(scenario, plan, "plan.png")

The file formats are those of the command-line tool (docs/formats.md).
"""
from ._twinmcs import (  # noqa: F401
    Obstacle,
    Plan,
    PlanPair,
    Scenario,
    Setup,
    Validation,
    Violation,
    __version__,
    load_plan,
    load_scenario,
    parse_scenario,
    plan,
    planner_params,
    planners,
    render,
    set_log_level,
    validate,
)

__all__ = [
    "Obstacle", "Plan", "PlanPair", "Scenario", "Setup", "Validation", "Violation", "__version__",
    "load_plan", "load_scenario", "parse_scenario", "plan", "planner_params", "planners", "render",
    "set_log_level", "validate",
]
