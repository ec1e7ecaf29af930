// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_metrics_path_metrics
#include <boost/test/unit_test.hpp>

#include <twinmcs/metrics/PathMetrics.h>

#include <ompl/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace
{
    constexpr double kPi = boost::math::constants::pi<double>();
    constexpr double kDegree = kPi / 180.0;

    /** The waypoint at time t of the pose with stick centre (x, y), heading h (rad) and separation s (px). */
    twinmcs::Waypoint waypoint(double t, double x, double y, double h = 0.0, double s = 20.0)
    {
        const twinmcs::PairPose pose{twinmcs::Vec2(x, y), h, s};
        const twinmcs::Vec2 i = pose.robotI();
        const twinmcs::Vec2 j = pose.robotJ();
        return {t, i.x(), i.y(), j.x(), j.y()};
    }

    /** A path of the stick centre through `points` at fixed heading 0, one second per segment. */
    twinmcs::PairTrajectory centerPath(const std::vector<twinmcs::Vec2> &points)
    {
        std::vector<twinmcs::Waypoint> waypoints;
        for (std::size_t k = 0; k < points.size(); ++k)
        {
            waypoints.push_back(waypoint(static_cast<double>(k), points[k].x(), points[k].y()));
        }
        return twinmcs::PairTrajectory(waypoints);
    }

    /** Polyline approximation of a robot centre's travelled distance, sampling each segment with poseAt(). */
    double sampledRobotLength(const twinmcs::PairTrajectory &path, bool robotJ)
    {
        constexpr int kSamples = 20000;
        const std::vector<twinmcs::Waypoint> &waypoints = path.waypoints();
        double length = 0.0;
        for (std::size_t k = 0; k + 1 < waypoints.size(); ++k)
        {
            const double t0 = waypoints[k][0];
            const double t1 = waypoints[k + 1][0];
            twinmcs::PairPose previous = path.poseAt(t0);
            for (int q = 1; q <= kSamples; ++q)
            {
                const twinmcs::PairPose pose = path.poseAt(q == kSamples ? t1 : t0 + (t1 - t0) * q / kSamples);
                length += robotJ ? (pose.robotJ() - previous.robotJ()).norm()
                                 : (pose.robotI() - previous.robotI()).norm();
                previous = pose;
            }
        }
        return length;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(straight_path_has_no_turns_and_exact_length)
{
    // Three collinear segments along (3, 4): lengths 5, 10, 5.
    const auto path = centerPath({{50, 60}, {53, 64}, {59, 72}, {62, 76}});
    const twinmcs::PairMetrics m = twinmcs::computePairMetrics(path, twinmcs::Vec2(62, 76));
    BOOST_CHECK_EQUAL(m.steps, 3u);
    BOOST_CHECK_EQUAL(m.turns, 0u);
    BOOST_CHECK_EQUAL(m.turns10, 0u);
    BOOST_CHECK_EQUAL(m.turns15, 0u);
    BOOST_CHECK_CLOSE(m.pathLength, 20.0, 1e-12);
    BOOST_CHECK_SMALL(m.deviation, 1e-12);
    BOOST_CHECK_SMALL(m.meanPerpendicularDeviation, 1e-12);
    BOOST_CHECK_CLOSE(m.performance, 3.0 * 3 + 20.0, 1e-12);
}

BOOST_AUTO_TEST_CASE(l_shaped_path_has_one_turn)
{
    // Right 30, then up 40; the reference line runs from (0, 0) to (30, 40).
    const auto path = centerPath({{0, 0}, {30, 0}, {30, 40}});
    const twinmcs::PairMetrics m = twinmcs::computePairMetrics(path, twinmcs::Vec2(30, 40));
    BOOST_CHECK_EQUAL(m.steps, 2u);
    BOOST_CHECK_EQUAL(m.turns, 1u);
    BOOST_CHECK_EQUAL(m.turns10, 1u);
    BOOST_CHECK_EQUAL(m.turns15, 1u);
    BOOST_CHECK_CLOSE(m.pathLength, 70.0, 1e-12);
    BOOST_CHECK_CLOSE(m.deviation, 20.0, 1e-10);
    // Distance from the line: 0 at (0, 0), 24 at (30, 0), 0 at (30, 40); mean = (0.5 * 24 * 70) / 70.
    BOOST_CHECK_CLOSE(m.meanPerpendicularDeviation, 12.0, 1e-10);
    // Eq. 16: 3 * 2 + 2 * 1 + 70.
    BOOST_CHECK_CLOSE(m.performance, 78.0, 1e-12);
}

BOOST_AUTO_TEST_CASE(turn_thresholds)
{
    const auto bend = [](double angle)
    {
        return centerPath({{0, 0}, {10, 0}, {10 + 10 * std::cos(angle), 10 * std::sin(angle)}});
    };
    const auto small = bend(4.0 * kDegree);
    BOOST_CHECK_EQUAL(twinmcs::computePairMetrics(small, twinmcs::Vec2(20, 0)).turns, 0u);
    BOOST_CHECK_EQUAL(twinmcs::countTurns(small, 3.0 * kDegree), 1u);
    BOOST_CHECK_EQUAL(twinmcs::countTurns(small, 5.0 * kDegree), 0u);

    const twinmcs::PairMetrics twelve = twinmcs::computePairMetrics(bend(-12.0 * kDegree), twinmcs::Vec2(20, 0));
    BOOST_CHECK_EQUAL(twelve.turns, 1u);
    BOOST_CHECK_EQUAL(twelve.turns10, 1u);
    BOOST_CHECK_EQUAL(twelve.turns15, 0u);

    // A reversal is a turn of pi.
    const auto back = centerPath({{0, 0}, {10, 0}, {0, 0}});
    BOOST_CHECK_EQUAL(twinmcs::countTurns(back, 179.0 * kDegree), 1u);

    BOOST_CHECK_EXCEPTION(twinmcs::countTurns(small, -0.25), ompl::Exception, [](const ompl::Exception &e)
                          { return std::string(e.what()).find("-0.25") != std::string::npos; });
}

BOOST_AUTO_TEST_CASE(rotation_in_place)
{
    // A quarter turn of the stick around its centre: each robot travels (pi / 2) * (s / 2).
    const twinmcs::PairTrajectory path({waypoint(0.0, 100, 100, 0.0, 20.0), waypoint(2.0, 100, 100, kPi / 2, 20.0)});
    const twinmcs::PairMetrics m = twinmcs::computePairMetrics(path, twinmcs::Vec2(100, 100));
    BOOST_CHECK_EQUAL(m.steps, 1u);
    BOOST_CHECK_EQUAL(m.turns, 0u);
    BOOST_CHECK_CLOSE(m.pathLength, kPi / 2 * 10.0, 1e-9);
    BOOST_CHECK_SMALL(m.deviation, 1e-12);
    BOOST_CHECK_SMALL(m.meanPerpendicularDeviation, 1e-12);

    // Across the seam the shorter arc is taken: from 3 pi / 4 to -3 pi / 4 is a quarter turn too.
    const twinmcs::PairTrajectory seam(
        {waypoint(0.0, 100, 100, 3 * kPi / 4, 20.0), waypoint(1.0, 100, 100, -3 * kPi / 4, 20.0)});
    BOOST_CHECK_CLOSE(twinmcs::computePairMetrics(seam, twinmcs::Vec2(100, 100)).pathLength, kPi / 2 * 10.0, 1e-9);

    // Stretching in place moves each robot by half the change of separation.
    const twinmcs::PairTrajectory stretch({waypoint(0.0, 100, 100, 0.7, 19.5), waypoint(1.0, 100, 100, 0.7, 20.5)});
    BOOST_CHECK_CLOSE(twinmcs::computePairMetrics(stretch, twinmcs::Vec2(100, 100)).pathLength, 0.5, 1e-9);
}

BOOST_AUTO_TEST_CASE(segments_without_centre_motion_are_skipped)
{
    // A wait between two collinear moves.
    const twinmcs::PairTrajectory wait(
        {waypoint(0.0, 0, 0), waypoint(1.0, 10, 0), waypoint(3.0, 10, 0), waypoint(4.0, 20, 0)});
    const twinmcs::PairMetrics m = twinmcs::computePairMetrics(wait, twinmcs::Vec2(20, 0));
    BOOST_CHECK_EQUAL(m.steps, 3u);
    BOOST_CHECK_EQUAL(m.turns, 0u);
    BOOST_CHECK_CLOSE(m.pathLength, 20.0, 1e-12);

    // A rotation in place between two collinear moves: no turn either.
    const twinmcs::PairTrajectory spin({waypoint(0.0, 0, 0, 0.0), waypoint(1.0, 10, 0, 0.0),
                                        waypoint(2.0, 10, 0, 1.0), waypoint(3.0, 20, 0, 1.0)});
    BOOST_CHECK_EQUAL(twinmcs::computePairMetrics(spin, twinmcs::Vec2(20, 0)).turns, 0u);
    BOOST_CHECK_CLOSE(twinmcs::computePairMetrics(spin, twinmcs::Vec2(20, 0)).pathLength, 20.0 + 10.0, 1e-9);

    // A corner with a wait at it is one turn, not two.
    const twinmcs::PairTrajectory corner(
        {waypoint(0.0, 0, 0), waypoint(1.0, 10, 0), waypoint(2.0, 10, 0), waypoint(3.0, 10, 10)});
    BOOST_CHECK_EQUAL(twinmcs::countTurns(corner, 5.0 * kDegree), 1u);
}

BOOST_AUTO_TEST_CASE(single_waypoint_path)
{
    const twinmcs::PairTrajectory still({waypoint(0.0, 5, 5)});
    const twinmcs::PairMetrics m = twinmcs::computePairMetrics(still, twinmcs::Vec2(5, 5));
    BOOST_CHECK_EQUAL(m.steps, 0u);
    BOOST_CHECK_EQUAL(m.turns, 0u);
    BOOST_CHECK_EQUAL(m.pathLength, 0.0);
    BOOST_CHECK_EQUAL(m.performance, 0.0);
    BOOST_CHECK_EQUAL(m.meanPerpendicularDeviation, 0.0);
}

BOOST_AUTO_TEST_CASE(deviation_against_a_distant_goal)
{
    // The path stops short and off the line: deviation may be negative; out and back from the start with a
    // degenerate reference measures the distance from the start centre.
    const auto shortPath = centerPath({{0, 0}, {0, 10}});
    const twinmcs::PairMetrics m = twinmcs::computePairMetrics(shortPath, twinmcs::Vec2(100, 0));
    BOOST_CHECK_CLOSE(m.deviation, 10.0 - 100.0, 1e-10);
    BOOST_CHECK_CLOSE(m.meanPerpendicularDeviation, 5.0, 1e-10);

    const auto outAndBack = centerPath({{0, 0}, {10, 0}, {0, 0}});
    const twinmcs::PairMetrics d = twinmcs::computePairMetrics(outAndBack, twinmcs::Vec2(0, 0));
    BOOST_CHECK_CLOSE(d.deviation, 20.0, 1e-10);
    BOOST_CHECK_CLOSE(d.meanPerpendicularDeviation, 5.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(robot_arc_length_matches_fine_sampling)
{
    // Mixed translation, rotation (either way, across the seam) and stretch: the integrated path length agrees
    // with a fine polyline sampling of the interpolated motion.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> coordinate(0.0, 200.0), heading(-kPi, kPi), separation(19.5, 20.5);
    for (int trial = 0; trial < 20; ++trial)
    {
        std::vector<twinmcs::Waypoint> waypoints;
        for (int k = 0; k < 4; ++k)
        {
            waypoints.push_back(waypoint(k, coordinate(rng), coordinate(rng), heading(rng), separation(rng)));
        }
        const twinmcs::PairTrajectory path(waypoints);
        const twinmcs::PairMetrics m = twinmcs::computePairMetrics(path, twinmcs::Vec2(0, 0));
        const double sampled = 0.5 * (sampledRobotLength(path, false) + sampledRobotLength(path, true));
        BOOST_CHECK_CLOSE(m.pathLength, sampled, 1e-4);
        // The robots travel at least as far as the chords between their waypoints.
        double chords = 0.0;
        for (std::size_t k = 0; k + 1 < waypoints.size(); ++k)
        {
            const twinmcs::PairPose a = twinmcs::PairTrajectory::poseOf(waypoints[k]);
            const twinmcs::PairPose b = twinmcs::PairTrajectory::poseOf(waypoints[k + 1]);
            chords += 0.5 * ((b.robotI() - a.robotI()).norm() + (b.robotJ() - a.robotJ()).norm());
        }
        BOOST_CHECK_GE(m.pathLength, chords * (1.0 - 1e-12));
    }
}
