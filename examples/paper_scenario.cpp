// SPDX-License-Identifier: BSD-3-Clause
// Plans a paper scenario through the library API with OMPL's SimpleSetup and RRT-Connect, on twinmcs's
// stick-pair state space, exact validity checker and certified motion validator, and prints the plan.
//   example_paper_scenario [--scenario SCENARIO.yaml] [--time-limit S]   (or both in order; --help for more)
#include "ExampleCommandLine.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioSetup.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

namespace og = ompl::geometric;

int main(int argc, char **argv)
{
    namespace ex = twinmcs::examples;
    const std::string name = "example_paper_scenario";
    std::string path = "scenarios/paper-static-10.yaml";
    double timeLimit = 10.0;
    ex::po::options_description options("options");
    options.add_options()("scenario", ex::po::value(&path)->default_value(path)->value_name("FILE"),
                          "scenario file")(
        "time-limit", ex::po::value(&timeLimit)->default_value(timeLimit)->value_name("S"), "time limit, s (> 0)");
    ex::po::positional_options_description positional;
    positional.add("scenario", 1).add("time-limit", 1);
    ex::po::variables_map vm;
    if (const auto status = ex::parseExampleCommandLine(
            argc, argv, name, "Plans a scenario with OMPL's SimpleSetup and RRT-Connect, and prints the plan.",
            options, positional, vm))
        return *status;
    if (!(std::isfinite(timeLimit) && timeLimit > 0.0))
        return ex::refuse(name, "time-limit", "must be positive, got " + ex::text(timeLimit));
    ompl::RNG::setSeed(5);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const twinmcs::Scenario scenario = twinmcs::loadScenario(path);
        const twinmcs::ScenarioSetup setup(scenario);

        og::SimpleSetup ss(setup.spaceInformation());
        ss.setStartAndGoalStates(setup.startState(), setup.goalState(), scenario.goalTolerance());
        ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
        const ompl::base::PlannerStatus status = ss.solve(timeLimit);
        std::cout << scenario.name() << ": " << status.asString() << "\n";
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
            return ex::kExitFailure;
        ss.simplifySolution();

        const twinmcs::Plan plan = setup.makePlan(ss.getSolutionPath(), "rrtconnect", 5, ss.getLastPlanComputationTime());
        std::cout << twinmcs::writePlanJson(plan) << "\n";
        return ex::kExitOk;
    }
    catch (const std::exception &e)
    {
        std::cerr << name << ": " << e.what() << "\n";
        return ex::kExitUsage;
    }
}
