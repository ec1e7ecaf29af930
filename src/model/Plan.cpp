// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/Plan.h>

#include <array>
#include <utility>

namespace twinmcs
{
    namespace
    {
        constexpr std::array<std::pair<PlanStatus, const char *>, 6> kNames{{{PlanStatus::Exact, "exact"},
                                                                              {PlanStatus::Approximate, "approximate"},
                                                                              {PlanStatus::InvalidStart, "invalid_start"},
                                                                              {PlanStatus::InvalidGoal, "invalid_goal"},
                                                                              {PlanStatus::Timeout, "timeout"},
                                                                              {PlanStatus::Error, "error"}}};
    }  // namespace

    const char *toString(PlanStatus status)
    {
        for (const auto &entry : kNames)
            if (entry.first == status)
                return entry.second;
        return "error";
    }

    std::optional<PlanStatus> planStatusFromString(const std::string &text)
    {
        for (const auto &entry : kNames)
            if (text == entry.second)
                return entry.first;
        return std::nullopt;
    }
}  // namespace twinmcs
