// SPDX-License-Identifier: BSD-3-Clause
#include "PlanFormatCheck.h"

#include "TimedCentres.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace twinmcs::detail
{
    namespace
    {
        constexpr const char *kFormat = "twinmcs-plan/1";
        // How far a plan's first waypoint may be from the scenario start, px.
        constexpr double kStartTolerance = 1e-6;
        // Rounding slack on the centre distance check, px.
        constexpr double kRoundingSlack = 1e-9;

        bool carriesPaths(const Plan &plan)
        {
            return plan.status == PlanStatus::Exact || plan.status == PlanStatus::Approximate;
        }
    }  // namespace

    std::vector<Track> PlanFormatCheck::tracks(const Plan &plan, ViolationList &found) const
    {
        checkHeader(plan, found);
        SeenNames seen;
        std::vector<Track> result;
        for (std::size_t p = 0; p < plan.pairs.size(); ++p)
        {
            const PlanPair &pair = plan.pairs[p];
            const PairSpec *spec = scenarioPair(plan, p, seen, found);
            if (spec == nullptr || !wellFormed(pair, found))
                continue;
            Track track{pair.name, PairTrajectory(pair.waypoints)};
            checkStart(*spec, track, found);
            const bool separationKept = keepsSeparation(track, found);
            if (plan.status == PlanStatus::Exact)
                goal_.check(*spec, track, found);
            if (separationKept)
                result.push_back(std::move(track));
        }
        if (carriesPaths(plan))
            checkNoneMissing(seen, found);
        return result;
    }

    void PlanFormatCheck::checkHeader(const Plan &plan, ViolationList &found) const
    {
        if (plan.format != kFormat)
            found.add(0.0, "", "format is " + quoted(plan.format) + ", not " + quoted(kFormat));
        if (plan.scenario != scenario_.name())
            found.add(0.0, "",
                      "the plan is for scenario " + quoted(plan.scenario) + ", not " + quoted(scenario_.name()));
        if (carriesPaths(plan) && plan.pairs.empty())
            found.add(0.0, "", std::string("status ") + toString(plan.status) + " but the plan has no pairs");
    }

    const PairSpec *PlanFormatCheck::scenarioPair(const Plan &plan, std::size_t p, SeenNames &seen,
                                                  ViolationList &found) const
    {
        const std::string &name = plan.pairs[p].name;
        const auto spec = std::find_if(scenario_.pairs().begin(), scenario_.pairs().end(),
                                       [&](const PairSpec &s) { return s.name() == name; });
        if (spec == scenario_.pairs().end())
        {
            found.add(0.0, name, "pairs[" + std::to_string(p) + "] is " + quoted(name) + ", not a pair of the scenario");
            return nullptr;
        }
        if (!seen.emplace(name, p).second)
        {
            found.add(0.0, name,
                      name + " appears more than once (pairs[" + std::to_string(seen[name]) + "] and pairs[" +
                          std::to_string(p) + "])");
            return nullptr;
        }
        return &*spec;
    }

    bool PlanFormatCheck::wellFormed(const PlanPair &pair, ViolationList &found) const
    {
        const std::string &name = pair.name;
        const auto &w = pair.waypoints;
        if (w.empty())
        {
            found.add(0.0, name, name + " has no waypoints");
            return false;
        }
        for (std::size_t k = 0; k < w.size(); ++k)
        {
            if (!std::all_of(w[k].begin(), w[k].end(), [](double v) { return std::isfinite(v); }))
            {
                found.add(0.0, name, name + " waypoint " + std::to_string(k) + " holds a non-finite number");
                return false;
            }
            const double t = TimedCentres::of(w[k]).time;
            if (k > 0 && !(t > TimedCentres::of(w[k - 1]).time))
            {
                found.add(t, name,
                          name + " waypoint " + std::to_string(k) + " has t=" + messageNumber(t) + ", not after t=" +
                              messageNumber(TimedCentres::of(w[k - 1]).time) + " (times must strictly increase)");
                return false;
            }
        }
        const double start = TimedCentres::of(w.front()).time;
        if (start != 0.0)
        {
            found.add(start, name, name + " starts at t=" + messageNumber(start) + ", not at t=0");
            return false;
        }
        return true;
    }

    void PlanFormatCheck::checkStart(const PairSpec &spec, const Track &track, ViolationList &found) const
    {
        const TimedCentres first = TimedCentres::of(track.trajectory.waypoints().front());
        const PairPlacement &start = spec.start();
        if ((first.robotI - start.i).norm() > kStartTolerance || (first.robotJ - start.j).norm() > kStartTolerance)
            found.add(0.0, track.name,
                      track.name + " does not begin at its start: robots at " + messagePoint(first.robotI) + " and " +
                          messagePoint(first.robotJ) + " instead of " + messagePoint(start.i) + " and " +
                          messagePoint(start.j));
    }

    bool PlanFormatCheck::keepsSeparation(const Track &track, ViolationList &found) const
    {
        const StickSpec &stick = scenario_.stick();
        const auto &w = track.trajectory.waypoints();
        for (std::size_t k = 0; k < w.size(); ++k)
        {
            const double separation = track.trajectory.poseAtWaypoint(k).separation;
            if (std::abs(separation - stick.length()) > stick.tolerance() + kRoundingSlack)
            {
                const double t = TimedCentres::of(w[k]).time;
                found.add(t, track.name,
                          track.name + " has its centres " + messageNumber(separation) + " px apart at waypoint " +
                              std::to_string(k) + " (t=" + messageNumber(t) + "), not within " +
                              messageNumber(stick.tolerance()) + " px of stick.length " +
                              messageNumber(stick.length()));
                return false;
            }
        }
        return true;
    }

    void PlanFormatCheck::checkNoneMissing(const SeenNames &seen, ViolationList &found) const
    {
        for (const PairSpec &spec : scenario_.pairs())
            if (seen.count(spec.name()) == 0)
                found.add(0.0, spec.name(), spec.name() + " is missing from the plan");
    }
}  // namespace twinmcs::detail
