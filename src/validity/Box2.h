// SPDX-License-Identifier: BSD-3-Clause
// Axis-aligned boxes for the validator's broad phase (private to src/validity).
#pragma once

#include <twinmcs/model/Vec2.h>
#include <twinmcs/model/WorldBounds.h>

#include <vector>

namespace twinmcs::detail
{
    /** An axis-aligned box in the plane, px. */
    struct Box2
    {
        /** The lower-left corner, px. */
        Vec2 min;
        /** The upper-right corner, px. */
        Vec2 max;

        /** The smallest box holding `points` (not empty). */
        static Box2 around(const std::vector<Vec2> &points)
        {
            Box2 box{points.front(), points.front()};
            for (const Vec2 &p : points)
            {
                box.min = box.min.cwiseMin(p);
                box.max = box.max.cwiseMax(p);
            }
            return box;
        }

        /** True if the closed boxes share a point. */
        bool meets(const Box2 &other) const
        {
            return min.x() <= other.max.x() && other.min.x() <= max.x() && min.y() <= other.max.y() &&
                   other.min.y() <= max.y();
        }

        /** The box moved by `by`, px. */
        Box2 shifted(const Vec2 &by) const
        {
            return {min + by, max + by};
        }

        /** True if the box lies in the open interior of `bounds`. */
        bool strictlyInside(const WorldBounds &bounds) const
        {
            return min.x() > bounds.xmin() && min.y() > bounds.ymin() && max.x() < bounds.xmax() &&
                   max.y() < bounds.ymax();
        }
    };
}  // namespace twinmcs::detail
