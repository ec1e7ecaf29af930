// SPDX-License-Identifier: BSD-3-Clause
#include "GoalCheck.h"

#include "TimedCentres.h"

#include <algorithm>

namespace twinmcs::detail
{
    namespace
    {
        // Rounding slack on the goal check, px.
        constexpr double kRoundingSlack = 1e-9;
    }  // namespace

    std::optional<GoalMiss> GoalCheck::miss(const PairSpec &spec, const Waypoint &last) const
    {
        const TimedCentres end = TimedCentres::of(last);
        GoalMiss miss{spec.name(), (end.robotI - spec.goal().i).norm(), (end.robotJ - spec.goal().j).norm()};
        if (miss.distance() > scenario_.goalTolerance() + kRoundingSlack)
            return miss;
        return std::nullopt;
    }

    void GoalCheck::check(const PairSpec &spec, const Track &track, ViolationList &found) const
    {
        const Waypoint &last = track.trajectory.waypoints().back();
        if (const auto missed = miss(spec, last))
            found.add(TimedCentres::of(last).time, track.name,
                      track.name + " ends with its robots " + messageNumber(missed->robotI) + " and " +
                          messageNumber(missed->robotJ) + " px from their goals, more than goal_tolerance " +
                          messageNumber(scenario_.goalTolerance()) + ", but the status is exact");
    }

    std::vector<GoalMiss> GoalCheck::misses(const Plan &plan) const
    {
        std::vector<GoalMiss> found;
        for (const PlanPair &pair : plan.pairs)
        {
            const auto spec = std::find_if(scenario_.pairs().begin(), scenario_.pairs().end(),
                                           [&](const PairSpec &s) { return s.name() == pair.name; });
            if (spec == scenario_.pairs().end() || pair.waypoints.empty())
                continue;
            if (const auto missed = miss(*spec, pair.waypoints.back()))
                found.push_back(*missed);
        }
        return found;
    }
}  // namespace twinmcs::detail
