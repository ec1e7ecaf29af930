// SPDX-License-Identifier: BSD-3-Clause
// Planar shapes as FCL prisms, and FCL's boolean collision test (private to src/validity).
#pragma once

#include <twinmcs/model/Vec2.h>

#include <fcl/geometry/collision_geometry.h>
#include <fcl/math/geometry.h>

#include <memory>
#include <vector>

namespace twinmcs::detail
{
    /** Every shape is a prism over z in [-1, 1], px. */
    inline constexpr double kSlabHeight = 2.0;

    /** The FCL pose of a planar frame at `position` (px) turned by `angle` (rad) about z. */
    fcl::Transform3d planarTransform(const Vec2 &position, double angle);

    /** FCL's boolean answer: whether `a` at `ta` and `b` at `tb` touch or overlap. */
    bool collide(const fcl::CollisionGeometryd &a, const fcl::Transform3d &ta, const fcl::CollisionGeometryd &b,
                 const fcl::Transform3d &tb);

    /** A convex polygon (counter-clockwise, px) as an FCL prism, its vertices relative to `origin`. */
    std::shared_ptr<const fcl::CollisionGeometryd> prism(const std::vector<Vec2> &polygon, const Vec2 &origin);
}  // namespace twinmcs::detail
