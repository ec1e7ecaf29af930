// SPDX-License-Identifier: BSD-3-Clause
// A downstream program: builds a one-pair scenario in code, plans it with OMPL's RRT-Connect through
// twinmcs's space, checkers and certified motion validator, and exits 0 if the path reaches the goal.
#include <twinmcs/planners/ScenarioSetup.h>

#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>

int main()
{
    ompl::RNG::setSeed(3);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    using twinmcs::Vec2;
    const twinmcs::Scenario scenario(
        "consumer", twinmcs::WorldBounds(0, 0, 200, 100), twinmcs::RobotSpec(5), twinmcs::StickSpec(20, 10), 2.0,
        {twinmcs::Obstacle::circle(Vec2(100, 50), 20)},
        {twinmcs::PairSpec("pair1", {Vec2(20, 50), Vec2(40, 50)}, {Vec2(160, 50), Vec2(180, 50)})});
    const twinmcs::ScenarioSetup setup(scenario);
    const ompl::base::PlannerPtr planner = std::make_shared<ompl::geometric::RRTConnect>(setup.spaceInformation());
    planner->setProblemDefinition(setup.makeProblemDefinition());
    planner->setup();
    const ompl::base::PlannerStatus status = planner->solve(10.0);
    std::cout << "consumer: " << status.asString() << "\n";
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
