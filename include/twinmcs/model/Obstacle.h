// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/ObstacleMotion.h>
#include <twinmcs/model/Vec2.h>

#include <vector>

namespace twinmcs
{
    /**
     * One obstacle at t = 0: a circle, a rotated rectangle or a simple polygon (either winding), with an
     * optional motion of its reference point (the centre, or a polygon's first vertex).
     */
    class Obstacle
    {
    public:
        /** The obstacle shapes. */
        enum class Shape
        {
            Circle,
            Rectangle,
            Polygon
        };

        /** @throws ModelError ("center", "radius") unless finite, radius > 0. */
        static Obstacle circle(const Vec2 &center, double radius, ObstacleMotion motion = {});

        /**
         * @param center px; @param size width along the rectangle's own x axis and height, px; @param angle
         *        rad, CCW; @param motion how it moves (default: static).
         * @throws ModelError ("center", "size", "angle") unless finite, sizes > 0.
         */
        static Obstacle rectangle(const Vec2 &center, const Vec2 &size, double angle, ObstacleMotion motion = {});

        /**
         * @throws ModelError ("points") with fewer than 3 points, non-finite points, zero area, repeated
         *         vertices or self-crossing edges.
         */
        static Obstacle polygon(std::vector<Vec2> points, ObstacleMotion motion = {});

        /** Circle, rectangle or polygon. */
        Shape shape() const { return shape_; }
        /** Circle or rectangle centre at t = 0, or a polygon's first vertex (the reference point), px. */
        const Vec2 &center() const { return center_; }
        /** Circle radius, px (0 for other shapes). */
        double radius() const { return radius_; }
        /** Rectangle size [width, height], px. */
        const Vec2 &size() const { return size_; }
        /** Rectangle angle, rad. */
        double angle() const { return angle_; }
        /** The outline at t = 0: the polygon's points, or a rectangle's 4 corners counter-clockwise. Empty for circles. */
        const std::vector<Vec2> &outline() const { return outline_; }
        /** How the reference point moves (static by default). */
        const ObstacleMotion &motion() const { return motion_; }

    private:
        Obstacle() = default;
        Shape shape_{Shape::Circle};
        Vec2 center_{Vec2::Zero()};
        double radius_{0.0};
        Vec2 size_{Vec2::Zero()};
        double angle_{0.0};
        std::vector<Vec2> outline_;
        ObstacleMotion motion_;
    };
}  // namespace twinmcs
