// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/ObstacleMotion.h>
#include <twinmcs/model/Vec2.h>

#include <cstddef>
#include <vector>

namespace twinmcs
{
    /**
     * One convex piece of an obstacle at t = 0: a circle (center, radius) or a convex polygon (vertices,
     * counter-clockwise, no three collinear), with the index of the obstacle it belongs to and that
     * obstacle's motion (the piece translates rigidly with it).
     */
    class ConvexPiece
    {
    public:
        /** @throws ModelError unless radius > 0 and finite. */
        static ConvexPiece circle(const Vec2 &center, double radius, std::size_t obstacle, const ObstacleMotion &motion);
        /** @throws ModelError unless vertices form a strictly convex CCW polygon of >= 3 vertices. */
        static ConvexPiece polygon(std::vector<Vec2> vertices, std::size_t obstacle, const ObstacleMotion &motion);

        /** True for a circle, false for a polygon. */
        bool isCircle() const { return vertices_.empty(); }
        /** A circle's centre at t = 0, px. */
        const Vec2 &center() const { return center_; }
        /** A circle's radius, px. */
        double radius() const { return radius_; }
        /** A polygon's vertices at t = 0, counter-clockwise, px (empty for a circle). */
        const std::vector<Vec2> &vertices() const { return vertices_; }
        /** The index of the scenario obstacle the piece belongs to. */
        std::size_t obstacle() const { return obstacle_; }
        /** That obstacle's motion. */
        const ObstacleMotion &motion() const { return motion_; }
        ///@{
        /** Axis-aligned bounds at t = 0: min and max corners, px. */
        const Vec2 &aabbMin() const { return aabbMin_; }
        const Vec2 &aabbMax() const { return aabbMax_; }
        ///@}

    private:
        ConvexPiece() = default;
        Vec2 center_{Vec2::Zero()};
        double radius_{0.0};
        std::vector<Vec2> vertices_;
        std::size_t obstacle_{0};
        ObstacleMotion motion_;
        Vec2 aabbMin_{Vec2::Zero()};
        Vec2 aabbMax_{Vec2::Zero()};
    };
}  // namespace twinmcs
