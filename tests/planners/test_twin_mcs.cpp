// SPDX-License-Identifier: BSD-3-Clause
// TwinMCS and CuckooSearchPlanner: straight arrival in an open world, validated plans on the paper scenarios
// (through the CLI and the independent validator), determinism across processes, bounded effort in a trap,
// parameters, planner data, and generic OMPL spaces.
#define BOOST_TEST_MODULE twin_mcs
#include <boost/test/unit_test.hpp>

#include "../cli/CliRunner.h"
#include "CheckBudget.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/CuckooSearchPlanner.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/TwinMCS.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/filesystem.hpp>

#include <cmath>
#include <memory>
#include <string>

using namespace twinmcs;
namespace ob = ompl::base;

namespace
{
    struct Seeded
    {
        Seeded()
        {
            ompl::RNG::setSeed(17);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };
    const Seeded seeded;

    bool mentions(const ompl::Exception &e, const std::string &a, const std::string &b)
    {
        const std::string what = e.what();
        return what.find(a) != std::string::npos && what.find(b) != std::string::npos;
    }

    std::string tempPath(const std::string &name)
    {
        const auto dir = boost::filesystem::temp_directory_path() / "twinmcs-twin-mcs-tests";
        boost::filesystem::create_directories(dir);
        return (dir / name).string();
    }

    // A disc-shaped goal region of a 2-D real vector space that cannot be sampled.
    class DiscGoal : public ob::GoalRegion
    {
    public:
        DiscGoal(const ob::SpaceInformationPtr &si, double x, double y) : ob::GoalRegion(si), x_(x), y_(y)
        {
            setThreshold(1.0);
        }
        double distanceGoal(const ob::State *state) const override
        {
            const auto *s = state->as<ob::RealVectorStateSpace::StateType>();
            return std::hypot(s->values[0] - x_, s->values[1] - y_);
        }

    private:
        double x_, y_;
    };
}  // namespace

BOOST_AUTO_TEST_CASE(open_world_arrives_straight_in_the_fewest_steps)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    auto planner = std::make_shared<TwinMCS>(setup.spaceInformation());
    auto pdef = setup.makeProblemDefinition();
    planner->setProblemDefinition(pdef);
    BOOST_TEST(planner->solve(30.0) == ob::PlannerStatus::EXACT_SOLUTION);
    Plan plan;
    plan.pairs = setup.toPlanPairs(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
    setup.addMetrics(plan);
    const double expected = std::ceil(std::hypot(490.0 - 50.0, 330.0 - 60.0) / planner->getStepSize());
    const double steps = plan.metrics.at("pair1").at("steps");
    BOOST_TEST(steps >= expected);
    BOOST_TEST(steps <= expected + 1.0);
    BOOST_TEST(plan.metrics.at("pair1").at("turns") == 0.0);

    ob::PlannerData data(setup.spaceInformation());
    planner->getPlannerData(data);
    BOOST_TEST(data.numVertices() > static_cast<unsigned int>(steps));
    BOOST_TEST(data.numGoalVertices() == 1u);
    const auto &progress = planner->getPlannerProgressProperties();
    BOOST_TEST(progress.size() == 13u);
    BOOST_TEST(progress.count("best cost REAL") == 1u);
    BOOST_TEST(progress.count("guide refinements INTEGER") == 1u);
    BOOST_TEST(progress.count("yields INTEGER") == 1u);
    BOOST_TEST_REQUIRE(progress.count("fitness evaluations per step REAL") == 1u);
    const double perStep = std::stod(progress.at("fitness evaluations per step REAL")());
    BOOST_TEST(perStep > 0.0);
    BOOST_TEST(perStep == std::stod(progress.at("fitness evaluations INTEGER")()) /
                              std::stod(progress.at("steps INTEGER")()),
               boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(both_planners_are_registered_without_simplification)
{
    for (const std::string name : {"twin-mcs", "cs"})
    {
        const PlannerInfo &info = PlannerRegistry::builtIn().find(name);
        BOOST_TEST(!info.optimizing);
        BOOST_TEST(!info.simplify);
    }
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    BOOST_TEST(PlannerRegistry::builtIn().find("twin-mcs").make(setup.spaceInformation())->getName() == "TwinMCS");
    BOOST_TEST(PlannerRegistry::builtIn().find("cs").make(setup.spaceInformation())->getName() == "CuckooSearch");
}

BOOST_AUTO_TEST_CASE(paper_scenarios_give_validated_exact_plans)
{
    const CliRunner cli;
    for (const std::string planner : {"twin-mcs", "cs"})
        for (const std::string count : {"8", "10", "12", "15"})
        {
            const std::string scenario = "scenarios/paper-static-" + count + ".yaml";
            const std::string name = planner + "-" + count;
            const std::string out = tempPath(name + ".json"), log = tempPath(name + ".log");
            const int code = cli.run("plan " + scenario + " --planner " + planner + " --seed 7 --time-limit 30 --out " +
                                         out,
                                     log);
            BOOST_TEST(code == 0, name << " exit " << code << ": " << CliRunner::slurp(log));
            if (code != 0)
                continue;
            const Plan plan = readPlanFile(out);
            BOOST_TEST((plan.status == PlanStatus::Exact), name);
            BOOST_TEST(plan.pairs.size() == 2u, name);
            BOOST_TEST(cli.run("validate " + scenario + " " + out, log) == 0, name << ": " << CliRunner::slurp(log));
        }
}

BOOST_AUTO_TEST_CASE(prioritised_stepping_gives_validated_plans)
{
    const CliRunner cli;
    for (const std::string planner : {"twin-mcs", "cs"})
    {
        const std::string scenario = "scenarios/paper-static-10.yaml";
        const std::string out = tempPath(planner + "-prioritised.json"), log = tempPath(planner + "-prioritised.log");
        const int code = cli.run("plan " + scenario + " --planner " + planner +
                                     " --param stepping=prioritised --seed 7 --time-limit 30 --out " + out,
                                 log);
        BOOST_TEST(code == 0, planner << " exit " << code << ": " << CliRunner::slurp(log));
        if (code == 0)
            BOOST_TEST(cli.run("validate " + scenario + " " + out, log) == 0, planner << ": " << CliRunner::slurp(log));
    }
}

BOOST_AUTO_TEST_CASE(same_seed_same_path_in_separate_processes)
{
    const CliRunner cli;
    for (const std::string planner : {"twin-mcs", "cs"})
    {
        Plan plans[2];
        for (int run = 0; run < 2; ++run)
        {
            const std::string out = tempPath(planner + "-determinism-" + std::to_string(run) + ".json");
            // A generous limit: the anytime stage ends by anytime_patience, not by the clock, so the plan does not
            // depend on the machine's speed (a sanitized build on a loaded machine is many times slower).
            BOOST_TEST_REQUIRE(cli.run("plan scenarios/paper-static-10.yaml --planner " + planner +
                                       " --seed 3 --time-limit 300 --out " + out) == 0);
            plans[run] = readPlanFile(out);
        }
        BOOST_TEST_REQUIRE(plans[0].pairs.size() == plans[1].pairs.size());
        for (std::size_t k = 0; k < plans[0].pairs.size(); ++k)
        {
            const auto &a = plans[0].pairs[k].waypoints, &b = plans[1].pairs[k].waypoints;
            BOOST_TEST_REQUIRE(a.size() == b.size());
            for (std::size_t w = 0; w < a.size(); ++w)
                BOOST_TEST((a[w][1] == b[w][1] && a[w][2] == b[w][2] && a[w][3] == b[w][3] && a[w][4] == b[w][4]),
                           planner << " waypoint " << w);
        }
    }
}

BOOST_AUTO_TEST_CASE(concave_trap_with_a_small_budget_stops_short_in_the_papers_reading)
{
    // The paper's reading cannot leave the trap: under a budget of 5000 checks (counted, not timed; 120 s
    // only as a backstop) each planner stops short of the goal, and stops when the budget says so.
    constexpr unsigned long kChecks = 5000;
    for (int which = 0; which < 2; ++which)
    {
        const ScenarioSetup setup(loadScenario("scenarios/concave-trap.yaml"));
        auto counter = std::make_shared<test_budget::CheckCounter>();
        test_budget::installCounters(setup, counter);
        ob::PlannerPtr planner = which == 0 ? ob::PlannerPtr(std::make_shared<TwinMCS>(setup.spaceInformation()))
                                            : ob::PlannerPtr(std::make_shared<CuckooSearchPlanner>(setup.spaceInformation()));
        BOOST_TEST_REQUIRE(planner->params().setParam("goal_term", "straight"));
        BOOST_TEST_REQUIRE(planner->params().setParam("habitat", "goal"));
        BOOST_TEST_REQUIRE(planner->params().setParam("recovery", "none"));
        planner->setProblemDefinition(setup.makeProblemDefinition());
        planner->setup();
        counter->checks.store(0);
        const ob::PlannerStatus status = planner->solve(test_budget::checkBudget(counter, {kChecks, 1000000, 120.0}));
        BOOST_TEST_CONTEXT(planner->getName() << ": " << status.asString() << " after " << counter->checks.load()
                                              << " checks, condition fired " << counter->fired.load())
        {
            BOOST_TEST((status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION));
            BOOST_TEST(!counter->backstopFired.load());
            // The budget was honoured: the planner stopped at the first step's end once the condition fired
            // (one check after it at most, as in test_planners_termination), or before it on its own.
            BOOST_TEST(counter->checks.load() <= kChecks + 2);
            BOOST_TEST((!counter->fired.load() || counter->checks.load() - counter->firedAt.load() <= 2));
        }
    }
}

BOOST_AUTO_TEST_CASE(out_of_range_parameters_throw_naming_parameter_and_value)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    TwinMCS twin(setup.spaceInformation());
    const auto refused = [](StepwisePlanner &planner, const std::string &param, const std::string &value) {
        BOOST_CHECK_EXCEPTION(planner.params().setParam(param, value), ompl::Exception,
                              [&](const ompl::Exception &e) { return mentions(e, param, value); });
    };
    refused(twin, "nests", "2");
    refused(twin, "max_iterations", "0");
    refused(twin, "switching_probability", "1.5");
    refused(twin, "alpha", "0");
    refused(twin, "beta", "2.5");
    refused(twin, "elr_coefficient", "-1");
    refused(twin, "min_eggs", "9");
    refused(twin, "max_redraws", "1001");
    refused(twin, "alpha_update", "sideways");
    refused(twin, "switching_update", "maybe");
    refused(twin, "local_walk_scale", "wide");
    BOOST_CHECK_EXCEPTION(twin.setStepSize(0.0), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "step_size", "0"); });
    BOOST_CHECK_EXCEPTION(twin.setClearanceThreshold(-3.0), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "clearance_threshold", "-3"); });
    BOOST_CHECK_EXCEPTION(twin.setStickWeight(-0.5), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "stick_weight", "-0.5"); });
    BOOST_CHECK_EXCEPTION(twin.setStepping("alternate"), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "stepping", "alternate"); });
    BOOST_CHECK_EXCEPTION(twin.setHabitat("moon"), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "habitat", "moon"); });

    BOOST_TEST(twin.params().setParam("alpha_update", "decreasing"));
    BOOST_TEST((twin.optimizer().getAlphaUpdate() == ModifiedCuckooSearch::AlphaUpdate::Decreasing));
    BOOST_TEST(twin.params().setParam("nests", "30"));
    BOOST_TEST(twin.optimizer().getNestCount() == 30u);
    BOOST_TEST(twin.params().setParam("max_eggs", "6"));
    BOOST_TEST(twin.optimizer().getMaxEggs() == 6u);

    CuckooSearchPlanner cs(setup.spaceInformation());
    refused(cs, "discovery_probability", "1.5");
    refused(cs, "nests", "1");
    refused(cs, "step_scale", "0");
    BOOST_TEST(cs.params().setParam("discovery_probability", "0.3"));
    BOOST_TEST(cs.optimizer().getDiscoveryProbability() == 0.3);
}

BOOST_AUTO_TEST_CASE(plans_in_a_plain_real_vector_space_with_a_goal_region)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 100.0);
    ompl::geometric::SimpleSetup ss(space);
    // A disc of radius 10 at (50, 14), across the straight line from start to goal.
    ss.setStateValidityChecker([](const ob::State *state) {
        const auto *s = state->as<ob::RealVectorStateSpace::StateType>();
        return std::hypot(s->values[0] - 50.0, s->values[1] - 14.0) > 10.0;
    });
    ob::ScopedState<> start(space);
    start[0] = 10.0;
    start[1] = 10.0;
    ss.setStartState(start);
    ss.setGoal(std::make_shared<DiscGoal>(ss.getSpaceInformation(), 90.0, 10.0));
    auto planner = std::make_shared<TwinMCS>(ss.getSpaceInformation());
    planner->setStepSize(4.0);
    ss.setPlanner(planner);
    const ob::PlannerStatus status = ss.solve(20.0);
    BOOST_TEST((status == ob::PlannerStatus::EXACT_SOLUTION), status.asString());
    BOOST_TEST(ss.haveSolutionPath());
    BOOST_TEST(ss.getSolutionPath().check());
    BOOST_TEST(planner->getStepCount() > 0u);
}

BOOST_AUTO_TEST_CASE(guided_from_a_users_simple_setup_leaves_the_trap)
{
    // An OMPL user's own SimpleSetup over our pair space, checker and certified validator: the guide is built
    // from them (no scenario planner involved), and the trap the paper's reading cannot leave is left.
    const ScenarioSetup setup(loadScenario("scenarios/concave-trap.yaml"));
    ompl::geometric::SimpleSetup ss(setup.spaceInformation());
    ss.setStartAndGoalStates(setup.startState(), setup.goalState(), setup.scenario().goalTolerance());
    auto planner = std::make_shared<TwinMCS>(ss.getSpaceInformation());
    ss.setPlanner(planner);
    BOOST_TEST_REQUIRE((ss.solve(30.0) == ob::PlannerStatus::EXACT_SOLUTION));
    BOOST_TEST(planner->getGuideBytes() > 0u);
    const auto &path = ss.getSolutionPath();
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
        BOOST_TEST(ss.getSpaceInformation()->checkMotion(path.getState(i - 1), path.getState(i)), "segment " << i);
    // Solving again after clear() takes the guide from GuideCache and again reaches the goal.
    ss.clear();
    BOOST_TEST((ss.solve(30.0) == ob::PlannerStatus::EXACT_SOLUTION));
}

BOOST_AUTO_TEST_CASE(a_pair_a_step_from_its_goal_behind_a_wall_goes_round_it)
{
    // Within a step of its goal, the straight motion there crosses the wall: the pair must not wait for it
    // (the recovery's bridge would then be its only way), it searches round the wall's end.
    const ScenarioSetup setup(loadScenario("tests/data/blocked-arrival.yaml"));
    auto planner = std::make_shared<TwinMCS>(setup.spaceInformation());
    const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
    planner->setProblemDefinition(pdef);
    BOOST_TEST_REQUIRE((planner->solve(60.0) == ob::PlannerStatus::EXACT_SOLUTION));
    BOOST_TEST(planner->getBridgeCount() == 0u);
    const Plan plan = setup.makePlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), "twin-mcs", 1, 0.0);
    BOOST_TEST((plan.status == PlanStatus::Exact));
    for (const Violation &v : PlanValidator(setup.scenario()).validate(plan))
        BOOST_TEST(false, v.what);
}

BOOST_AUTO_TEST_CASE(a_prioritised_step_whose_motion_is_refused_searches_again)
{
    // A full step east lands clear of the plate, but the stick's sweep crosses it: the joint step searches again
    // with motions checked, and so must the prioritised step (before, pair 1 waited until the run ended with no
    // progress).
    const ScenarioSetup setup(loadScenario("tests/data/plate-ahead.yaml"));
    for (const std::string stepping : {"joint", "prioritised"})
    {
        auto planner = std::make_shared<TwinMCS>(setup.spaceInformation());
        BOOST_TEST_REQUIRE(planner->params().setParam("reading", "paper"));
        BOOST_TEST_REQUIRE(planner->params().setParam("obstacle_weight", "0"));
        BOOST_TEST_REQUIRE(planner->params().setParam("stepping", stepping));
        const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
        planner->setProblemDefinition(pdef);
        BOOST_TEST_REQUIRE((planner->solve(60.0) == ob::PlannerStatus::EXACT_SOLUTION), stepping);
        const Plan plan =
            setup.makePlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(), "twin-mcs", 1, 0.0);
        for (const Violation &v : PlanValidator(setup.scenario()).validate(plan))
            BOOST_TEST(false, stepping << ": " << v.what);
    }
}

BOOST_AUTO_TEST_CASE(generic_steps_stay_within_the_step_size_across_the_angle_wrap)
{
    // SE(2), headings near pi: a step's box of +-step_size per coordinate crosses the wrap, where the distance moved
    // is not monotone in the scale of the offsets; no step may be longer than step_size all the same.
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(100.0);
    space->setBounds(bounds);
    ompl::geometric::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(10.0, 10.0);
    start->setYaw(3.0);
    goal->setXY(90.0, 80.0);
    goal->setYaw(-3.0);
    ss.setStartAndGoalStates(start, goal, 1.0);
    for (const double step : {2.0, 5.0, 9.0})
    {
        auto planner = std::make_shared<TwinMCS>(ss.getSpaceInformation());
        planner->setStepSize(step);
        planner->setAnytime(false);
        ss.setPlanner(planner);
        ss.clear();
        BOOST_TEST_REQUIRE((ss.solve(20.0) == ob::PlannerStatus::EXACT_SOLUTION), "step " << step);
        const auto &path = ss.getSolutionPath();
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            BOOST_TEST(ss.getSpaceInformation()->distance(path.getState(i - 1), path.getState(i)) <= step * (1.0 + 1e-6),
                       "step " << step << ", segment " << i);
    }
}
