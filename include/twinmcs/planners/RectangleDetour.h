// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/collision/CollisionWorld.h>
#include <twinmcs/model/Vec2.h>

#include <cstddef>
#include <vector>

namespace twinmcs
{
    /**
     * The obstacle model of the shortest distance algorithm (SDA: A. Ali et al., "An algorithm for
     * multi-robot collision-free navigation based on shortest distance", Robotics and Autonomous Systems 75,
     * 2016): every obstacle replaced by its enclosing axis-aligned rectangle, inflated by a distance, and the
     * remaining distance from a point to a goal: straight if the segment between them crosses no rectangle,
     * else the shortest way around the first rectangle it crosses (via that rectangle's corners, i.e. around
     * its shorter side).
     *
     * A value class built once per problem; remainingDistance() is const, thread-safe and allocation-free.
     * Its cost is linear in the obstacle count (SDA's own model has no broadphase; it is a competitor, not a
     * validity check).
     */
    class RectangleDetour
    {
    public:
        /** An axis-aligned rectangle, px. */
        struct Rectangle
        {
            /** The lower-left corner. */
            Vec2 min;
            /** The upper-right corner. */
            Vec2 max;
        };

        /**
         * The enclosing rectangles of `world`'s obstacles where they are at time t (s), each grown by
         * `inflation` px on every side.
         * @throws ompl::Exception naming inflation and the value unless it is finite and >= 0.
         */
        RectangleDetour(const CollisionWorld &world, double inflation, double t = 0.0);

        /** The inflated rectangles, one per obstacle, in obstacle order. */
        const std::vector<Rectangle> &rectangles() const { return rectangles_; }

        /**
         * The remaining distance (px) from `from` to `to`: |to - from| when the segment crosses the interior of
         * no rectangle; otherwise the length of the shortest path from `from` to `to` around the first
         * rectangle the segment enters (the others are ignored, as SDA does). Rectangles that contain `from` or
         * `to` are ignored (a point inside an inflated rectangle is near, not in, its obstacle).
         */
        double remainingDistance(const Vec2 &from, const Vec2 &to) const;

        /** True if the segment a-b passes through the open interior of `r` (touching its boundary does not). */
        static bool crossesInterior(const Rectangle &r, const Vec2 &a, const Vec2 &b);

    private:
        std::vector<Rectangle> rectangles_;
    };
}  // namespace twinmcs
