// SPDX-License-Identifier: BSD-3-Clause
// Where plan pairs end against their goals (private to src/validity).
#pragma once

#include "Track.h"
#include "ViolationList.h"

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/validity/PlanValidator.h>

#include <optional>
#include <vector>

namespace twinmcs::detail
{
    /** The goal test of PlanValidator: a pair's last robot centres within goal_tolerance of its goal. */
    class GoalCheck
    {
    public:
        /** The test against the goals and goal_tolerance of `scenario` (kept by reference). */
        explicit GoalCheck(const Scenario &scenario) : scenario_(scenario)
        {
        }

        /**
         * How far `last`, a waypoint of the pair `spec`, is from the pair's goal, or nothing if both robot
         * centres are within goal_tolerance (with 1e-9 px of rounding slack).
         */
        std::optional<GoalMiss> miss(const PairSpec &spec, const Waypoint &last) const;

        /** Reports `track`, the plan pair `spec`, if it misses its goal (for exact plans). */
        void check(const PairSpec &spec, const Track &track, ViolationList &found) const;

        /** PlanValidator::goalMisses(). */
        std::vector<GoalMiss> misses(const Plan &plan) const;

    private:
        const Scenario &scenario_;
    };
}  // namespace twinmcs::detail
