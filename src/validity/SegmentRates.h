// SPDX-License-Identifier: BSD-3-Clause
// How fast a pair moves on one waypoint segment (private to src/validity).
#pragma once

#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/model/Vec2.h>

#include <cstddef>

namespace twinmcs::detail
{
    /** How a pair moves on the segment holding time t: constant rates. */
    struct SegmentRates
    {
        /** The stick centre's velocity, px/s. */
        Vec2 centerVelocity{Vec2::Zero()};
        /** The heading's rate, rad/s. */
        double turnRate{0.0};
        /** The centre distance's rate, px/s. */
        double stretchRate{0.0};
        /** The larger centre distance of the segment's two ends, px. */
        double maxSeparation{0.0};

        /**
         * The rates of waypoint segment [k - 1, k] of `trajectory`; for k = 0 (after the end) the pair stands
         * still at its last waypoint.
         */
        static SegmentRates ofSegment(const PairTrajectory &trajectory, std::size_t k);

        /**
         * The bound of FORMATS.md: no point of a pair with robots of `radius` px and a stick `width` px wide
         * moves faster than this on the segment, px/s.
         */
        double sweepRate(double radius, double width) const;
    };

    /** The waypoint segment [k - 1, k] of `trajectory` holding time `t` (s), or 0 if t is at or after the end. */
    std::size_t segmentAt(const PairTrajectory &trajectory, double t);
}  // namespace twinmcs::detail
