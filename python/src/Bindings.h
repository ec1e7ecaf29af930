// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pybind11/pybind11.h>

namespace twinmcs
{
    /** Adds Scenario, Obstacle, load_scenario and parse_scenario to the module. */
    void bindScenario(pybind11::module_ &m);
    /** Adds Plan, PlanPair, load_plan, plan, planners and planner_params to the module. */
    void bindPlanning(pybind11::module_ &m);
    /** Adds Violation, Validation, validate and render to the module. */
    void bindChecking(pybind11::module_ &m);
    /** Adds Setup, a scenario made ready for OMPL (its exact validity and certified motion checks). */
    void bindSetup(pybind11::module_ &m);
}  // namespace twinmcs
