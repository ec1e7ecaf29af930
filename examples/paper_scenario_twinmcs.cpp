// SPDX-License-Identifier: BSD-3-Clause
// Plans a paper scenario through the library API with OMPL's SimpleSetup and Twin-MCS, on twinmcs's
// stick-pair state spaces, exact validity checker and certified motion validator, and prints the plan
// with its metrics (steps, turns, path length, Eq. 16). The path is not simplified: its steps are the
// planner's.
//   example_paper_scenario_twinmcs [--scenario SCENARIO.yaml] [--time-limit S] [--seed N]   (or in that order)
#include "ExampleCommandLine.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/TwinMCS.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

namespace og = ompl::geometric;

int main(int argc, char **argv)
{
    namespace ex = twinmcs::examples;
    const std::string name = "example_paper_scenario_twinmcs";
    std::string path = "scenarios/paper-static-10.yaml";
    double timeLimit = 10.0;
    long long seed = 7;
    ex::po::options_description options("options");
    options.add_options()("scenario", ex::po::value(&path)->default_value(path)->value_name("FILE"),
                          "scenario file")(
        "time-limit", ex::po::value(&timeLimit)->default_value(timeLimit)->value_name("S"), "time limit, s (> 0)")(
        "seed", ex::po::value(&seed)->default_value(seed)->value_name("N"), "OMPL's random seed, 1 to 4294967295");
    ex::po::positional_options_description positional;
    positional.add("scenario", 1).add("time-limit", 1).add("seed", 1);
    ex::po::variables_map vm;
    if (const auto status = ex::parseExampleCommandLine(
            argc, argv, name,
            "Plans a scenario with OMPL's SimpleSetup and Twin-MCS, and prints the plan with its metrics.", options,
            positional, vm))
        return *status;
    if (!(std::isfinite(timeLimit) && timeLimit > 0.0))
        return ex::refuse(name, "time-limit", "must be positive, got " + ex::text(timeLimit));
    if (seed < 1 || seed > 4294967295LL)
        return ex::refuse(name, "seed", "must be 1 to 4294967295, got " + std::to_string(seed));
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const twinmcs::Scenario scenario = twinmcs::loadScenario(path);
        const twinmcs::ScenarioSetup setup(scenario);

        og::SimpleSetup ss(setup.spaceInformation());
        ss.setStartAndGoalStates(setup.startState(), setup.goalState(), scenario.goalTolerance());
        auto planner = std::make_shared<twinmcs::TwinMCS>(ss.getSpaceInformation());
        planner->params().setParam("step_size", "20");
        ss.setPlanner(planner);
        const ompl::base::PlannerStatus status = ss.solve(timeLimit);
        std::cout << scenario.name() << ": " << status.asString() << " after " << planner->getStepCount()
                  << " steps, " << planner->getEvaluationCount() << " fitness evaluations\n";
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
            return ex::kExitFailure;

        const twinmcs::Plan plan = setup.makePlan(ss.getSolutionPath(), "twin-mcs", static_cast<std::uint64_t>(seed),
                                                   ss.getLastPlanComputationTime());
        std::cout << twinmcs::writePlanJson(plan) << "\n";
        return ex::kExitOk;
    }
    catch (const std::exception &e)
    {
        std::cerr << name << ": " << e.what() << "\n";
        return ex::kExitUsage;
    }
}
