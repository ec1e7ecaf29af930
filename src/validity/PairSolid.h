// SPDX-License-Identifier: BSD-3-Clause
// A pair at one pose as FCL shapes (private to src/validity).
#pragma once

#include "Box2.h"

#include <twinmcs/model/PairPose.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>

namespace twinmcs::detail
{
    /** The two discs and the stick of a pair at one pose, each grown by some px, as FCL shapes. */
    class PairSolid
    {
    public:
        /**
         * The pair at `pose` with robots of `radius` px and a stick `width` px wide, every shape grown by
         * `inflation` px (the stick by 2 `inflation` in length and width).
         */
        PairSolid(const PairPose &pose, double radius, double width, double inflation);

        /** The smallest axis-aligned box holding the grown shapes. */
        const Box2 &bounds() const
        {
            return bounds_;
        }

        /** Whether a grown shape touches `geometry` at `tf` (FCL). */
        bool collides(const fcl::CollisionGeometryd &geometry, const fcl::Transform3d &tf) const;

        /** Whether a grown shape touches one of `other` (bounding boxes first, then FCL). */
        bool collides(const PairSolid &other) const;

    private:
        fcl::Cylinderd disc_;
        fcl::Boxd stick_;
        fcl::Transform3d discI_;
        fcl::Transform3d discJ_;
        fcl::Transform3d stickPose_;
        Box2 bounds_;
    };
}  // namespace twinmcs::detail
