// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Scenario.h>

#include <string>

namespace twinmcs
{
    /**
     * Why the joint start or goal of `scenario`'s pairs is not a valid state for the planners (ScenarioSetup's
     * validity checker, safety margin included), or "" if both are valid.
     */
    std::string invalidEndpoint(const Scenario &scenario);
}  // namespace twinmcs
