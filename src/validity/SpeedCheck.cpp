// SPDX-License-Identifier: BSD-3-Clause
#include "SpeedCheck.h"

#include "SegmentRates.h"
#include "TimedCentres.h"

#include <cmath>
#include <optional>

namespace twinmcs::detail
{
    namespace
    {
        // Relative slack on the speed limit.
        constexpr double kSpeedSlack = 1e-9;

        struct SpeedFinding
        {
            double time;
            double speed;
            char robot;
            // False if the work budget was spent first: the interval from `time` on is not certified.
            bool verified{true};
        };

        // The speeds of robot i and robot j at time t on the segment with `rates`, px/s: the centre velocity
        // minus and plus (ds/dt / 2) * a + (dtheta/dt * s / 2) * n, with a the heading axis, n its normal.
        SpeedFinding robotSpeedAt(const PairTrajectory &trajectory, const SegmentRates &rates, double t)
        {
            const PairPose pose = trajectory.poseAt(t);
            const Vec2 a = pose.axis(), n(-a.y(), a.x());
            const Vec2 relative = 0.5 * rates.stretchRate * a + 0.5 * rates.turnRate * pose.separation * n;
            const double speedI = (rates.centerVelocity - relative).norm();
            const double speedJ = (rates.centerVelocity + relative).norm();
            return speedI >= speedJ ? SpeedFinding{t, speedI, 'i', true} : SpeedFinding{t, speedJ, 'j', true};
        }

        // The first instant on [t0, t1] of segment `rates` where a robot centre is faster than maxSpeed (with
        // the relative slack). The robot velocities, seen in the stick's frame, are a vector of fixed length
        // |dc/dt| turning at -dtheta/dt plus (+-ds/dt / 2, +-dtheta/dt * s / 2), which changes at
        // dtheta/dt * ds/dt / 2: so |v| changes at most at |dtheta/dt| * (|dc/dt| + |ds/dt| / 2) px/s^2.
        std::optional<SpeedFinding> firstTooFast(const PairTrajectory &trajectory, const SegmentRates &rates,
                                                 double t0, double t1, double maxSpeed, WorkBudget &budget)
        {
            const double limit = maxSpeed * (1.0 + kSpeedSlack);
            const double change =
                std::abs(rates.turnRate) * (rates.centerVelocity.norm() + 0.5 * std::abs(rates.stretchRate));
            const double tm = t0 + 0.5 * (t1 - t0);
            const SpeedFinding here = robotSpeedAt(trajectory, rates, tm);
            const double bound = 0.5 * (t1 - t0) * change;
            if (here.speed + bound <= limit)
                return std::nullopt;
            if (bound <= maxSpeed * kSpeedSlack || !(t0 < tm && tm < t1))
                return here.speed > limit ? std::optional<SpeedFinding>(here) : std::nullopt;
            if (!budget.take())
                return SpeedFinding{t0, 0.0, 'i', false};
            if (auto left = firstTooFast(trajectory, rates, t0, tm, maxSpeed, budget))
                return left;
            if (here.speed > limit)
                return here;
            return firstTooFast(trajectory, rates, tm, t1, maxSpeed, budget);
        }

        // The fastest robot on [t0, t1] among evenly spaced samples and `known`, for the message.
        SpeedFinding sampledPeak(const PairTrajectory &trajectory, const SegmentRates &rates, double t0, double t1,
                                 const SpeedFinding &known)
        {
            constexpr int kSamples = 256;
            SpeedFinding peak = known;
            for (int k = 0; k <= kSamples; ++k)
            {
                const SpeedFinding sample = robotSpeedAt(trajectory, rates, t0 + (t1 - t0) * k / kSamples);
                if (sample.speed > peak.speed)
                    peak = sample;
            }
            return peak;
        }
    }  // namespace

    void checkSpeeds(const std::vector<Track> &tracks, double maxSpeed, ViolationList &found, WorkBudget &budget)
    {
        for (const Track &track : tracks)
        {
            const PairTrajectory &trajectory = track.trajectory;
            for (std::size_t k = 1; k <= trajectory.segmentCount(); ++k)
            {
                const SegmentRates rates = SegmentRates::ofSegment(trajectory, k);
                const double t0 = TimedCentres::of(trajectory.waypoints()[k - 1]).time;
                const double t1 = TimedCentres::of(trajectory.waypoints()[k]).time;
                const auto fast = firstTooFast(trajectory, rates, t0, t1, maxSpeed, budget);
                if (!fast)
                    continue;
                if (!fast->verified)
                {
                    found.add(fast->time, track.name, budget.spentText(track.name, "for its speed", fast->time));
                    return;
                }
                const SpeedFinding peak = sampledPeak(trajectory, rates, t0, t1, *fast);
                found.add(fast->time, track.name,
                          track.name + " robot " + fast->robot + " is faster than robot.max_speed " +
                              messageNumber(maxSpeed) + " px/s from t=" + messageNumber(fast->time) + " (robot " +
                              peak.robot + " reaches " + messageNumber(peak.speed, 6) + " px/s at t=" +
                              messageNumber(peak.time, 6) + ")");
                break;
            }
        }
    }

}  // namespace twinmcs::detail
