// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/PairPose.h>

#include <array>
#include <vector>

namespace twinmcs
{
    /** One plan waypoint: [t, x_i, y_i, x_j, y_j] (s, px). */
    using Waypoint = std::array<double, 5>;

    /**
     * The motion of one pair given by its plan waypoints, with the interpolation of FORMATS.md section 2:
     * between two waypoints the stick centre moves on a straight line at constant speed, the heading turns
     * at a constant rate along the shorter arc, and the centre distance changes linearly. Before the first
     * waypoint the pair is at its first waypoint, after the last one at its last.
     */
    class PairTrajectory
    {
    public:
        /** @throws ModelError ("waypoints") if empty, a value is not finite, or times do not strictly increase. */
        explicit PairTrajectory(std::vector<Waypoint> waypoints);

        /** The waypoints, times strictly increasing. */
        const std::vector<Waypoint> &waypoints() const { return waypoints_; }
        /** Number of segments (waypoints - 1). */
        std::size_t segmentCount() const { return waypoints_.size() - 1; }
        /** The time of the first waypoint, s. */
        double startTime() const { return waypoints_.front()[0]; }
        /** The time of the last waypoint, s. */
        double endTime() const { return waypoints_.back()[0]; }
        /** The pose at waypoint k. */
        PairPose poseAtWaypoint(std::size_t k) const;
        /** The pose at time t (s). */
        PairPose poseAt(double t) const;

        /**
         * The pose a fraction u in [0, 1] of the way from `from` to `to`: centre and separation linear, heading
         * along the shorter arc. Headings are first wrapped into [-pi, pi) as in OMPL's SO2 space; for a
         * difference of exactly pi the heading then turns the direct way between the wrapped values, as OMPL
         * does. The result's heading is in [-pi, pi).
         */
        static PairPose interpolate(const PairPose &from, const PairPose &to, double u);

        /** The signed heading change from `from` to `to` along the arc that interpolate() takes, rad. */
        static double headingDelta(double from, double to);

        /**
         * The least duration (s) of the motion from `from` to `to` (interpolate()) that keeps every robot
         * centre at or below maxSpeed (px/s, > 0): a robot centre moves with velocity
         * dc/dt +- (ds/dt / 2) axis +- (s / 2)(dheading/dt) normal, so its speed is at most
         * (|dc| + hypot(s_max dheading / 2, ds / 2)) / T, s_max the larger separation.
         */
        static double minimumDuration(const PairPose &from, const PairPose &to, double maxSpeed);

        /** The pose of waypoint w. */
        static PairPose poseOf(const Waypoint &w);

    private:
        std::vector<Waypoint> waypoints_;
    };
}  // namespace twinmcs
