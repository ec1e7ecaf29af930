// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/model/Vec2.h>

#include <cstddef>

namespace twinmcs
{
    /**
     * Metrics of one pair's timed path (FORMATS.md section 2 `metrics`, ALGORITHMS.md Metrics), all computed
     * under the plan interpolation of FORMATS.md section 2.
     */
    struct PairMetrics
    {
        /** Mean of the two robot centres' travelled distances (arc lengths of their curves), px. */
        double pathLength{0.0};
        /** Number of waypoint segments. */
        std::size_t steps{0};
        /** Turns of the stick centre's direction of travel by more than 5 degrees (see countTurns()). */
        std::size_t turns{0};
        /** Turns by more than 10 degrees. */
        std::size_t turns10{0};
        /** Turns by more than 15 degrees. */
        std::size_t turns15{0};
        /**
         * Travelled length of the stick centre minus the straight-line distance from its start to the goal
         * centre, px (negative for a path that stops short).
         */
        double deviation{0.0};
        /**
         * Mean, over the stick centre's arc length, of its perpendicular distance from the straight line through
         * the start centre and the goal centre, px (its distance from the start centre if the two coincide; 0
         * if the centre never moves).
         */
        double meanPerpendicularDeviation{0.0};
        /** The paper's Eq. 16: 3 * steps + 2 * turns + 1 * pathLength (lower is better). */
        double performance{0.0};
    };

    /**
     * Computes the metrics of one pair's path.
     * @param path the pair's waypoints.
     * @param goalCenter the stick centre at the pair's goal (px): the end of the straight-line reference of
     *        `deviation` and `meanPerpendicularDeviation`, which starts at the path's first stick centre.
     * Robot arc lengths are exact for segments without rotation and integrated numerically (composite
     * Simpson's rule, 64 intervals per segment) otherwise.
     */
    PairMetrics computePairMetrics(const PairTrajectory &path, const Vec2 &goalCenter);

    /**
     * Counts the turns of a path: the interior waypoints at which the direction of travel of the stick centre
     * changes by more than `thresholdRad` (strictly). A segment along which the stick centre moves less than
     * 1e-9 px (a wait, or a rotation or stretch in place) has no direction of travel and is skipped: each
     * moving segment is compared with the previous moving segment, so a wait or an in-place rotation between
     * two collinear moves is no turn, and a turn separated by such segments counts once.
     * @param thresholdRad the largest change that is not a turn, rad (finite, >= 0).
     * @throws ompl::Exception if thresholdRad is negative or not finite.
     */
    std::size_t countTurns(const PairTrajectory &path, double thresholdRad);
}  // namespace twinmcs
