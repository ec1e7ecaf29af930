// SPDX-License-Identifier: BSD-3-Clause
// The scenario's obstacles as convex FCL pieces (private to src/validity).
#pragma once

#include "Box2.h"

#include <twinmcs/model/Scenario.h>

#include <fcl/geometry/collision_geometry.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace twinmcs::detail
{
    /** One convex piece of an obstacle as FCL geometry, placed as at t = 0. */
    struct ObstaclePiece
    {
        /** The index of its obstacle in the scenario. */
        std::size_t obstacle;
        /** The piece as a prism (PlanarFcl.h), in its own frame. */
        std::shared_ptr<const fcl::CollisionGeometryd> geometry;
        /** The position of the geometry's frame at t = 0, px. */
        Vec2 position;
        /** The angle of the geometry's frame, rad. */
        double angle;
        /** The piece's bounding box at t = 0, px. */
        Box2 bounds;

        /**
         * The pieces of every obstacle of `scenario`, in obstacle order: one per circle or rectangle, the
         * convex pieces of a polygon.
         * @throws ModelError if a polygon obstacle cannot be decomposed.
         */
        static std::vector<ObstaclePiece> of(const Scenario &scenario);
    };
}  // namespace twinmcs::detail
