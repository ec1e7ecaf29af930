// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/ArtificialBeeColonyPlanner.h>

namespace twinmcs
{
    ArtificialBeeColonyPlanner::ArtificialBeeColonyPlanner(const ompl::base::SpaceInformationPtr &si)
      : StepwisePlanner(si, "ABCO", std::make_shared<ArtificialBeeColony>())
      , abc_(std::static_pointer_cast<ArtificialBeeColony>(getOptimizer()))
    {
    }
}  // namespace twinmcs
