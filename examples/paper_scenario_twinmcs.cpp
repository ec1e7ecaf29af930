// SPDX-License-Identifier: BSD-3-Clause
// Plans a paper scenario through the library API with OMPL's SimpleSetup and Twin-MCS, on twinmcs's
// stick-pair state spaces, exact validity checker and certified motion validator, and prints the plan
// with its metrics (steps, turns, path length, Eq. 16). The path is not simplified: its steps are the
// planner's.
//   example_paper_scenario_twinmcs [SCENARIO.yaml] [TIME_LIMIT_S] [SEED]
#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/TwinMCS.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>
#include <string>

namespace og = ompl::geometric;

int main(int argc, char **argv)
{
    const std::string path = argc > 1 ? argv[1] : "scenarios/paper-static-10.yaml";
    const double timeLimit = argc > 2 ? std::stod(argv[2]) : 10.0;
    const unsigned long seed = argc > 3 ? std::stoul(argv[3]) : 7;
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
            return 1;

        const twinmcs::Plan plan = setup.makePlan(ss.getSolutionPath(), "twin-mcs", seed, ss.getLastPlanComputationTime());
        std::cout << twinmcs::writePlanJson(plan) << "\n";
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "example_paper_scenario_twinmcs: " << e.what() << "\n";
        return 2;
    }
}
