// SPDX-License-Identifier: BSD-3-Clause
// The checks of a plan that need no simulation, and the tracks they leave (private to src/validity).
#pragma once

#include "GoalCheck.h"
#include "Track.h"
#include "ViolationList.h"

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace twinmcs::detail
{
    /**
     * The checks of PlanValidator on the plan as written: its format string, scenario and status; each pair's
     * name and waypoints (finite, strictly increasing times from t = 0), its start, its centre distance at
     * every waypoint and, for exact plans, its goal; and that exact and approximate plans hold every scenario
     * pair. What passes becomes the tracks that the motion checks simulate.
     */
    class PlanFormatCheck
    {
    public:
        /** The checks against `scenario` (kept by reference). */
        explicit PlanFormatCheck(const Scenario &scenario) : scenario_(scenario), goal_(scenario)
        {
        }

        /**
         * Adds the violations of `plan` to `found`, in plan order (each pair's own ones together), and returns
         * the pairs to simulate: those with a scenario name seen once, well-formed waypoints and their centre
         * distance kept.
         */
        std::vector<Track> tracks(const Plan &plan, ViolationList &found) const;

    private:
        /** Where each pair name was first seen: its index in the plan. */
        using SeenNames = std::map<std::string, std::size_t>;

        void checkHeader(const Plan &plan, ViolationList &found) const;
        // The scenario pair named by plan pair `p`, or null (reported) if there is none or it was seen before.
        const PairSpec *scenarioPair(const Plan &plan, std::size_t p, SeenNames &seen, ViolationList &found) const;
        // Whether the waypoints of `pair` are not empty, finite and strictly increasing from t = 0 (else reported).
        bool wellFormed(const PlanPair &pair, ViolationList &found) const;
        void checkStart(const PairSpec &spec, const Track &track, ViolationList &found) const;
        // Whether every waypoint's centre distance is within stick.tolerance of stick.length (else reported).
        bool keepsSeparation(const Track &track, ViolationList &found) const;
        void checkNoneMissing(const SeenNames &seen, ViolationList &found) const;

        const Scenario &scenario_;
        GoalCheck goal_;
    };
}  // namespace twinmcs::detail
