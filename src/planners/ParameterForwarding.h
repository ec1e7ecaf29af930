// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/util/Exception.h>

#include <string>
#include <utility>

namespace twinmcs
{
    /**
     * Runs `set` (an optimiser setter); if it throws, throws again with the planner's parameter name and the
     * value in front of the optimiser's message.
     */
    template <typename Setter>
    void forwardParameter(const std::string &planner, const char *parameter, const std::string &value, Setter &&set)
    {
        try
        {
            std::forward<Setter>(set)();
        }
        catch (const ompl::Exception &e)
        {
            throw ompl::Exception(planner, std::string(parameter) + " = " + value + " refused: " + e.what());
        }
    }
}  // namespace twinmcs
