// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE model
#include <boost/test/unit_test.hpp>

#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>

#include <cmath>
#include <string>

using namespace twinmcs;

namespace
{
    bool fieldIs(const ModelError &e, const std::string &field, const std::string &reasonPart)
    {
        return e.field() == field && e.reason().find(reasonPart) != std::string::npos;
    }

    bool near(const Vec2 &a, const Vec2 &b)
    {
        return (a - b).norm() < 1e-12;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(values_validate_in_constructors)
{
    BOOST_CHECK_EXCEPTION(RobotSpec(-3), ModelError, [](const ModelError &e) { return fieldIs(e, "radius", "-3"); });
    BOOST_CHECK_EXCEPTION(RobotSpec(5, 0), ModelError, [](const ModelError &e) { return fieldIs(e, "max_speed", "positive"); });
    BOOST_CHECK_EXCEPTION(StickSpec(20, 10, 20), ModelError, [](const ModelError &e) { return fieldIs(e, "tolerance", "less"); });
    BOOST_CHECK_EXCEPTION(WorldBounds(0, 0, 0, 5), ModelError, [](const ModelError &e) { return fieldIs(e, "", "xmin"); });
    BOOST_CHECK_EXCEPTION(WorldBounds(0, std::nan(""), 1, 5), ModelError, [](const ModelError &e) { return fieldIs(e, "", "finite"); });
    BOOST_CHECK_EXCEPTION(Obstacle::circle(Vec2(0, 0), -3), ModelError, [](const ModelError &e) {
        return std::string(e.what()) == "radius: must be positive, got -3";
    });
    BOOST_CHECK_EXCEPTION(Obstacle::rectangle(Vec2(0, 0), Vec2(1, 0), 0), ModelError, [](const ModelError &e) { return fieldIs(e, "size[1]", "positive"); });
    BOOST_CHECK_EXCEPTION(PairSpec("bad name", {Vec2(0, 0), Vec2(20, 0)}, {Vec2(0, 0), Vec2(20, 0)}), ModelError,
                          [](const ModelError &e) { return fieldIs(e, "name", "bad name"); });
}

BOOST_AUTO_TEST_CASE(polygons_must_be_simple)
{
    BOOST_CHECK_NO_THROW(Obstacle::polygon({Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(2, 1), Vec2(0, 4)}));
    // A bow tie crosses itself.
    BOOST_CHECK_EXCEPTION(Obstacle::polygon({Vec2(0, 0), Vec2(4, 4), Vec2(4, 0), Vec2(0, 4)}), ModelError,
                          [](const ModelError &e) { return fieldIs(e, "points", "crosses itself"); });
    BOOST_CHECK_EXCEPTION(Obstacle::polygon({Vec2(0, 0), Vec2(4, 0)}), ModelError,
                          [](const ModelError &e) { return fieldIs(e, "points", "at least 3"); });
    BOOST_CHECK_EXCEPTION(Obstacle::polygon({Vec2(0, 0), Vec2(4, 0), Vec2(8, 0)}), ModelError,
                          [](const ModelError &e) { return e.field() == "points"; });
    BOOST_CHECK_EXCEPTION(Obstacle::polygon({Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(4, 0)}), ModelError,
                          [](const ModelError &e) { return fieldIs(e, "points", "repeats"); });
    // A vertex touching a non-adjacent edge.
    BOOST_CHECK_EXCEPTION(Obstacle::polygon({Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(2, 0.0), Vec2(0, 4)}), ModelError,
                          [](const ModelError &e) { return fieldIs(e, "points", "crosses itself"); });
}

BOOST_AUTO_TEST_CASE(rotated_polygons_with_collinear_edges_stay_simple)
{
    // A U whose two top edges lie on one line: rotated and scaled, rounding must not make them cross.
    const std::vector<Vec2> u{Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(7, 10), Vec2(7, 3), Vec2(3, 3), Vec2(3, 10), Vec2(0, 10)};
    int refused = 0;
    for (int k = 0; k < 4000; ++k)
    {
        const double angle = 0.0017 * k, scale = 1.0 + 0.01 * k;
        const Vec2 offset(23.8 + 0.1 * k, 288.0 - 0.05 * k);
        std::vector<Vec2> points;
        for (const Vec2 &p : u)
            points.push_back(offset + scale * Vec2(std::cos(angle) * p.x() - std::sin(angle) * p.y(),
                                                   std::sin(angle) * p.x() + std::cos(angle) * p.y()));
        try
        {
            Obstacle::polygon(points);
        }
        catch (const ModelError &)
        {
            ++refused;
        }
    }
    BOOST_TEST(refused == 0);
}

BOOST_AUTO_TEST_CASE(rectangle_outline_is_rotated_ccw)
{
    const Obstacle r = Obstacle::rectangle(Vec2(10, 20), Vec2(4, 2), M_PI / 2);
    BOOST_TEST_REQUIRE(r.outline().size() == 4u);
    BOOST_TEST(near(r.outline()[0], Vec2(11, 18)));
    BOOST_TEST(near(r.outline()[2], Vec2(9, 22)));
}

BOOST_AUTO_TEST_CASE(obstacle_motions_follow_formats)
{
    const ObstacleMotion linear = ObstacleMotion::linear(Vec2(3, -2));
    BOOST_TEST(near(linear.displacementAt(2.0), Vec2(6, -4)));
    BOOST_TEST(linear.maxSpeed() == std::hypot(3.0, 2.0));
    const std::vector<Vec2> pts{Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)};
    const ObstacleMotion stop = ObstacleMotion::waypoints(pts, 5, ObstacleMotion::Cycle::Stop);
    BOOST_TEST(near(stop.displacementAt(1.0), Vec2(5, 0)));
    BOOST_TEST(near(stop.displacementAt(3.0), Vec2(10, 5)));
    BOOST_TEST(near(stop.displacementAt(100.0), Vec2(10, 10)));
    const ObstacleMotion ping = ObstacleMotion::waypoints(pts, 5, ObstacleMotion::Cycle::PingPong);
    BOOST_TEST(near(ping.displacementAt(5.0), Vec2(10, 5)));  // 25 px: 20 out, 5 back
    BOOST_TEST(near(ping.displacementAt(8.0), Vec2(0, 0)));   // 40 px: back at the start
    const ObstacleMotion loop = ObstacleMotion::waypoints(pts, 5, ObstacleMotion::Cycle::Loop);
    // The loop closes along the segment (10, 10) -> (0, 0), of length 10 sqrt 2.
    const double perimeter = 20.0 + std::sqrt(200.0);
    BOOST_TEST(near(loop.displacementAt(perimeter / 5.0), Vec2(0, 0)));
    BOOST_TEST(near(loop.displacementAt((20.0 + std::sqrt(50.0)) / 5.0), Vec2(5, 5)));
    BOOST_TEST(ObstacleMotion().displacementAt(7.0) == Vec2::Zero());
}

BOOST_AUTO_TEST_CASE(scenario_checks_pairs)
{
    const WorldBounds b(0, 0, 100, 100);
    const PairSpec good("p", {Vec2(10, 10), Vec2(30, 10)}, {Vec2(60, 60), Vec2(80, 60)});
    BOOST_CHECK_NO_THROW(Scenario("s", b, RobotSpec(5), StickSpec(20, 10), 2, {}, {good}));
    BOOST_CHECK_EXCEPTION(Scenario("s", b, RobotSpec(5), StickSpec(20, 10), 2, {}, {}), ModelError,
                          [](const ModelError &e) { return e.field() == "pairs"; });
    BOOST_CHECK_EXCEPTION(Scenario("s", b, RobotSpec(5), StickSpec(20, 10), 2, {}, {good, good}), ModelError,
                          [](const ModelError &e) { return fieldIs(e, "pairs[1].name", "duplicate"); });
    const PairSpec shortStick("q", {Vec2(10, 10), Vec2(29, 10)}, {Vec2(60, 60), Vec2(80, 60)});
    BOOST_CHECK_EXCEPTION(Scenario("s", b, RobotSpec(5), StickSpec(20, 10, 0.5), 2, {}, {shortStick}), ModelError,
                          [](const ModelError &e) { return fieldIs(e, "pairs[0].start", "19 apart"); });
    BOOST_CHECK_EXCEPTION(Scenario("s/x", b, RobotSpec(5), StickSpec(20, 10), 2, {}, {good}), ModelError,
                          [](const ModelError &e) { return e.field() == "name"; });
}

BOOST_AUTO_TEST_CASE(trajectory_interpolates_like_formats)
{
    // Heading from 170 degrees to -170 degrees goes through 180 (the shorter arc), not through 0.
    const double a = 170.0 * M_PI / 180.0, b = -170.0 * M_PI / 180.0;
    const PairPose from{Vec2(0, 0), a, 20.0}, to{Vec2(10, 0), b, 21.0};
    const PairPose mid = PairTrajectory::interpolate(from, to, 0.5);
    BOOST_TEST(std::abs(std::abs(mid.heading) - M_PI) < 1e-12);
    BOOST_TEST(near(mid.center, Vec2(5, 0)));
    BOOST_TEST(mid.separation == 20.5);
    BOOST_TEST(std::abs(PairTrajectory::headingDelta(a, b) - 20.0 * M_PI / 180.0) < 1e-12);

    const PairTrajectory path({{0.0, 0, 0, 20, 0}, {1.0, 10, 0, 30, 0}, {3.0, 10, 10, 30, 10}});
    BOOST_TEST(near(path.poseAt(0.5).robotI(), Vec2(5, 0)));
    BOOST_TEST(near(path.poseAt(2.0).center, Vec2(20, 5)));
    BOOST_TEST(near(path.poseAt(-1.0).robotI(), Vec2(0, 0)));
    BOOST_TEST(near(path.poseAt(9.0).robotJ(), Vec2(30, 10)));
    BOOST_CHECK_THROW(PairTrajectory({{0.0, 0, 0, 20, 0}, {0.0, 1, 0, 21, 0}}), ModelError);
}

BOOST_AUTO_TEST_CASE(plan_status_spellings_round_trip)
{
    for (PlanStatus s : {PlanStatus::Exact, PlanStatus::Approximate, PlanStatus::InvalidStart, PlanStatus::InvalidGoal,
                         PlanStatus::Timeout, PlanStatus::Error})
        BOOST_TEST((planStatusFromString(toString(s)) == s));
    BOOST_TEST(!planStatusFromString("solved").has_value());
    BOOST_TEST(std::string(toString(PlanStatus::InvalidStart)) == "invalid_start");
}
