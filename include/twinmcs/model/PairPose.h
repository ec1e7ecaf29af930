// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/PairSpec.h>
#include <twinmcs/model/Vec2.h>

#include <cmath>

namespace twinmcs
{
    /**
     * The pose of one robot pair and its stick: the stick centre (midpoint of the two robot centres, px),
     * its heading (direction from robot i to robot j, rad, CCW from +x) and the centre distance (px).
     */
    struct PairPose
    {
        /** The stick centre, px. */
        Vec2 center{Vec2::Zero()};
        /** The direction from robot i to robot j, rad. */
        double heading{0.0};
        /** The distance between the robot centres, px. */
        double separation{0.0};

        /** Unit vector along the heading. */
        Vec2 axis() const
        {
            return {std::cos(heading), std::sin(heading)};
        }
        /** Centre of robot i, px. */
        Vec2 robotI() const
        {
            return center - 0.5 * separation * axis();
        }
        /** Centre of robot j, px. */
        Vec2 robotJ() const
        {
            return center + 0.5 * separation * axis();
        }
        /** The pose whose robots sit at placement.i and placement.j. */
        static PairPose fromPlacement(const PairPlacement &placement)
        {
            const Vec2 d = placement.j - placement.i;
            return {0.5 * (placement.i + placement.j), std::atan2(d.y(), d.x()), d.norm()};
        }
    };
}  // namespace twinmcs
