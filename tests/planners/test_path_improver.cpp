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
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/math/constants/constants.hpp>

#include <array>
#include <cstdint>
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

BOOST_AUTO_TEST_CASE(partial_shortcuts_straighten_one_component_and_keep_the_others)
{
    // Two points in R^2 as one compound state; point B must keep out of a disc of radius 20 at (50, 10).
    auto a = std::make_shared<ob::RealVectorStateSpace>(2), b = std::make_shared<ob::RealVectorStateSpace>(2);
    a->setBounds(-10.0, 110.0);
    b->setBounds(-10.0, 110.0);
    auto space = std::make_shared<ob::CompoundStateSpace>();
    space->addSubspace(a, 1.0);
    space->addSubspace(b, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *s) {
        const auto *pb = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1);
        return std::hypot(pb->values[0] - 50.0, pb->values[1] - 10.0) > 20.0;
    });
    si->setStateValidityCheckingResolution(0.001);
    si->setup();
    // A runs straight and evenly along y = 0; B goes up to (50, 60) and back down, 10 steps in all.
    og::PathGeometric path(si);
    ob::ScopedState<ob::CompoundStateSpace> s(space);
    for (int k = 0; k <= 10; ++k)
    {
        const double t = k / 10.0;
        s[0] = 100.0 * t;
        s[1] = 0.0;
        s[2] = 100.0 * t;
        s[3] = 10.0 + 50.0 * (1.0 - std::abs(2.0 * t - 1.0));
        path.append(s.get());
    }
    BOOST_TEST_REQUIRE(path.check());
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const double before = path.cost(objective).value();
    og::PathGeometric original(path);
    const PathImprover improver(si, objective, 100.0);
    ompl::RNG rng(3);
    bool changed = false;
    for (int round = 0; round < 20; ++round)
        changed = improver.partialShortcut(path, ob::plannerNonTerminatingCondition(), rng) || changed;
    BOOST_TEST(changed);
    BOOST_TEST(path.cost(objective).value() < before);
    BOOST_TEST(path.check());
    BOOST_TEST_REQUIRE(path.getStateCount() == original.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const auto *now = path.getState(i)->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0);
        const auto *was = original.getState(i)->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0);
        // A straight, even component is what an interpolation gives already: it never changes.
        BOOST_TEST(std::abs(now->values[0] - was->values[0]) < 1e-9);
        BOOST_TEST(std::abs(now->values[1] - was->values[1]) < 1e-9);
    }
    BOOST_TEST(si->distance(path.getState(0), original.getState(0)) == 0.0);
    BOOST_TEST(si->distance(path.getStates().back(), original.getStates().back()) == 0.0);
    // On a space that is not compound there is nothing to do.
    const ob::SpaceInformationPtr plain = discWorld();
    og::PathGeometric flat = pathThrough(plain, {{10.0, 10.0}, {10.0, 90.0}, {90.0, 90.0}});
    BOOST_TEST(!PathImprover(plain, std::make_shared<ob::PathLengthOptimizationObjective>(plain), 10.0)
                    .partialShortcut(flat, ob::plannerNonTerminatingCondition(), rng));
}

BOOST_AUTO_TEST_CASE(shortcut_points_stay_within_the_bounds_of_so2)
{
    // SO(2) holds [-pi, pi): a shortcut point interpolated a rounding error past a state at -pi, coming from -pi / 2,
    // would leave its bounds (and OMPL's SO2StateSpace::distance asserts on it).
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(100.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const double pi = boost::math::constants::pi<double>();
    for (std::uint_fast32_t seed = 1; seed <= 40; ++seed)
    {
        og::PathGeometric path(si);
        ob::ScopedState<ob::SE2StateSpace> s(space);
        for (int k = 0; k <= 12; ++k)
        {
            s->setXY(8.0 * k, k % 2 == 0 ? 10.0 : 30.0);
            s->setYaw(k % 2 == 0 ? -pi : -0.5 * pi);
            path.append(s.get());
        }
        const PathImprover improver(si, objective, 5.0);
        ompl::RNG rng(seed);
        for (int round = 0; round < 4; ++round)
            improver.shortcut(path, ob::plannerNonTerminatingCondition(), rng);
        for (const ob::State *state : path.getStates())
            BOOST_TEST_REQUIRE(si->satisfiesBounds(state), "seed " << seed);
    }
}
