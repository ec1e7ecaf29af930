// SPDX-License-Identifier: BSD-3-Clause
// Plans a paper scenario through the library API with OMPL's SimpleSetup and RRT-Connect, on twinmcs's
// stick-pair state space, exact validity checker and certified motion validator, and prints the plan.
//   example_paper_scenario [SCENARIO.yaml] [TIME_LIMIT_S]
#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioSetup.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>

namespace og = ompl::geometric;

int main(int argc, char **argv)
{
    const std::string path = argc > 1 ? argv[1] : "scenarios/paper-static-10.yaml";
    const double timeLimit = argc > 2 ? std::stod(argv[2]) : 10.0;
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
            return 1;
        ss.simplifySolution();

        const twinmcs::Plan plan = setup.makePlan(ss.getSolutionPath(), "rrtconnect", 5, ss.getLastPlanComputationTime());
        std::cout << twinmcs::writePlanJson(plan) << "\n";
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "example_paper_scenario: " << e.what() << "\n";
        return 2;
    }
}
