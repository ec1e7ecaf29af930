// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/metrics/PathMetrics.h>

#include <ompl/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace twinmcs
{
    namespace
    {
        // Below this a stick-centre displacement has no direction (px).
        constexpr double kStill = 1e-9;
        // Composite Simpson's rule intervals per segment (even).
        constexpr int kSimpsonIntervals = 64;

        /** Integrates f over [0, 1] with composite Simpson's rule. */
        template <typename F>
        double integrateUnit(const F &f)
        {
            const double h = 1.0 / kSimpsonIntervals;
            double sum = f(0.0) + f(1.0);
            for (int k = 1; k < kSimpsonIntervals; ++k)
            {
                sum += (k % 2 == 1 ? 4.0 : 2.0) * f(k * h);
            }
            return sum * h / 3.0;
        }

        /** Arc lengths travelled by robot i and robot j along one segment, px. */
        void robotArcLengths(const PairPose &from, const PairPose &to, double &lengthI, double &lengthJ)
        {
            const double dHeading = PairTrajectory::headingDelta(from.heading, to.heading);
            if (dHeading == 0.0)
            {
                // No rotation: both robot centres move on straight lines.
                lengthI = (to.robotI() - from.robotI()).norm();
                lengthJ = (to.robotJ() - from.robotJ()).norm();
                return;
            }
            const Vec2 dCenter = to.center - from.center;
            const double dSeparation = to.separation - from.separation;
            // Robot j = c + s/2 a(theta); its velocity is dc + ds/2 a + s/2 dtheta a_perp; robot i's mirrors it.
            const auto speed = [&](double u, double side)
            {
                const double theta = from.heading + u * dHeading;
                const double s = from.separation + u * dSeparation;
                const Vec2 axis(std::cos(theta), std::sin(theta));
                const Vec2 normal(-axis.y(), axis.x());
                return (dCenter + side * 0.5 * (dSeparation * axis + s * dHeading * normal)).norm();
            };
            lengthI = integrateUnit([&](double u) { return speed(u, -1.0); });
            lengthJ = integrateUnit([&](double u) { return speed(u, 1.0); });
        }

        /** Integral over arc length of the distance of the segment a-b from the reference, px^2. */
        double perpendicularIntegral(const Vec2 &a, const Vec2 &b, const Vec2 &origin, const Vec2 &goal)
        {
            const double length = (b - a).norm();
            const Vec2 direction = goal - origin;
            const double reference = direction.norm();
            if (reference > kStill)
            {
                // The signed distance from the line is linear along the segment.
                const Vec2 normal = Vec2(-direction.y(), direction.x()) / reference;
                const double ha = normal.dot(a - origin);
                const double hb = normal.dot(b - origin);
                if (ha * hb >= 0.0)
                {
                    return 0.5 * (std::abs(ha) + std::abs(hb)) * length;
                }
                return 0.5 * (ha * ha + hb * hb) / (std::abs(ha) + std::abs(hb)) * length;
            }
            // Degenerate reference line: distance from the start centre.
            return length * integrateUnit([&](double u) { return (a + u * (b - a) - origin).norm(); });
        }
    }  // namespace

    std::size_t countTurns(const PairTrajectory &path, double thresholdRad)
    {
        if (!std::isfinite(thresholdRad) || thresholdRad < 0.0)
        {
            throw ompl::Exception("countTurns", "the threshold must be finite and non-negative, given " +
                                                    std::to_string(thresholdRad));
        }
        const std::vector<Waypoint> &waypoints = path.waypoints();
        std::size_t turns = 0;
        bool havePrevious = false;
        Vec2 previous = Vec2::Zero();
        for (std::size_t k = 0; k + 1 < waypoints.size(); ++k)
        {
            const Vec2 move =
                PairTrajectory::poseOf(waypoints[k + 1]).center - PairTrajectory::poseOf(waypoints[k]).center;
            if (move.norm() < kStill)
            {
                continue;
            }
            if (havePrevious)
            {
                const double cross = previous.x() * move.y() - previous.y() * move.x();
                const double change = std::atan2(std::abs(cross), previous.dot(move));
                if (change > thresholdRad)
                {
                    ++turns;
                }
            }
            previous = move;
            havePrevious = true;
        }
        return turns;
    }

    PairMetrics computePairMetrics(const PairTrajectory &path, const Vec2 &goalCenter)
    {
        constexpr double kDegree = boost::math::constants::pi<double>() / 180.0;
        const std::vector<Waypoint> &waypoints = path.waypoints();
        const Vec2 startCenter = PairTrajectory::poseOf(waypoints.front()).center;

        PairMetrics metrics;
        metrics.steps = path.segmentCount();
        double robotI = 0.0;
        double robotJ = 0.0;
        double centerLength = 0.0;
        double perpendicular = 0.0;
        for (std::size_t k = 0; k + 1 < waypoints.size(); ++k)
        {
            const PairPose from = PairTrajectory::poseOf(waypoints[k]);
            const PairPose to = PairTrajectory::poseOf(waypoints[k + 1]);
            double lengthI = 0.0;
            double lengthJ = 0.0;
            robotArcLengths(from, to, lengthI, lengthJ);
            robotI += lengthI;
            robotJ += lengthJ;
            centerLength += (to.center - from.center).norm();
            perpendicular += perpendicularIntegral(from.center, to.center, startCenter, goalCenter);
        }
        metrics.pathLength = 0.5 * (robotI + robotJ);
        metrics.turns = countTurns(path, 5.0 * kDegree);
        metrics.turns10 = countTurns(path, 10.0 * kDegree);
        metrics.turns15 = countTurns(path, 15.0 * kDegree);
        metrics.deviation = centerLength - (goalCenter - startCenter).norm();
        metrics.meanPerpendicularDeviation = centerLength > 0.0 ? perpendicular / centerLength : 0.0;
        metrics.performance = 3.0 * static_cast<double>(metrics.steps) + 2.0 * static_cast<double>(metrics.turns) +
                              metrics.pathLength;
        return metrics;
    }
}  // namespace twinmcs
