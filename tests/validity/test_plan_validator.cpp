// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_validity_plan_validator
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/model/ModelError.h>
#include <twinmcs/validity/PlanValidator.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace twinmcs;

namespace
{
    // Every scenario here: a 400 x 300 px world, robots of radius 5 px at most 20 px/s, a stick 20 px long
    // (tolerance 0.5 px) and 10 px wide. A pair's reach from its stick centre is then 15 px.
    const double kPi = std::acos(-1.0);

    PairPlacement placement(const Vec2 &center, double heading, double separation = 20.0)
    {
        const Vec2 half = 0.5 * separation * Vec2(std::cos(heading), std::sin(heading));
        return {center - half, center + half};
    }

    Waypoint at(double t, const Vec2 &center, double heading = 0.0, double separation = 20.0)
    {
        const PairPlacement p = placement(center, heading, separation);
        return {t, p.i.x(), p.i.y(), p.j.x(), p.j.y()};
    }

    PairPlacement placementOf(const Waypoint &w)
    {
        return {Vec2(w[1], w[2]), Vec2(w[3], w[4])};
    }

    // A scenario whose pairs start at the first and end at the last waypoint of `pairs`.
    Scenario worldFor(const std::vector<PlanPair> &pairs, std::vector<Obstacle> obstacles = {})
    {
        std::vector<PairSpec> specs;
        for (const PlanPair &pair : pairs)
            specs.emplace_back(pair.name, placementOf(pair.waypoints.front()), placementOf(pair.waypoints.back()));
        return Scenario("test-world", WorldBounds(0, 0, 400, 300), RobotSpec(5.0, 20.0), StickSpec(20.0, 10.0, 0.5),
                        2.0, std::move(obstacles), std::move(specs));
    }

    Plan planOf(std::vector<PlanPair> pairs, PlanStatus status = PlanStatus::Exact)
    {
        Plan plan;
        plan.scenario = "test-world";
        plan.planner = "hand-made";
        plan.status = status;
        plan.pairs = std::move(pairs);
        return plan;
    }

    std::string describe(const std::vector<Violation> &violations)
    {
        std::ostringstream out;
        for (const Violation &v : violations)
            out << "\n  t=" << v.time << " [" << v.pair << "] " << v.what;
        return violations.empty() ? "no violations" : out.str();
    }

    // The violations whose text contains `part`.
    std::vector<Violation> matching(const std::vector<Violation> &violations, const std::string &part)
    {
        std::vector<Violation> out;
        for (const Violation &v : violations)
            if (v.what.find(part) != std::string::npos)
                out.push_back(v);
        return out;
    }

    std::vector<Violation> check(const Scenario &scenario, const Plan &plan)
    {
        return PlanValidator(scenario).validate(plan);
    }

    // A horizontal translation at y = 150 from x = 100 to x = 300 in 10 s (20 px/s, the limit).
    PlanPair crossing(const std::string &name = "pair1", double y = 150.0)
    {
        return {name, {at(0.0, {100.0, y}), at(10.0, {300.0, y})}};
    }
}  // namespace

BOOST_AUTO_TEST_CASE(straight_plan_in_open_world_passes)
{
    // Several segments at exactly 20 px/s, a turn, and obstacles (one moving) well away from the path.
    const PlanPair pair{"pair1",
                        {at(0.0, {40.0, 60.0}), at(5.0, {140.0, 60.0}), at(6.0, {140.0, 60.0}, 1.0),
                         at(11.0, {140.0, 160.0}, 1.0)}};
    std::vector<Obstacle> obstacles{
        Obstacle::circle({300.0, 100.0}, 20.0),
        Obstacle::rectangle({250.0, 250.0}, {40.0, 20.0}, 0.3),
        Obstacle::polygon({{20.0, 200.0}, {60.0, 200.0}, {40.0, 260.0}}),
        Obstacle::circle({350.0, 250.0}, 10.0,
                         ObstacleMotion::waypoints({{350.0, 250.0}, {350.0, 150.0}}, 10.0,
                                                   ObstacleMotion::Cycle::PingPong))};
    const Scenario scenario = worldFor({pair}, std::move(obstacles));
    const auto violations = check(scenario, planOf({pair}));
    BOOST_CHECK_MESSAGE(violations.empty(), describe(violations));
}

BOOST_AUTO_TEST_CASE(tunnelling_through_a_thin_wall_is_caught)
{
    // A wall 2 px thick at x = 150 for y in [50, 250]. At t = 0 the pair spans x in [85, 115], at t = 10
    // x in [285, 315]: both waypoints are clear, and so is the segment's midpoint (x in [185, 215]).
    const Obstacle wall = Obstacle::rectangle({150.0, 150.0}, {2.0, 200.0}, 0.0);
    const auto violations = check(worldFor({crossing()}, {wall}), planOf({crossing()}));
    const auto hits = matching(violations, "obstacles[0]");
    BOOST_REQUIRE_MESSAGE(hits.size() == 1, describe(violations));
    BOOST_CHECK_EQUAL(hits[0].pair, "pair1");
    // First contact when robot j's disc reaches x = 149: centre x = 134, t = 1.7 s.
    BOOST_CHECK_GE(hits[0].time, 1.7 - 1e-3);
    BOOST_CHECK_LE(hits[0].time, 1.8);
    BOOST_CHECK_EQUAL(violations.size(), 1u);

    // The same motion stopped before the wall passes: the report above is about the crossing.
    const PlanPair shortened{"pair1", {at(0.0, {100.0, 150.0}), at(1.0, {120.0, 150.0})}};
    const auto clear = check(worldFor({shortened}, {wall}), planOf({shortened}));
    BOOST_CHECK_MESSAGE(clear.empty(), describe(clear));
}

BOOST_AUTO_TEST_CASE(a_rotation_sweeping_through_a_small_obstacle_is_caught)
{
    // Turning in place from heading 0 to 3 rad in 2 s. A circle of radius 1 at 10 px from the centre in
    // direction 40 degrees is clear of both end poses (by >= 1.4 px) and of the pose at the midpoint
    // (heading 86 degrees), but the stick's edge reaches it soon after the start and robot j's disc is right
    // over it at t = 0.47 s.
    const Vec2 center(200.0, 150.0);
    const PlanPair turn{"pair1", {at(0.0, center, 0.0), at(2.0, center, 3.0)}};
    const double direction = 40.0 * kPi / 180.0;
    const Obstacle small = Obstacle::circle(center + 10.0 * Vec2(std::cos(direction), std::sin(direction)), 1.0);
    const auto violations = check(worldFor({turn}, {small}), planOf({turn}));
    const auto hits = matching(violations, "obstacles[0]");
    BOOST_REQUIRE_MESSAGE(hits.size() == 1, describe(violations));
    BOOST_CHECK_GT(hits[0].time, 0.0);
    BOOST_CHECK_LT(hits[0].time, 0.47);

    // A speck that robot j's disc only grazes: it dips 0.002 px into the disc, for about 0.01 s.
    const Obstacle speck = Obstacle::circle(center + 15.008 * Vec2(std::cos(direction), std::sin(direction)), 0.01);
    const auto grazed = check(worldFor({turn}, {speck}), planOf({turn}));
    BOOST_CHECK_MESSAGE(matching(grazed, "obstacles[0]").size() == 1, describe(grazed));

    // Turning the other way (heading 0 to -1.5 rad) misses it.
    const PlanPair other{"pair1", {at(0.0, center, 0.0), at(1.0, center, -1.5)}};
    const auto clear = check(worldFor({other}, {small}), planOf({other}));
    BOOST_CHECK_MESSAGE(clear.empty(), describe(clear));
}

BOOST_AUTO_TEST_CASE(touching_an_obstacle_is_caught_and_a_small_margin_passes)
{
    // The pair's lowest points are at y = 145 on the whole way. A box whose top is at y = 145 touches it.
    const Scenario touching = worldFor({crossing()}, {Obstacle::rectangle({200.0, 140.0}, {40.0, 10.0}, 0.0)});
    const auto violations = check(touching, planOf({crossing()}));
    BOOST_CHECK_MESSAGE(matching(violations, "obstacles[0]").size() == 1, describe(violations));

    // A parked pair touching a circle, with no motion at all.
    const PlanPair parked{"pair1", {at(0.0, {100.0, 150.0}), at(3.0, {100.0, 150.0})}};
    const Scenario circle = worldFor({parked}, {Obstacle::circle({100.0, 165.0}, 10.0)});
    const auto still = check(circle, planOf({parked}));
    BOOST_CHECK_MESSAGE(matching(still, "obstacles[0]").size() == 1, describe(still));

    // 0.01 px below the path: valid, although every interval near the box needs bisecting.
    const Scenario margin = worldFor({crossing()}, {Obstacle::rectangle({200.0, 139.99}, {40.0, 10.0}, 0.0)});
    const auto passes = check(margin, planOf({crossing()}));
    BOOST_CHECK_MESSAGE(passes.empty(), describe(passes));

    // The same with a disc's side: a circle 0.01 px from robot j's disc at the end pose.
    const Scenario round = worldFor({crossing()}, {Obstacle::circle({300.0 + 10.0 + 5.0 + 10.0 + 0.01, 150.0}, 10.0)});
    const auto passesToo = check(round, planOf({crossing()}));
    BOOST_CHECK_MESSAGE(passesToo.empty(), describe(passesToo));
}

BOOST_AUTO_TEST_CASE(a_non_convex_polygon_is_not_its_hull)
{
    // A U-shaped polygon open upwards; the pair drives down into the notch, which is 40 px wide.
    const std::vector<Vec2> u{{150.0, 50.0}, {250.0, 50.0}, {250.0, 200.0}, {230.0, 200.0},
                              {230.0, 80.0}, {170.0, 80.0}, {170.0, 200.0}, {150.0, 200.0}};
    const PlanPair into{"pair1", {at(0.0, {200.0, 250.0}, 0.5 * kPi), at(7.0, {200.0, 110.0}, 0.5 * kPi)}};
    const auto clear = check(worldFor({into}, {Obstacle::polygon(u)}), planOf({into}));
    BOOST_CHECK_MESSAGE(clear.empty(), describe(clear));

    // Driving on into the bottom of the U is caught.
    const PlanPair deeper{"pair1", {at(0.0, {200.0, 250.0}, 0.5 * kPi), at(9.0, {200.0, 70.0}, 0.5 * kPi)}};
    const auto hit = check(worldFor({deeper}, {Obstacle::polygon(u)}), planOf({deeper}));
    BOOST_CHECK_MESSAGE(matching(hit, "obstacles[0]").size() == 1, describe(hit));
}

BOOST_AUTO_TEST_CASE(too_fast_is_caught_between_waypoints)
{
    // 300 px in 10 s: 30 px/s.
    const PlanPair fast{"pair1", {at(0.0, {50.0, 150.0}), at(10.0, {350.0, 150.0})}};
    const auto violations = check(worldFor({fast}), planOf({fast}));
    BOOST_CHECK_MESSAGE(matching(violations, "is faster than robot.max_speed").size() == 1, describe(violations));

    // Nearly half a turn in place in 1.3 s: each robot travels a chord of < 20 px (< 16 px/s on average),
    // but its speed on the arc is (pi - 0.01) / 1.3 * 10 = 24.09 px/s.
    const Vec2 center(200.0, 150.0);
    const PlanPair spin{"pair1", {at(0.0, center, 0.0), at(1.3, center, kPi - 0.01)}};
    const Waypoint &a = spin.waypoints[0], &b = spin.waypoints[1];
    BOOST_REQUIRE_LT(std::hypot(b[3] - a[3], b[4] - a[4]) / 1.3, 20.0);
    const auto spun = check(worldFor({spin}), planOf({spin}));
    const auto fastHits = matching(spun, "is faster than robot.max_speed");
    BOOST_REQUIRE_MESSAGE(fastHits.size() == 1, describe(spun));
    BOOST_CHECK_MESSAGE(fastHits[0].what.find("reaches 24.08") != std::string::npos, fastHits[0].what);

    // Turning at 0.85 rad/s while the centre moves at 12 px/s along +x: robot j's speed peaks at
    // 12 + 8.5 = 20.5 px/s when its heading is -pi/2, at t = 1.8 s, the three-quarter point; at both
    // waypoints and at the midpoint it is below 19.9 px/s.
    const double omega = 0.85, peak = 1.8, duration = 2.4;
    const double heading0 = -0.5 * kPi - omega * peak;
    const PlanPair sweep{"pair1",
                         {at(0.0, center, heading0), at(duration, center + Vec2(12.0 * duration, 0.0),
                                                         heading0 + omega * duration)}};
    const auto swept = check(worldFor({sweep}), planOf({sweep}));
    const auto sweepHits = matching(swept, "robot j is faster");
    BOOST_REQUIRE_MESSAGE(sweepHits.size() == 1, describe(swept));
    BOOST_CHECK_MESSAGE(sweepHits[0].what.find("reaches 20.5 px/s at t=1.8") != std::string::npos, sweepHits[0].what);
    BOOST_CHECK_GT(sweepHits[0].time, 1.2);
    BOOST_CHECK_LT(sweepHits[0].time, duration);

    // A turn at exactly the limit (2 rad/s at 10 px from the centre) passes.
    const PlanPair limit{"pair1", {at(0.0, center, 0.0), at(0.75, center, 1.5)}};
    const auto atLimit = check(worldFor({limit}), planOf({limit}));
    BOOST_CHECK_MESSAGE(atLimit.empty(), describe(atLimit));
}

BOOST_AUTO_TEST_CASE(bad_start_is_caught)
{
    const PlanPair pair = crossing();
    PlanPair moved = pair;
    moved.waypoints[0][1] += 0.01;
    const auto violations = check(worldFor({pair}), planOf({moved}));
    BOOST_CHECK_MESSAGE(matching(violations, "does not begin at its start").size() == 1, describe(violations));

    // Within 1e-6 px is the start.
    PlanPair nudged = pair;
    nudged.waypoints[0][1] += 1e-7;
    const auto fine = check(worldFor({pair}), planOf({nudged}));
    BOOST_CHECK_MESSAGE(fine.empty(), describe(fine));
}

BOOST_AUTO_TEST_CASE(bad_separation_is_caught)
{
    // The centres 21 px apart half way (tolerance 0.5 px around 20 px).
    const PlanPair stretched{"pair1",
                             {at(0.0, {100.0, 150.0}), at(5.0, {180.0, 150.0}, 0.0, 21.0), at(10.0, {260.0, 150.0})}};
    const auto violations = check(worldFor({stretched}), planOf({stretched}));
    const auto hits = matching(violations, "px apart at waypoint 1");
    BOOST_REQUIRE_MESSAGE(hits.size() == 1, describe(violations));
    BOOST_CHECK_EQUAL(hits[0].time, 5.0);

    // 20.4 px is within the tolerance.
    const PlanPair within{"pair1",
                          {at(0.0, {100.0, 150.0}), at(5.0, {180.0, 150.0}, 0.0, 20.4), at(10.0, {260.0, 150.0})}};
    const auto fine = check(worldFor({within}), planOf({within}));
    BOOST_CHECK_MESSAGE(fine.empty(), describe(fine));
}

BOOST_AUTO_TEST_CASE(a_pair_with_bad_separation_is_left_out_of_the_motion_checks, *boost::unit_test::timeout(60))
{
    // Found by fuzz_plan_reader: robot j 1e9 px away for one waypoint. The motion checks' bound grows with
    // the centre distance, so checking this pair's motion took minutes; the pair is reported for its
    // centre distance and not simulated (it would also be faster than the limit and leave the world).
    PlanPair far = crossing();
    far.waypoints.insert(far.waypoints.begin() + 1, Waypoint{5.0, 190.0, 150.0, 1e9, 150.0});
    const auto violations = check(worldFor({crossing()}), planOf({far}, PlanStatus::Approximate));
    BOOST_REQUIRE_MESSAGE(violations.size() == 1, describe(violations));
    BOOST_TEST(violations[0].what.find("px apart at waypoint 1") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_long_graze_is_stopped_by_the_work_budget, *boost::unit_test::timeout(60))
{
    // Found by fuzz_plan_reader: a pair sliding 200 px along the bottom of the world with 1.5e-5 px of
    // clearance needs about 200 / 3e-5 (millions of) interval splits to certify. With a budget of 20,000 the
    // validator stops and says so; the plan is not accepted.
    const PlanPair graze{"pair1", {at(0.0, {100.0, 5.0 + 1.5e-5}), at(10.0, {300.0, 5.0 + 1.5e-5})}};
    const Scenario world = worldFor({graze});
    const auto stopped = PlanValidator(world, 20000).validate(planOf({graze}));
    BOOST_REQUIRE_MESSAGE(stopped.size() == 1, describe(stopped));
    BOOST_TEST(stopped[0].pair == "pair1");
    BOOST_TEST(stopped[0].what.find("against the world bounds was stopped") != std::string::npos, stopped[0].what);
    BOOST_TEST(stopped[0].what.find("work budget of 20000 interval splits is spent") != std::string::npos);
    BOOST_TEST(stopped[0].time >= 0.0);
    BOOST_TEST(stopped[0].time < 10.0);

    // The same motion well inside the world needs far fewer splits.
    const PlanPair clear = crossing();
    const auto fine = PlanValidator(worldFor({clear}), 20000).validate(planOf({clear}));
    BOOST_CHECK_MESSAGE(fine.empty(), describe(fine));

    // A grazing contact below the resolution (no budget limit in sight) is still reported as too close.
    const PlanPair touching{"pair1", {at(0.0, {100.0, 5.0 + 1e-7}), at(10.0, {300.0, 5.0 + 1e-7})}};
    const auto close = PlanValidator(worldFor({touching}), 20000).validate(planOf({touching}));
    BOOST_CHECK_MESSAGE(matching(close, "world bounds").size() == 1, describe(close));
    BOOST_CHECK_MESSAGE(matching(close, "work budget").empty(), describe(close));
}

BOOST_AUTO_TEST_CASE(a_zero_work_budget_is_refused)
{
    const Scenario world = worldFor({crossing()});
    BOOST_CHECK_EXCEPTION(PlanValidator(world, 0), ModelError, [](const ModelError &e) {
        return e.field() == "workBudget" && std::string(e.what()).find("got 0") != std::string::npos;
    });
}

BOOST_AUTO_TEST_CASE(bad_times_are_caught)
{
    const PlanPair unsorted{"pair1", {at(0.0, {100.0, 150.0}), at(2.0, {120.0, 150.0}), at(1.0, {130.0, 150.0})}};
    const auto violations = check(worldFor({unsorted}), planOf({unsorted}));
    BOOST_CHECK_MESSAGE(matching(violations, "times must strictly increase").size() == 1, describe(violations));

    const PlanPair repeated{"pair1", {at(0.0, {100.0, 150.0}), at(1.0, {110.0, 150.0}), at(1.0, {110.0, 150.0})}};
    const auto same = check(worldFor({repeated}), planOf({repeated}));
    BOOST_CHECK_MESSAGE(matching(same, "times must strictly increase").size() == 1, describe(same));

    const PlanPair late{"pair1", {at(0.5, {100.0, 150.0}), at(2.0, {120.0, 150.0})}};
    const auto lateStart = check(worldFor({late}), planOf({late}));
    BOOST_CHECK_MESSAGE(matching(lateStart, "not at t=0").size() == 1, describe(lateStart));
}

BOOST_AUTO_TEST_CASE(leaving_the_bounds_is_caught)
{
    // Turning near the top edge (y = 300): both end poses reach y <= 294.5, but at heading pi/2 robot j's
    // disc reaches y = 303.
    const Vec2 center(200.0, 288.0);
    const PlanPair turn{"pair1", {at(0.0, center, 0.0), at(2.0, center, 3.0)}};
    const auto violations = check(worldFor({turn}), planOf({turn}));
    const auto hits = matching(violations, "world bounds");
    BOOST_REQUIRE_MESSAGE(hits.size() == 1, describe(violations));
    BOOST_CHECK_GT(hits[0].time, 0.0);
    BOOST_CHECK_LT(hits[0].time, 2.0);
    BOOST_CHECK_EQUAL(violations.size(), 1u);

    // Touching the edge: the pair's top at exactly y = 300.
    const PlanPair edge{"pair1", {at(0.0, {100.0, 295.0}), at(5.0, {200.0, 295.0})}};
    const auto touching = check(worldFor({edge}), planOf({edge}));
    BOOST_CHECK_MESSAGE(matching(touching, "world bounds").size() == 1, describe(touching));
}

BOOST_AUTO_TEST_CASE(pairs_crossing_each_other_are_caught)
{
    // pair1 left to right along y = 150, pair2 bottom to top along x = 200: both at (200, 150) at t = 5.
    const PlanPair pair1 = crossing("pair1");
    const PlanPair pair2{"pair2", {at(0.0, {200.0, 50.0}), at(10.0, {200.0, 250.0})}};
    const auto violations = check(worldFor({pair1, pair2}), planOf({pair1, pair2}));
    const auto hits = matching(violations, "pair2");
    BOOST_REQUIRE_MESSAGE(hits.size() == 1, describe(violations));
    BOOST_CHECK_EQUAL(hits[0].pair, "pair1");
    BOOST_CHECK_GT(hits[0].time, 3.0);
    BOOST_CHECK_LT(hits[0].time, 5.0);

    // pair2 waits until pair1 has passed: valid.
    const PlanPair later{"pair2", {at(0.0, {200.0, 50.0}), at(10.0, {200.0, 50.0}), at(20.0, {200.0, 250.0})}};
    const auto fine = check(worldFor({pair1, later}), planOf({pair1, later}));
    BOOST_CHECK_MESSAGE(fine.empty(), describe(fine));

    // pair2 runs (vertically, along x = 200) through pair1, which waits at (200, 100) for the whole plan;
    // at the segment's midpoint pair2 is already past it.
    const PlanPair waits{"pair1", {at(0.0, {200.0, 100.0}), at(10.0, {200.0, 100.0})}};
    const PlanPair runs{"pair2", {at(0.0, {200.0, 40.0}, 0.5 * kPi), at(10.0, {200.0, 240.0}, 0.5 * kPi)}};
    const auto runOver = check(worldFor({waits, runs}), planOf({waits, runs}));
    const auto runHits = matching(runOver, "pair2");
    BOOST_REQUIRE_MESSAGE(runHits.size() == 1, describe(runOver));
    // pair2's top (its centre + 15 px) reaches pair1's bottom (y = 95) at t = 2 s.
    BOOST_CHECK_GE(runHits[0].time, 2.0 - 1e-3);
    BOOST_CHECK_LE(runHits[0].time, 2.1);

    // pair2 arrives at t = 6 in pair1's way and stays there: an obstacle to pair1 after its last waypoint,
    // which pair1 reaches at t = 8.
    const PlanPair parks{"pair2", {at(0.0, {200.0, 50.0}), at(6.0, {200.0, 150.0}, 0.5 * kPi)}};
    const PlanPair slow{"pair1", {at(0.0, {20.0, 150.0}), at(18.0, {380.0, 150.0})}};
    const auto blocked = check(worldFor({slow, parks}), planOf({slow, parks}));
    const auto blockedHits = matching(blocked, "pair2");
    BOOST_REQUIRE_MESSAGE(blockedHits.size() == 1, describe(blocked));
    BOOST_CHECK_GT(blockedHits[0].time, 6.0);
    BOOST_CHECK_LT(blockedHits[0].time, 8.1);
}

BOOST_AUTO_TEST_CASE(a_moving_obstacle_running_into_a_parked_pair_is_caught)
{
    // pair1 arrives at t = 2 at (100, 150); pair2 keeps moving elsewhere until t = 10. A circle of radius 10
    // starts at (100, 50) and moves up at 10 px/s: it reaches the parked pair (lowest point y = 145) at
    // t = 8.5 s.
    const PlanPair parked{"pair1", {at(0.0, {60.0, 150.0}), at(2.0, {100.0, 150.0})}};
    const PlanPair busy{"pair2", {at(0.0, {250.0, 250.0}), at(10.0, {350.0, 250.0})}};
    const Obstacle runner = Obstacle::circle({100.0, 50.0}, 10.0, ObstacleMotion::linear({0.0, 10.0}));
    const auto violations = check(worldFor({parked, busy}, {runner}), planOf({parked, busy}));
    const auto hits = matching(violations, "obstacles[0]");
    BOOST_REQUIRE_MESSAGE(hits.size() == 1, describe(violations));
    BOOST_CHECK_EQUAL(hits[0].pair, "pair1");
    BOOST_CHECK_GE(hits[0].time, 8.5 - 1e-3);
    BOOST_CHECK_LE(hits[0].time, 8.6);

    // Moving the other way, it never comes near.
    const Obstacle away = Obstacle::circle({100.0, 50.0}, 10.0, ObstacleMotion::linear({0.0, -3.0}));
    const auto fine = check(worldFor({parked, busy}, {away}), planOf({parked, busy}));
    BOOST_CHECK_MESSAGE(fine.empty(), describe(fine));
}

BOOST_AUTO_TEST_CASE(plan_level_checks)
{
    const PlanPair pair = crossing();
    const Scenario scenario = worldFor({pair});

    Plan wrong = planOf({pair});
    wrong.format = "twinmcs-plan/2";
    wrong.scenario = "other-world";
    const auto violations = check(scenario, wrong);
    BOOST_CHECK_MESSAGE(matching(violations, "format").size() == 1, describe(violations));
    BOOST_CHECK_MESSAGE(matching(violations, "other-world").size() == 1, describe(violations));

    // Unknown, repeated and missing pairs.
    PlanPair stranger = pair;
    stranger.name = "pair9";
    const auto unknown = check(scenario, planOf({stranger}));
    BOOST_CHECK_MESSAGE(matching(unknown, "not a pair of the scenario").size() == 1, describe(unknown));
    BOOST_CHECK_MESSAGE(matching(unknown, "pair1 is missing").size() == 1, describe(unknown));
    const auto twice = check(scenario, planOf({pair, pair}));
    BOOST_CHECK_MESSAGE(matching(twice, "more than once").size() == 1, describe(twice));

    // Status exact requires arrival; approximate does not.
    const PlanPair halfway{"pair1", {at(0.0, {100.0, 150.0}), at(5.0, {200.0, 150.0})}};
    const auto exact = check(scenario, planOf({halfway}, PlanStatus::Exact));
    BOOST_CHECK_MESSAGE(matching(exact, "status is exact").size() == 1, describe(exact));
    const auto approximate = check(scenario, planOf({halfway}, PlanStatus::Approximate));
    BOOST_CHECK_MESSAGE(approximate.empty(), describe(approximate));

    // No path: nothing to check but the format; exact with no pairs is a violation.
    Plan timeout = planOf({}, PlanStatus::Timeout);
    timeout.message = "no path";
    const auto none = check(scenario, timeout);
    BOOST_CHECK_MESSAGE(none.empty(), describe(none));
    const auto empty = check(scenario, planOf({}, PlanStatus::Exact));
    BOOST_CHECK_MESSAGE(matching(empty, "no pairs").size() == 1, describe(empty));
}

BOOST_AUTO_TEST_CASE(a_plan_read_from_json_validates)
{
    const PlanPair pair{"pair1",
                        {at(0.0, {40.0, 60.0}), at(2.5, {80.0, 70.0}, 0.2), at(7.0, {150.0, 100.0}, 0.6, 19.8)}};
    Plan plan = planOf({pair});
    plan.metrics["pair1"] = {{"path_length", 123.0}, {"steps", 2}, {"turns", 1}};
    const Plan read = readPlanJson(writePlanJson(plan), "plan.json");
    const auto violations = check(worldFor({pair}), read);
    BOOST_CHECK_MESSAGE(violations.empty(), describe(violations));
}

BOOST_AUTO_TEST_CASE(goal_misses_tell_how_far_each_pair_ends_from_its_goal)
{
    const PlanPair pair = crossing();
    const Scenario scenario = worldFor({pair});
    const PlanValidator validator(scenario);
    // A pair at its goal misses nothing, whatever the status.
    BOOST_TEST(validator.goalMisses(planOf({pair})).empty());
    BOOST_TEST(validator.goalMisses(planOf({pair}, PlanStatus::Approximate)).empty());

    // Half-way: both robots end the same distance from their goals.
    const Waypoint goal = pair.waypoints.back();
    const Vec2 goalCenter(0.5 * (goal[1] + goal[3]), 0.5 * (goal[2] + goal[4]));
    const PlanPair shifted{"pair1", {pair.waypoints.front(), at(5.0, goalCenter - Vec2(41.25, 0.0))}};
    const std::vector<GoalMiss> misses = validator.goalMisses(planOf({shifted}, PlanStatus::Approximate));
    BOOST_TEST_REQUIRE(misses.size() == 1u);
    BOOST_TEST(misses[0].pair == "pair1");
    BOOST_TEST(std::abs(misses[0].distance() - 41.25) <= 1e-9);
    BOOST_TEST(std::abs(misses[0].robotI - misses[0].robotJ) <= 1e-9);

    // Within goal_tolerance (2 px) is at the goal; just beyond it is not.
    const PlanPair near{"pair1", {pair.waypoints.front(), at(5.0, goalCenter - Vec2(1.999, 0.0))}};
    BOOST_TEST(validator.goalMisses(planOf({near})).empty());
    const PlanPair beyond{"pair1", {pair.waypoints.front(), at(5.0, goalCenter - Vec2(2.001, 0.0))}};
    BOOST_TEST(validator.goalMisses(planOf({beyond})).size() == 1u);

    // Pairs the scenario does not have are left to validate().
    PlanPair stranger = shifted;
    stranger.name = "pair9";
    BOOST_TEST(validator.goalMisses(planOf({stranger})).empty());
}
