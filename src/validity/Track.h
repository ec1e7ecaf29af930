// SPDX-License-Identifier: BSD-3-Clause
// A plan pair that the motion checks simulate (private to src/validity).
#pragma once

#include <twinmcs/model/PairTrajectory.h>

#include <string>

namespace twinmcs::detail
{
    /** A pair of the plan that is well formed enough to simulate (PlanFormatCheck). */
    struct Track
    {
        /** The pair's name. */
        std::string name;
        /** Its motion. */
        PairTrajectory trajectory;
    };
}  // namespace twinmcs::detail
