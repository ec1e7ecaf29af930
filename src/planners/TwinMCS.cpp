// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/TwinMCS.h>

namespace twinmcs
{
    TwinMCS::TwinMCS(const ompl::base::SpaceInformationPtr &si)
      : StepwisePlanner(si, "TwinMCS", std::make_shared<ModifiedCuckooSearch>())
      , mcs_(std::static_pointer_cast<ModifiedCuckooSearch>(getOptimizer()))
    {
    }

    void TwinMCS::configureOptimizer()
    {
        // Eq. 11's clamp: alpha never exceeds the step bound s_max.
        mcs_->setMaxStepSize(getStepSize());
    }
}  // namespace twinmcs
