// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Vec2.h>

#include <vector>

namespace twinmcs
{
    /**
     * How an obstacle's reference point moves for t >= 0 (FORMATS.md section 1). Shape and angle never
     * change. A default-constructed motion is static.
     */
    class ObstacleMotion
    {
    public:
        /** The kinds of motion. */
        enum class Type
        {
            Static,
            Linear,
            Waypoints
        };
        /** What a waypoint motion does at the end of its polyline. */
        enum class Cycle
        {
            Loop,
            PingPong,
            Stop
        };

        /** A static obstacle. */
        ObstacleMotion() = default;

        /** position(t) = start + velocity * t. @throws ModelError if velocity is not finite. */
        static ObstacleMotion linear(const Vec2 &velocity);

        /**
         * The reference point travels along `points` (points[0] is where it is at t = 0) at `speed` px/s.
         * @throws ModelError if fewer than 2 points, a non-finite point, or speed not finite and positive.
         */
        static ObstacleMotion waypoints(std::vector<Vec2> points, double speed, Cycle cycle);

        /** Static, linear or waypoints. */
        Type type() const { return type_; }
        /** True for a static obstacle. */
        bool isStatic() const { return type_ == Type::Static; }
        /** A linear motion's velocity, px/s. */
        const Vec2 &velocity() const { return velocity_; }
        /** A waypoints motion's polyline, px; for Cycle::Loop the first point is repeated at the end. */
        const std::vector<Vec2> &points() const { return points_; }
        /** A waypoints motion's speed, px/s. */
        double speed() const { return speed_; }
        /** What a waypoints motion does at the end of its polyline. */
        Cycle cycle() const { return cycle_; }

        /** Displacement (px) of the reference point at time t (s) from where it is at t = 0; t < 0 acts as 0. */
        Vec2 displacementAt(double t) const;

        /** An upper bound on the reference point's speed (px/s); 0 for a static obstacle. */
        double maxSpeed() const;

    private:
        Type type_{Type::Static};
        Vec2 velocity_{Vec2::Zero()};
        std::vector<Vec2> points_;
        std::vector<double> cumulative_;  // arc length at each waypoint, px
        double speed_{0.0};
        Cycle cycle_{Cycle::Stop};
    };
}  // namespace twinmcs
