// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/CuckooSearchPlanner.h>

namespace twinmcs
{
    CuckooSearchPlanner::CuckooSearchPlanner(const ompl::base::SpaceInformationPtr &si)
      : StepwisePlanner(si, "CuckooSearch", std::make_shared<CuckooSearch>())
      , cs_(std::static_pointer_cast<CuckooSearch>(getOptimizer()))
    {
    }
}  // namespace twinmcs
