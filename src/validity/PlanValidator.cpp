// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/validity/PlanValidator.h>

#include "ContactCheck.h"
#include "GoalCheck.h"
#include "ObstaclePiece.h"
#include "PlanFormatCheck.h"
#include "SpeedCheck.h"
#include "ViolationList.h"
#include "WorkBudget.h"

#include <twinmcs/model/ModelError.h>

namespace twinmcs
{
    struct PlanValidator::ObstacleGeometry
    {
        std::vector<detail::ObstaclePiece> pieces;
    };

    PlanValidator::PlanValidator(const Scenario &scenario, std::size_t workBudget)
      : scenario_(scenario), workBudget_(workBudget)
    {
        if (workBudget_ == 0)
            throw ModelError("workBudget", "must be at least 1 interval split, got 0");
        obstacles_ = std::make_unique<const ObstacleGeometry>(ObstacleGeometry{detail::ObstaclePiece::of(scenario_)});
    }

    PlanValidator::~PlanValidator() = default;

    std::vector<Violation> PlanValidator::validate(const Plan &plan) const
    {
        detail::ViolationList found;
        const std::vector<detail::Track> tracks = detail::PlanFormatCheck(scenario_).tracks(plan, found);
        detail::WorkBudget budget(workBudget_);
        detail::checkSpeeds(tracks, scenario_.robot().maxSpeed(), found, budget);
        if (!budget.exhausted())
            detail::ContactCheck(scenario_, obstacles_->pieces, tracks, found, budget).run();
        return found.sortedByTime();
    }

    std::vector<GoalMiss> PlanValidator::goalMisses(const Plan &plan) const
    {
        return detail::GoalCheck(scenario_).misses(plan);
    }
}  // namespace twinmcs
