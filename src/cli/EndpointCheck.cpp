// SPDX-License-Identifier: BSD-3-Clause
#include "EndpointCheck.h"

#include <twinmcs/planners/ScenarioSetup.h>

namespace twinmcs
{
    std::string invalidEndpoint(const Scenario &scenario)
    {
        const ScenarioSetup setup(scenario);
        for (const bool start : {true, false})
        {
            const std::string problem = setup.describeInvalidEndpoint(start);
            if (!problem.empty())
                return (start ? "start: " : "goal: ") + problem;
        }
        return "";
    }
}  // namespace twinmcs
