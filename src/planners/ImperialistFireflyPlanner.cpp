// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/ImperialistFireflyPlanner.h>

namespace twinmcs
{
    ImperialistFireflyPlanner::ImperialistFireflyPlanner(const ompl::base::SpaceInformationPtr &si)
      : StepwisePlanner(si, "ICFA", std::make_shared<ImperialistFireflySearch>())
      , icfa_(std::static_pointer_cast<ImperialistFireflySearch>(getOptimizer()))
    {
    }
}  // namespace twinmcs
