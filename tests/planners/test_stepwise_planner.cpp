// SPDX-License-Identifier: BSD-3-Clause
// The step-wise planning framework and its fitness, with a trivial per-step optimiser (random search):
// the framework's properties do not depend on which optimiser chooses the steps.
#define BOOST_TEST_MODULE stepwise_planner
#include <boost/test/unit_test.hpp>

#include "CheckBudget.h"

#include <twinmcs/collision/CollisionWorld.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/StepFitness.h>
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

using namespace twinmcs;

namespace
{
    // Uniform random search in the box, the first sample being the initial point.
    class RandomSearch : public StepOptimizer
    {
    public:
        const char *name() const override { return "random"; }
        StepResult minimize(const StepProblem &problem, ompl::RNG &rng,
                            const ompl::base::PlannerTerminationCondition &ptc) const override
        {
            StepResult result;
            result.best = problem.initial;
            result.fitness = problem.fitness(result.best);
            result.evaluations = 1;
            std::vector<double> x(problem.initial.size());
            for (std::size_t it = 0; it < 2000; ++it)
            {
                if (ptc)
                {
                    result.interrupted = true;
                    break;
                }
                for (std::size_t k = 0; k < x.size(); ++k)
                    x[k] = rng.uniformReal(problem.lower[k], problem.upper[k]);
                const double f = problem.fitness(x);
                ++result.evaluations;
                if (f < result.fitness)
                {
                    result.fitness = f;
                    result.best = x;
                }
                ++result.iterations;
            }
            return result;
        }
    };

    struct Seeded
    {
        Seeded()
        {
            ompl::RNG::setSeed(11);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };
    const Seeded seeded;

    bool mentions(const ompl::Exception &e, const std::string &a, const std::string &b)
    {
        const std::string what = e.what();
        return what.find(a) != std::string::npos && what.find(b) != std::string::npos;
    }

    Plan planWith(const ScenarioSetup &setup, StepwisePlanner &planner, double seconds,
                  ompl::base::PlannerStatus &status)
    {
        auto pdef = setup.makeProblemDefinition();
        planner.setProblemDefinition(pdef);
        planner.setup();
        status = planner.solve(seconds);
        Plan plan;
        if (pdef->getSolutionPath())
        {
            plan.pairs = setup.toPlanPairs(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
            setup.addMetrics(plan);
        }
        return plan;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(open_world_arrives_in_full_steps)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    StepwisePlanner planner(setup.spaceInformation(), "Stepwise", std::make_shared<RandomSearch>());
    ompl::base::PlannerStatus status;
    const Plan plan = planWith(setup, planner, 30.0, status);
    BOOST_TEST(status == ompl::base::PlannerStatus::EXACT_SOLUTION);
    BOOST_REQUIRE(plan.metrics.count("pair1") == 1u);
    const double distance = std::hypot(490.0 - 50.0, 330.0 - 60.0);
    const double expected = std::ceil(distance / planner.getStepSize());
    // Random search is too coarse to keep the heading exactly (TwinMCS's test checks straightness): every
    // step is a full step, so the arrival takes at least ceil(distance / step) steps.
    BOOST_TEST(plan.metrics.at("pair1").at("steps") >= expected);
    BOOST_TEST(planner.getStallCount() == 0u);
    BOOST_TEST(planner.getEvaluationCount() > 0u);
}

BOOST_AUTO_TEST_CASE(paths_are_certified_and_planner_data_has_candidates)
{
    const ScenarioSetup setup(loadScenario("scenarios/paper-static-8.yaml"));
    StepwisePlanner planner(setup.spaceInformation(), "Stepwise", std::make_shared<RandomSearch>());
    auto pdef = setup.makeProblemDefinition();
    planner.setProblemDefinition(pdef);
    planner.setup();
    const ompl::base::PlannerStatus status = planner.solve(60.0);
    BOOST_TEST((status == ompl::base::PlannerStatus::EXACT_SOLUTION ||
                status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION));
    const auto &path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    BOOST_TEST(path.check());
    const double step = planner.getStepSize();
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
    {
        PairStateView::Poses a, b;
        setup.view().read(path.getState(i - 1), a);
        setup.view().read(path.getState(i), b);
        for (std::size_t k = 0; k < setup.view().pairCount(); ++k)
        {
            BOOST_TEST((b[k].robotI() - a[k].robotI()).norm() <= step + 1e-6);
            BOOST_TEST((b[k].robotJ() - a[k].robotJ()).norm() <= step + 1e-6);
        }
    }
    ompl::base::PlannerData data(setup.spaceInformation());
    planner.getPlannerData(data);
    BOOST_TEST(data.numVertices() > path.getStateCount());
    BOOST_TEST(data.numStartVertices() == 1u);
    std::vector<std::string> names;
    for (const auto &[name, f] : planner.getPlannerProgressProperties())
        names.push_back(name);
    for (const std::string want : {"steps INTEGER", "fitness evaluations INTEGER", "stalls INTEGER",
                                   "best distance to goal REAL"})
        BOOST_TEST((std::find(names.begin(), names.end(), want) != names.end()), want);
    planner.clear();
    ompl::base::PlannerData empty(setup.spaceInformation());
    planner.getPlannerData(empty);
    BOOST_TEST(empty.numVertices() == 0u);
}

BOOST_AUTO_TEST_CASE(concave_trap_with_small_budget_stops_short_in_the_papers_reading)
{
    // Under a budget of 5000 checks (counted, not timed; 120 s only as a backstop) the paper's reading stops
    // short of the goal, and stops when the budget says so.
    constexpr unsigned long kChecks = 5000;
    const ScenarioSetup setup(loadScenario("scenarios/concave-trap.yaml"));
    auto counter = std::make_shared<test_budget::CheckCounter>();
    test_budget::installCounters(setup, counter);
    StepwisePlanner planner(setup.spaceInformation(), "Stepwise", std::make_shared<RandomSearch>());
    planner.setGoalTerm("straight");
    planner.setHabitat("goal");
    planner.setRecovery("none");
    planner.setProblemDefinition(setup.makeProblemDefinition());
    planner.setup();
    counter->checks.store(0);
    const ompl::base::PlannerStatus status = planner.solve(test_budget::checkBudget(counter, {kChecks, 1000000, 120.0}));
    BOOST_TEST_MESSAGE(status.asString() << " after " << counter->checks.load() << " checks, condition fired "
                                         << counter->fired.load());
    BOOST_TEST((status == ompl::base::PlannerStatus::TIMEOUT ||
                status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION));
    BOOST_TEST(!counter->backstopFired.load());
    // The budget was honoured: at most one check after the condition fired (as in test_planners_termination),
    // or the planner stopped before it on its own.
    BOOST_TEST(counter->checks.load() <= kChecks + 2);
    BOOST_TEST((!counter->fired.load() || counter->checks.load() - counter->firedAt.load() <= 2));
}

BOOST_AUTO_TEST_CASE(a_step_whose_motion_crosses_a_thin_wall_is_not_taken)
{
    // A wall 1 px thick ahead of the pair: one straight step of 40 px puts the pair clear beyond it (14.5 px
    // clear, as at the start), in a valid state the motion to which crosses the wall. Ranked by the goal alone
    // (the paper's straight goal term, no obstacle term), that step is the best candidate; the framework must
    // check its motion and not take it. 30 steps at most.
    const Scenario scenario("thin-wall", WorldBounds(0, 0, 300, 200), RobotSpec(5), StickSpec(20, 10), 2.0,
                            {Obstacle::rectangle(Vec2(120, 100), Vec2(1, 160), 0.0)},
                            {PairSpec("p", {Vec2(100, 90), Vec2(100, 110)}, {Vec2(240, 90), Vec2(240, 110)})});
    const ScenarioSetup setup(scenario);
    const auto &si = setup.spaceInformation();
    ompl::base::ScopedState<> jump(si);
    PairStateView::Poses poses;
    poses[0] = {Vec2(140, 100), M_PI / 2, 20.0};
    setup.view().write(poses, jump.get());
    BOOST_TEST_REQUIRE(si->isValid(jump.get()));
    BOOST_TEST_REQUIRE(!si->checkMotion(setup.startState().get(), jump.get()));

    StepwisePlanner planner(si, "Stepwise", std::make_shared<RandomSearch>());
    planner.setGoalTerm("straight");
    planner.setHabitat("goal");
    planner.setRecovery("none");
    planner.setStepSize(40.0);
    planner.setObstacleWeight(0.0);
    planner.setMaxSteps(30);
    auto pdef = setup.makeProblemDefinition();
    planner.setProblemDefinition(pdef);
    planner.setup();
    planner.solve(120.0);  // ends after 30 steps or 10 waits in a row; the time is a backstop only
    BOOST_TEST(planner.getStepCount() > 0u);
    BOOST_TEST(planner.getEvaluationCount() > 0u);
    if (pdef->getSolutionPath() == nullptr)
        return;  // the pair never moved (every step a wait): nothing crossed the wall
    const auto &path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
        BOOST_TEST(si->checkMotion(path.getState(i - 1), path.getState(i)), "segment " << i);
    Plan plan;
    plan.scenario = scenario.name();
    plan.status = PlanStatus::Approximate;
    plan.pairs = setup.toPlanPairs(path);
    const std::vector<Violation> violations = PlanValidator(scenario).validate(plan);
    BOOST_TEST(violations.empty(), (violations.empty() ? "" : violations.front().what));
}

BOOST_AUTO_TEST_CASE(framework_parameters_are_validated)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    StepwisePlanner planner(setup.spaceInformation(), "Stepwise", std::make_shared<RandomSearch>());
    BOOST_CHECK_EXCEPTION(planner.setStepSize(-1.0), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "step_size", "-1"); });
    BOOST_CHECK_EXCEPTION(planner.setMaxStalls(0), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "max_stalls", "0"); });
    BOOST_CHECK_EXCEPTION(planner.setClearanceThreshold(0.0), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "clearance_threshold", "0"); });
    BOOST_CHECK_EXCEPTION(planner.setGoalWeight(std::nan("")), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "goal_weight", "nan"); });
    bool refused = true;
    try
    {
        refused = !planner.params().setParam("step_size", "0");
    }
    catch (const ompl::Exception &)
    {
    }
    BOOST_TEST(refused);
    BOOST_TEST(planner.params().setParam("step_size", "15"));
    BOOST_TEST(planner.getStepSize() == 15.0);
    BOOST_TEST(planner.params().setParam("goal_weight", "0"));
}

BOOST_AUTO_TEST_CASE(fitness_terms_follow_their_definitions)
{
    StepFitness f;
    BOOST_TEST(f.clearanceTerm(20.0) == 0.0);
    BOOST_TEST(f.clearanceTerm(5.0) == 0.5);
    BOOST_TEST(f.clearanceTerm(0.0) == 1.0);
    BOOST_TEST(StepFitness::stickTerm(22.0, 20.0) == 0.1, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(StepFitness::goalPart(Vec2(0, 0), Vec2(3, 4), Vec2(3, 10)) == 11.0);
    BOOST_TEST(f.combine(1.0, 0.2, 0.4, true) == 1.3, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(f.isPenalized(f.combine(1.0, 0.0, 0.0, false)));

    // The per-obstacle query: one circle of radius 10 at (100, 0); the pair lies along x from 50 to 70.
    const CollisionWorld world(WorldBounds(0, -100, 200, 100),
                               {Obstacle::circle(Vec2(100, 0), 10.0), Obstacle::circle(Vec2(60, 60), 5.0)},
                               PairGeometry(5.0, 10.0));
    const PairPose pose{Vec2(60, 0), 0.0, 20.0};
    int visits = 0;
    double seen = 0.0;
    world.forEachObstacleWithin(pose, 0.0, 30.0, [&](std::size_t o, double d) {
        ++visits;
        BOOST_TEST(o == 0u);
        seen = d;
    });
    BOOST_TEST(visits == 1);
    BOOST_TEST(seen == 15.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(f.obstacleTerm(world, &pose, 1) == 0.0);

    // A non-convex L (two convex pieces) is reported once, with the exact clearance of the whole obstacle.
    const CollisionWorld lWorld(WorldBounds(0, 0, 550, 400),
                                {Obstacle::polygon({Vec2(370, 145), Vec2(410, 145), Vec2(410, 158), Vec2(385, 158),
                                                    Vec2(385, 187), Vec2(370, 187)})},
                                PairGeometry(5.0, 10.0));
    for (const PairPose &near : {PairPose{Vec2(400, 172), 0.0, 20.0}, PairPose{Vec2(398, 175), 0.8, 20.0},
                                 PairPose{Vec2(360, 140), 0.0, 20.0}})
    {
        int lVisits = 0;
        double lSeen = -1.0;
        lWorld.forEachObstacleWithin(near, 0.0, 25.0, [&](std::size_t, double d) {
            ++lVisits;
            lSeen = d;
        });
        BOOST_TEST(lVisits == 1);
        BOOST_TEST(lSeen == lWorld.obstacleClearance(near), boost::test_tools::tolerance(1e-12));
    }
    f.setClearanceThreshold(20.0);
    BOOST_TEST(f.obstacleTerm(world, &pose, 1) == 0.25, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(clear_restores_the_generator_so_that_a_second_solve_repeats_the_first)
{
    const ScenarioSetup setup(loadScenario("scenarios/paper-static-8.yaml"));
    StepwisePlanner planner(setup.spaceInformation(), "Stepwise", std::make_shared<RandomSearch>());
    std::vector<Plan> plans;
    for (int run = 0; run < 2; ++run)
    {
        planner.clear();
        ompl::base::PlannerStatus status;
        plans.push_back(planWith(setup, planner, 60.0, status));
        BOOST_TEST((status == ompl::base::PlannerStatus::EXACT_SOLUTION), status.asString());
    }
    BOOST_TEST_REQUIRE(plans[0].pairs.size() == plans[1].pairs.size());
    for (std::size_t k = 0; k < plans[0].pairs.size(); ++k)
    {
        const auto &a = plans[0].pairs[k].waypoints, &b = plans[1].pairs[k].waypoints;
        BOOST_TEST_REQUIRE(a.size() == b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
            BOOST_TEST((a[i] == b[i]), "pair " << k << " waypoint " << i);
    }
}

BOOST_AUTO_TEST_CASE(an_optimiser_that_throws_leaves_nothing_allocated)
{
    // The sanitizer suite's LeakSanitizer checks that the step's scratch states are freed on the way out.
    class Throwing : public StepOptimizer
    {
    public:
        const char *name() const override { return "throwing"; }
        StepResult minimize(const StepProblem &, ompl::RNG &, const ompl::base::PlannerTerminationCondition &) const override
        {
            throw std::runtime_error("the optimiser failed");
        }
    };
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    StepwisePlanner planner(setup.spaceInformation(), "Stepwise", std::make_shared<Throwing>());
    planner.setProblemDefinition(setup.makeProblemDefinition());
    planner.setup();
    BOOST_CHECK_THROW(planner.solve(5.0), std::runtime_error);
    planner.clear();
}

BOOST_AUTO_TEST_CASE(planner_data_records_only_candidates_that_decoded)
{
    // Every 128th evaluation from the first (half of the ones the planner records, every 64th) asks for no move
    // at all, which a full step cannot decode; the others search at random.
    class StandStillOften : public StepOptimizer
    {
    public:
        const char *name() const override { return "stand-still-often"; }
        StepResult minimize(const StepProblem &problem, ompl::RNG &rng,
                            const ompl::base::PlannerTerminationCondition &) const override
        {
            StepResult result;
            result.best = problem.initial;
            result.fitness = std::numeric_limits<double>::infinity();
            std::vector<double> x(problem.initial.size());
            std::vector<double> centre(problem.initial.size());
            for (std::size_t k = 0; k < x.size(); ++k)
                centre[k] = 0.5 * (problem.lower[k] + problem.upper[k]);
            for (std::size_t it = 0; it < 640; ++it)
            {
                for (std::size_t k = 0; k < x.size(); ++k)
                    x[k] = it % 128 == 0 ? centre[k] : rng.uniformReal(problem.lower[k], problem.upper[k]);
                const double f = problem.fitness(x);
                ++result.evaluations;
                if (f < result.fitness)
                {
                    result.fitness = f;
                    result.best = x;
                }
            }
            return result;
        }
    };
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    StepwisePlanner planner(setup.spaceInformation(), "Stepwise", std::make_shared<StandStillOften>());
    planner.setAnytime(false);
    planner.setMaxSteps(5);
    ompl::base::PlannerStatus status;
    planWith(setup, planner, 30.0, status);
    ompl::base::PlannerData data(setup.spaceInformation());
    planner.getPlannerData(data);
    // Each recorded candidate is one step from the state its step started at (the centre of the box is that
    // state: a decision to stay, which does not decode).
    std::size_t candidates = 0;
    for (unsigned int v = 0; v < data.numVertices(); ++v)
    {
        if (data.getVertex(v).getTag() != 1)
            continue;
        ++candidates;
        for (unsigned int from = 0; from < data.numVertices(); ++from)
            if (data.edgeExists(from, v))
            {
                PairStateView::Poses a, b;
                setup.view().read(data.getVertex(from).getState(), a);
                setup.view().read(data.getVertex(v).getState(), b);
                const double shift = std::max((b[0].robotI() - a[0].robotI()).norm(), (b[0].robotJ() - a[0].robotJ()).norm());
                BOOST_TEST(shift <= planner.getStepSize() + 1e-6, "candidate " << v);
                BOOST_TEST(shift > 0.0, "candidate " << v);
            }
    }
    BOOST_TEST(candidates > 0u);
}

BOOST_AUTO_TEST_CASE(reading_sets_the_papers_parameters_at_once_and_restores_the_defaults)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    StepwisePlanner planner(setup.spaceInformation(), "Stepwise", std::make_shared<RandomSearch>());
    BOOST_TEST(planner.getReading() == "guided");
    BOOST_TEST_REQUIRE(planner.params().setParam("reading", "paper"));
    BOOST_TEST(planner.getGoalTerm() == "straight");
    BOOST_TEST(planner.getHabitat() == "goal");
    BOOST_TEST(planner.getRecovery() == "none");
    BOOST_TEST(!planner.getAnytime());
    BOOST_TEST(planner.getStepPatience() == 0u);
    BOOST_TEST(!planner.getSkipUnchanged());
    BOOST_TEST(planner.getEvaluationsPerStep() == 0u);
    BOOST_TEST(planner.getReading() == "paper");
    // One parameter set afterwards makes it neither.
    BOOST_TEST_REQUIRE(planner.params().setParam("anytime", "1"));
    BOOST_TEST(planner.getReading() == "custom");
    BOOST_TEST_REQUIRE(planner.params().setParam("reading", "guided"));
    BOOST_TEST(planner.getReading() == "guided");
    BOOST_TEST(planner.getGoalTerm() == "guide");
    BOOST_TEST(planner.getStepPatience() == StepwisePlanner::kDefaultStepPatience);
    BOOST_TEST(planner.getEvaluationsPerStep() == StepwisePlanner::kDefaultEvaluationsPerStep);
    BOOST_CHECK_EXCEPTION(planner.setReading("papers"), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "reading", "papers"); });
}
