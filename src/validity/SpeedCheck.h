// SPDX-License-Identifier: BSD-3-Clause
// The speed limit at every instant (private to src/validity).
#pragma once

#include "Track.h"
#include "ViolationList.h"
#include "WorkBudget.h"

#include <vector>

namespace twinmcs::detail
{
    /**
     * Reports, per track, the first instant a robot centre is faster than `maxSpeed` (px/s, with a relative
     * slack of 1e-9), by bisection on the analytic centre velocity with a bound on its rate of change. Each
     * split takes one unit of `budget`; once it is spent, reports that and stops.
     */
    void checkSpeeds(const std::vector<Track> &tracks, double maxSpeed, ViolationList &found, WorkBudget &budget);
}  // namespace twinmcs::detail
