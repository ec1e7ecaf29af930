// SPDX-License-Identifier: BSD-3-Clause
// A plan waypoint read by name (private to src/validity).
#pragma once

#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/model/Vec2.h>

namespace twinmcs::detail
{
    /** What a plan waypoint [t, x_i, y_i, x_j, y_j] holds: its time and the two robot centres. */
    struct TimedCentres
    {
        /** The waypoint's time, s. */
        double time;
        /** Robot i's centre, px. */
        Vec2 robotI;
        /** Robot j's centre, px. */
        Vec2 robotJ;

        /** The time and centres of `w`. */
        static TimedCentres of(const Waypoint &w)
        {
            return {w[0], Vec2(w[1], w[2]), Vec2(w[3], w[4])};
        }
    };
}  // namespace twinmcs::detail
