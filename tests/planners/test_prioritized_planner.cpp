// SPDX-License-Identifier: BSD-3-Clause
// Prioritised planning (prioritized:<planner>): plans of two and four pairs whose routes cross are accepted by
// the independent PlanValidator (pair-pair contacts included); in a world where the given order must fail
// (the first pair parks in the only way out of the second pair's dead end), the order fails without
// re-ordering and succeeds with it, and the "auto" order gets it right first; the same seed gives the same plan.
#define BOOST_TEST_MODULE prioritized_planner
#include <boost/test/unit_test.hpp>

#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/PrioritizedPlanner.h>
#include <twinmcs/planners/ScenarioPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include <string>
#include <vector>

using namespace twinmcs;

namespace
{
    struct Quiet
    {
        Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    /**
     * `pairs` pairs starting on the left edge of a 500 x 400 px world with three obstacles in the middle and
     * ending on the right edge in reverse order: every route crosses every other one.
     */
    Scenario crossingWorld(std::size_t pairs)
    {
        std::vector<PairSpec> specs;
        for (std::size_t k = 0; k < pairs; ++k)
        {
            const double y = 400.0 * static_cast<double>(k + 1) / static_cast<double>(pairs + 1);
            const double goalY = 400.0 * static_cast<double>(pairs - k) / static_cast<double>(pairs + 1);
            specs.emplace_back("pair" + std::to_string(k + 1), PairPlacement{Vec2(30, y), Vec2(50, y)},
                               PairPlacement{Vec2(450, goalY), Vec2(470, goalY)});
        }
        return Scenario("crossing-" + std::to_string(pairs), WorldBounds(0, 0, 500, 400), RobotSpec(5, 20),
                        StickSpec(20, 10, 0.5), 2.0,
                        {Obstacle::circle(Vec2(250, 200), 30), Obstacle::rectangle(Vec2(180, 90), Vec2(30, 40), 0.3),
                         Obstacle::rectangle(Vec2(320, 300), Vec2(40, 30), -0.4)},
                        specs);
    }

    /**
     * A dead end (a corridor 40 px high, x < 400, walls above and below) with pair "deep" at its far end, whose
     * goal is outside; pair "mouth" starts outside and parks across the corridor's mouth (5 px to spare above
     * and below, where "deep" needs 10), which it reaches long before "deep" could get out. Planned in the
     * given order (mouth first), "deep" is shut in for ever.
     */
    Scenario deadEndWorld()
    {
        return Scenario("dead-end", WorldBounds(0, 0, 600, 200), RobotSpec(5, 20), StickSpec(20, 10, 0.5), 2.0,
                        {Obstacle::rectangle(Vec2(200, 40), Vec2(400, 80), 0.0),
                         Obstacle::rectangle(Vec2(200, 160), Vec2(400, 80), 0.0)},
                        {PairSpec("mouth", {Vec2(450, 160), Vec2(470, 160)}, {Vec2(406, 110), Vec2(406, 90)}),
                         PairSpec("deep", {Vec2(20, 100), Vec2(40, 100)}, {Vec2(530, 100), Vec2(550, 100)})});
    }

    Plan plan(const Scenario &scenario, const std::string &planner, std::vector<std::pair<std::string, std::string>> params = {},
              std::uint64_t seed = 1, double timeLimit = 60.0)
    {
        PlanRequest request;
        request.planner = planner;
        request.seed = seed;
        request.timeLimit = timeLimit;
        request.params = std::move(params);
        return planScenario(scenario, request);
    }

    void requireValidExact(const Scenario &scenario, const Plan &p)
    {
        BOOST_TEST_REQUIRE((p.status == PlanStatus::Exact), toString(p.status) << ": " << p.message);
        BOOST_TEST_REQUIRE(p.pairs.size() == scenario.pairs().size());
        const auto violations = PlanValidator(scenario).validate(p);
        BOOST_TEST(violations.empty(), (violations.empty() ? "" : violations.front().what));
    }
}  // namespace

BOOST_GLOBAL_FIXTURE(Quiet);

BOOST_AUTO_TEST_CASE(every_dynamic_planner_has_a_prioritized_variant)
{
    for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
        if (info.dynamic && info.name.rfind("prioritized:", 0) != 0)
            BOOST_TEST(PlannerRegistry::builtIn().contains("prioritized:" + info.name), info.name);
    BOOST_TEST(!PlannerRegistry::builtIn().contains("prioritized:prm"));
    BOOST_TEST(!PlannerRegistry::builtIn().contains("prioritized:prioritized:rrt"));
}

BOOST_AUTO_TEST_CASE(two_and_four_crossing_pairs_validate)
{
    for (const std::size_t pairs : {2u, 4u})
        for (const std::string planner : {"prioritized:rrtconnect", "prioritized:twin-mcs", "prioritized:strrtstar"})
        {
            const Scenario scenario = crossingWorld(pairs);
            BOOST_TEST_CONTEXT(pairs << " pairs, " << planner)
            {
                const Plan p = plan(scenario, planner);
                requireValidExact(scenario, p);
                BOOST_TEST(p.planner == planner);
                // Each pair ends at its own goal, within the tolerance.
                for (std::size_t k = 0; k < pairs; ++k)
                {
                    const Waypoint &end = p.pairs[k].waypoints.back();
                    BOOST_TEST((Vec2(end[1], end[2]) - scenario.pairs()[k].goal().i).norm() <= scenario.goalTolerance());
                }
            }
        }
}

BOOST_AUTO_TEST_CASE(a_failed_order_is_reordered)
{
    const Scenario scenario = deadEndWorld();
    // ST-RRT* with a tight first time bound: "mouth" (about 4 s at least) parks before "deep" (18 s at least
    // to the corridor's mouth) could be out.
    const std::vector<std::pair<std::string, std::string>> tight{{"initial_time_bound_factor", "1.3"},
                                                                 {"batch_size", "100000"}};
    auto with = [&](std::vector<std::pair<std::string, std::string>> more) {
        more.insert(more.end(), tight.begin(), tight.end());
        return more;
    };
    // The given order without re-ordering fails; the plan keeps the planned pair and parks the other at its
    // start, and is valid as such.
    const Plan stuck = plan(scenario, "prioritized:strrtstar", with({{"order", "given"}, {"max_reorders", "0"}}), 1, 4.0);
    BOOST_TEST_REQUIRE((stuck.status == PlanStatus::Approximate), toString(stuck.status) << ": " << stuck.message);
    BOOST_TEST(stuck.message.find("1 of 2 pairs") != std::string::npos, stuck.message);
    BOOST_TEST(PlanValidator(scenario).validate(stuck).empty());
    // With re-ordering, the pair that failed goes first and both arrive.
    requireValidExact(scenario, plan(scenario, "prioritized:strrtstar", with({{"order", "given"}}), 1, 8.0));
    requireValidExact(scenario, plan(scenario, "prioritized:strrtstar", with({{"order", "deep,mouth"}, {"max_reorders", "0"}})));

    // The planner itself: the given order takes two attempts, ending with "deep" first; "auto" (mouth's goal is
    // on deep's way) takes one.
    for (const std::string order : {"given", "auto"})
    {
        const ScenarioSetup setup(scenario);
        PrioritizedPlanner planner(setup.spaceInformation(), PlannerRegistry::builtIn().find("strrtstar"));
        planner.setOrder(order);
        for (const auto &[key, value] : tight)
            BOOST_TEST_REQUIRE(planner.params().setParam(key, value));
        PlanRequest request;
        request.planner = "prioritized:strrtstar";
        request.timeLimit = 8.0;
        planner.setProblemDefinition(setup.makeProblemDefinition());
        planner.setScenario(scenario, request);
        const auto status = planner.solve(ompl::base::timedPlannerTerminationCondition(8.0));
        BOOST_TEST_CONTEXT(order)
        {
            BOOST_TEST((status == ompl::base::PlannerStatus::EXACT_SOLUTION));
            BOOST_TEST(planner.attempts() == (order == "given" ? 2u : 1u));
            BOOST_TEST(planner.lastOrder() == (std::vector<std::size_t>{1, 0}));
        }
    }
}

BOOST_AUTO_TEST_CASE(bad_orders_are_refused)
{
    const Scenario scenario = crossingWorld(2);
    BOOST_CHECK_THROW(plan(scenario, "prioritized:rrtconnect", {{"order", "pair1,nobody"}}), ompl::Exception);
    BOOST_CHECK_THROW(plan(scenario, "prioritized:rrtconnect", {{"order", "pair1,pair1"}}), ompl::Exception);
    BOOST_CHECK_THROW(plan(scenario, "prioritized:rrtconnect", {{"order", "pair1"}}), ompl::Exception);
    BOOST_CHECK_THROW(plan(scenario, "prioritized:rrtconnect", {{"order", " "}}), ompl::Exception);
    // The inner planner's parameters are passed on, and checked by it.
    BOOST_CHECK_THROW(plan(scenario, "prioritized:rrtconnect", {{"range", "abc"}}), ompl::Exception);
    requireValidExact(scenario, plan(scenario, "prioritized:rrtconnect", {{"range", "80"}}));
}

BOOST_AUTO_TEST_CASE(the_same_seed_gives_the_same_plan)
{
    const Scenario scenario = crossingWorld(4);
    for (const std::string planner : {"prioritized:rrtconnect", "prioritized:strrtstar"})
    {
        const Plan a = plan(scenario, planner, {}, 7), b = plan(scenario, planner, {}, 7), c = plan(scenario, planner, {}, 8);
        BOOST_TEST_CONTEXT(planner)
        {
            BOOST_TEST_REQUIRE((a.status == PlanStatus::Exact));
            BOOST_TEST_REQUIRE((c.status == PlanStatus::Exact));
            for (std::size_t k = 0; k < a.pairs.size(); ++k)
                BOOST_TEST((a.pairs[k].waypoints == b.pairs[k].waypoints));
            bool differs = false;
            for (std::size_t k = 0; k < a.pairs.size(); ++k)
                differs = differs || a.pairs[k].waypoints != c.pairs[k].waypoints;
            BOOST_TEST(differs);
        }
    }
}
