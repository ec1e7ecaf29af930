// SPDX-License-Identifier: BSD-3-Clause
// How often do simplified RRT-Connect paths collide between their states when motions are checked OMPL's
// default way (DiscreteMotionValidator at the space's default resolution) instead of by
// CertifiedMotionValidator? Both runs use the same exact state validity checker; every path is judged by
// the independent PlanValidator (the checker behind `twinmcs validate`).
//   build/bench/discrete_vs_certified [RUNS_PER_SCENARIO=25]      (from the repository root)
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>
#include <string>

namespace
{
    using namespace twinmcs;

    // Plans once with RRT-Connect and simplifies; returns 1 if the path collides somewhere, 0 if it is
    // valid, -1 if there was no exact path.
    int collidingRun(const ScenarioSetup &setup, const PlanValidator &validator)
    {
        const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();
        auto planner = std::make_shared<ompl::geometric::RRTConnect>(si);
        auto pdef = setup.makeProblemDefinition();
        planner->setProblemDefinition(pdef);
        planner->setup();
        if (planner->solve(ompl::base::timedPlannerTerminationCondition(10.0)) !=
            ompl::base::PlannerStatus::EXACT_SOLUTION)
            return -1;
        auto &path = static_cast<ompl::geometric::PathGeometric &>(*pdef->getSolutionPath());
        ompl::geometric::PathSimplifier(si, pdef->getGoal()).simplify(path, 10.0);
        return validator.validate(setup.makePlan(path, "rrtconnect", 0, 0.0)).empty() ? 0 : 1;
    }
}  // namespace

int main(int argc, char **argv)
{
    const int runs = argc > 1 ? std::stoi(argv[1]) : 25;
    ompl::RNG::setSeed(2024);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::cout << "| scenario | motion validator | exact paths | colliding after simplification |\n|---|---|---|---|\n";
    for (const std::string name : {"paper-static-8", "paper-static-10", "paper-static-12", "paper-static-15",
                                   "narrow-gap", "concave-trap"})
    {
        const Scenario scenario = loadScenario("scenarios/" + name + ".yaml");
        const PlanValidator validator(scenario);
        for (const bool certified : {false, true})
        {
            const ScenarioSetup setup(scenario);
            const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();
            if (!certified)
            {
                si->setMotionValidator(std::make_shared<ompl::base::DiscreteMotionValidator>(si));
                si->setup();
            }
            int exact = 0, colliding = 0;
            for (int k = 0; k < runs; ++k)
            {
                const int result = collidingRun(setup, validator);
                exact += result >= 0 ? 1 : 0;
                colliding += result > 0 ? 1 : 0;
            }
            std::cout << "| " << name << " | " << (certified ? "certified" : "OMPL discrete (default resolution)")
                      << " | " << exact << "/" << runs << " | " << colliding << " |\n";
        }
    }
    return 0;
}
