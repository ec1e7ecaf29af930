// SPDX-License-Identifier: BSD-3-Clause
#include "SegmentRates.h"

#include "TimedCentres.h"

#include <algorithm>
#include <cmath>

namespace twinmcs::detail
{
    SegmentRates SegmentRates::ofSegment(const PairTrajectory &trajectory, std::size_t k)
    {
        SegmentRates rates;
        if (k == 0)
        {
            rates.maxSeparation = trajectory.poseAtWaypoint(trajectory.waypoints().size() - 1).separation;
            return rates;
        }
        const Waypoint &a = trajectory.waypoints()[k - 1], &b = trajectory.waypoints()[k];
        const double dt = TimedCentres::of(b).time - TimedCentres::of(a).time;
        const PairPose from = PairTrajectory::poseOf(a), to = PairTrajectory::poseOf(b);
        rates.centerVelocity = (to.center - from.center) / dt;
        rates.turnRate = PairTrajectory::headingDelta(from.heading, to.heading) / dt;
        rates.stretchRate = (to.separation - from.separation) / dt;
        rates.maxSeparation = std::max(from.separation, to.separation);
        return rates;
    }

    double SegmentRates::sweepRate(double radius, double width) const
    {
        const double half = 0.5 * maxSeparation;
        const double reach = std::max(half + radius, std::hypot(half, 0.5 * width));
        return centerVelocity.norm() + std::abs(turnRate) * reach + 0.5 * std::abs(stretchRate);
    }

    std::size_t segmentAt(const PairTrajectory &trajectory, double t)
    {
        const auto &w = trajectory.waypoints();
        if (w.size() < 2 || t >= trajectory.endTime())
            return 0;
        const auto upper = std::upper_bound(w.begin(), w.end(), t, [](double value, const Waypoint &p) {
            return value < TimedCentres::of(p).time;
        });
        return std::max<std::size_t>(static_cast<std::size_t>(upper - w.begin()), 1);
    }
}  // namespace twinmcs::detail
