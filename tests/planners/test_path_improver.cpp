// SPDX-License-Identifier: BSD-3-Clause
// PathImprover: certified anytime shortening of a path counted in steps, on a plain OMPL space (R^2 round a
// disc) and through the step-wise planners on a paper scenario (the final path no longer than the first, valid
// by PlanValidator, the independent checker behind `twinmcs validate`).
#define BOOST_TEST_MODULE path_improver
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PathImprover.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace twinmcs;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Quiet
    {
        Quiet()
        {
            ompl::RNG::setSeed(11);
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        }
    };
    const Quiet quiet;

    /** R^2 on [0, 100]^2 with a disc of radius 20 at (50, 50) in the way. */
    ob::SpaceInformationPtr discWorld()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 100.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *s) {
            const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
            return std::hypot(v->values[0] - 50.0, v->values[1] - 50.0) > 20.0;
        });
        si->setStateValidityCheckingResolution(0.002);
        si->setup();
        return si;
    }

    og::PathGeometric pathThrough(const ob::SpaceInformationPtr &si, const std::vector<std::array<double, 2>> &points)
    {
        og::PathGeometric path(si);
        ob::ScopedState<ob::RealVectorStateSpace> s(si->getStateSpace());
        for (const auto &p : points)
        {
            s[0] = p[0];
            s[1] = p[1];
            path.append(s.get());
        }
        return path;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(cut_into_steps_splits_segments_evenly)
{
    const ob::SpaceInformationPtr si = discWorld();
    og::PathGeometric path = pathThrough(si, {{5.0, 5.0}, {5.0, 100.0}});
    PathImprover::cutIntoSteps(si, path, 20.0);
    // 95 over at most 20 a step: 5 steps of 19.
    BOOST_TEST_REQUIRE(path.getStateCount() == 6u);
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
        BOOST_TEST(si->distance(path.getState(i - 1), path.getState(i)) == 19.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(improve_shortens_round_the_disc_and_stays_valid)
{
    const ob::SpaceInformationPtr si = discWorld();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    // Up the left side and along the top: 160 long; the straight line from corner to corner crosses the disc.
    og::PathGeometric path = pathThrough(si, {{10.0, 10.0}, {10.0, 90.0}, {90.0, 90.0}});
    PathImprover::cutIntoSteps(si, path, 10.0);
    const double first = path.length();
    const PathImprover improver(si, objective, 10.0);
    ompl::RNG rng(5);
    std::vector<double> reported;
    const unsigned int found =
        improver.improve(path, ob::timedPlannerTerminationCondition(10.0), 3, rng,
                         [&](const og::PathGeometric &better, ob::Cost cost) {
                             BOOST_TEST(better.length() == cost.value(), boost::test_tools::tolerance(1e-9));
                             reported.push_back(cost.value());
                         });
    BOOST_TEST(found >= 1u);
    BOOST_TEST(reported.size() == found);
    for (std::size_t i = 1; i < reported.size(); ++i)
        BOOST_TEST(reported[i] < reported[i - 1]);
    BOOST_TEST(path.length() < first);
    BOOST_TEST(path.length() > std::hypot(80.0, 80.0));
    BOOST_TEST(path.check());
    // The ends stay, and no step is longer than the step.
    const auto *a = path.getState(0)->as<ob::RealVectorStateSpace::StateType>();
    const auto *b = path.getStates().back()->as<ob::RealVectorStateSpace::StateType>();
    BOOST_TEST(a->values[0] == 10.0);
    BOOST_TEST(a->values[1] == 10.0);
    BOOST_TEST(b->values[0] == 90.0);
    BOOST_TEST(b->values[1] == 90.0);
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
        BOOST_TEST(si->distance(path.getState(i - 1), path.getState(i)) <= 10.0 + 1e-9);
}

BOOST_AUTO_TEST_CASE(a_satisfied_objective_or_a_fired_condition_stops_it_at_once)
{
    const ob::SpaceInformationPtr si = discWorld();
    og::PathGeometric path = pathThrough(si, {{10.0, 10.0}, {10.0, 90.0}, {90.0, 90.0}});
    auto satisfied = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    satisfied->setCostThreshold(ob::Cost(1000.0));
    ompl::RNG rng(5);
    BOOST_TEST(PathImprover(si, satisfied, 10.0).improve(path, ob::timedPlannerTerminationCondition(10.0), 3, rng, {}) ==
               0u);
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    BOOST_TEST(PathImprover(si, objective, 10.0).improve(path, ob::PlannerTerminationCondition([] { return true; }), 3,
                                                         rng, {}) == 0u);
    BOOST_TEST(path.getStateCount() == 3u);
}

BOOST_AUTO_TEST_CASE(the_same_generator_seed_gives_the_same_path)
{
    const ob::SpaceInformationPtr si = discWorld();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const PathImprover improver(si, objective, 10.0);
    std::vector<og::PathGeometric> paths;
    for (int run = 0; run < 2; ++run)
    {
        og::PathGeometric path = pathThrough(si, {{10.0, 10.0}, {10.0, 90.0}, {90.0, 90.0}});
        ompl::RNG rng(17);
        improver.improve(path, ob::timedPlannerTerminationCondition(10.0), 3, rng, {});
        paths.push_back(path);
    }
    BOOST_TEST_REQUIRE(paths[0].getStateCount() == paths[1].getStateCount());
    for (std::size_t i = 0; i < paths[0].getStateCount(); ++i)
        BOOST_TEST(si->distance(paths[0].getState(i), paths[1].getState(i)) == 0.0);
}

BOOST_AUTO_TEST_CASE(the_constructor_refuses_bad_arguments)
{
    const ob::SpaceInformationPtr si = discWorld();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    BOOST_CHECK_THROW(PathImprover(nullptr, objective, 1.0), ompl::Exception);
    BOOST_CHECK_THROW(PathImprover(si, nullptr, 1.0), ompl::Exception);
    BOOST_CHECK_EXCEPTION(PathImprover(si, objective, -2.0), ompl::Exception, [](const ompl::Exception &e) {
        return std::string(e.what()).find("-2") != std::string::npos;
    });
}

BOOST_AUTO_TEST_CASE(anytime_step_wise_planners_end_no_longer_than_their_first_path)
{
    const ScenarioSetup setup(loadScenario("scenarios/paper-static-10.yaml"));
    const PlanValidator validator(setup.scenario());
    for (const std::string name : {"twin-mcs", "sda"})
    {
        const ob::PlannerPtr planner = PlannerRegistry::builtIn().find(name).make(setup.spaceInformation());
        const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(setup.spaceInformation());
        pdef->setOptimizationObjective(objective);
        std::vector<double> costs;
        pdef->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &cost) {
                costs.push_back(cost.value());
            });
        planner->setProblemDefinition(pdef);
        BOOST_TEST_REQUIRE(planner->getSpecs().optimizingPaths, name);
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(120.0));
        BOOST_TEST_REQUIRE((status == ob::PlannerStatus::EXACT_SOLUTION), name << ": " << status.asString());
        const auto *stepwise = dynamic_cast<const StepwisePlanner *>(planner.get());
        BOOST_TEST_REQUIRE(stepwise != nullptr);
        // The first exact path, then each better one, in falling cost; the solution is the last.
        BOOST_TEST_REQUIRE(costs.size() == stepwise->getImprovementCount() + 1, name);
        BOOST_TEST(stepwise->getImprovementCount() >= 1u, name);
        for (std::size_t i = 1; i < costs.size(); ++i)
            BOOST_TEST(costs[i] < costs[i - 1], name << " report " << i);
        const auto &path = *pdef->getSolutionPath()->as<og::PathGeometric>();
        BOOST_TEST(path.length() == costs.back(), boost::test_tools::tolerance(1e-9));
        BOOST_TEST(stepwise->getBestCost() == costs.back(), boost::test_tools::tolerance(1e-9));
        const Plan plan = setup.makePlan(path, name, 11, 0.0);
        BOOST_TEST((plan.status == PlanStatus::Exact), name);
        for (const Violation &v : validator.validate(plan))
            BOOST_TEST(false, name << ": " << v.what);
        // Without it, one exact path and no improvement.
        BOOST_TEST_REQUIRE(planner->params().setParam("anytime", "0"));
        BOOST_TEST(!planner->getSpecs().optimizingPaths);
        costs.clear();
        planner->clear();
        pdef->clearSolutionPaths();
        BOOST_TEST((planner->solve(ob::timedPlannerTerminationCondition(120.0)) == ob::PlannerStatus::EXACT_SOLUTION));
        BOOST_TEST(costs.size() == 1u, name);
        BOOST_TEST(stepwise->getImprovementCount() == 0u, name);
    }
}
