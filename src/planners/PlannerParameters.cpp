// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/PlannerParameters.h>
#include <twinmcs/state_spaces/StickPairStateSpace.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <memory>

namespace twinmcs
{
    std::vector<PlannerParameter> declaredParameters(const PlannerInfo &info)
    {
        auto space = std::make_shared<StickPairStateSpace>(20.0, 0.5, 15.0);
        space->setCenterBounds(0.0, 0.0, 100.0, 100.0);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setStateValidityChecker([](const ompl::base::State *) { return true; });
        si->setup();
        const ompl::base::PlannerPtr planner = info.make(si);
        // Reading some deprecated parameters (BIT*'s) makes OMPL warn; a listing is not the place for that.
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(std::max(level, ompl::msg::LOG_ERROR));
        std::vector<PlannerParameter> out;
        for (const auto &[name, param] : planner->params().getParams())
            out.push_back({name, param->getValue(), param->getRangeSuggestion()});
        ompl::msg::setLogLevel(level);
        return out;
    }
}  // namespace twinmcs
