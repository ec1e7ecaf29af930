// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Vec2.h>

#include <array>

namespace twinmcs
{
    struct PairPose;

    /**
     * The rigid shape of a robot pair: two discs of radius `robotRadius` at the robot centres and the stick,
     * the rectangle between the centres that is `stickWidth` wide (both px).
     */
    class PairGeometry
    {
    public:
        /** @throws ModelError unless both are finite and positive. */
        PairGeometry(double robotRadius, double stickWidth);

        /** The radius of each robot disc, px. */
        double robotRadius() const { return robotRadius_; }
        /** The width of the stick, px. */
        double stickWidth() const { return stickWidth_; }

        /**
         * The largest distance of any point of the pair from its stick centre when the centres are
         * `separation` apart: max(separation / 2 + radius, hypot(separation / 2, width / 2)), px.
         */
        double reach(double separation) const;

        /** The stick rectangle's corners at `pose`, counter-clockwise. */
        std::array<Vec2, 4> stickCorners(const PairPose &pose) const;

    private:
        double robotRadius_;
        double stickWidth_;
    };
}  // namespace twinmcs
