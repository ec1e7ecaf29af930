// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/ArtificialBeeColony.h>
#include <twinmcs/planners/StepwisePlanner.h>

#include <memory>

namespace twinmcs
{
    /**
     * The ABCO competitor of B. Sahu, P. K. Das and M. R. Kabat, "Multi-robot cooperation and path planning
     * using modified cuckoo search": the same step-wise planning and fitness as TwinMCS (StepwisePlanner,
     * StepFitness), with each step chosen by the artificial bee colony (ArtificialBeeColony: D. Karaboga and
     * B. Basturk, Journal of Global Optimization 39, 2007, doi 10.1007/s10898-007-9149-x, as Karaboga's
     * reference code runs it), as P. Bhattacharjee, P. Rakshit, I. Goswami, A. Konar and A. K. Nagar,
     * "Multi-robot path-planning using artificial bee colony optimization algorithm", NaBIC 2011, use it for
     * multi-robot path planning. OMPL name "ABCO".
     *
     * Parameters: those of StepwisePlanner, and food_sources (SN; also the number of employed bees and of
     * onlookers), trial_limit (failed moves before a scout may abandon a source) and max_iterations (cycles);
     * ArtificialBeeColony gives their meaning, ranges and defaults.
     */
    class ArtificialBeeColonyPlanner : public StepwisePlanner
    {
    public:
        /** @throws ompl::Exception if si is null. */
        explicit ArtificialBeeColonyPlanner(const ompl::base::SpaceInformationPtr &si);
        ~ArtificialBeeColonyPlanner() override = default;

        ///@{
        /**
         * The artificial bee colony the planner uses, whose parameters the planner declares (its table,
         * ArtificialBeeColony::declareParameters): by name through params(), or typed here.
         */
        const ArtificialBeeColony &optimizer() const { return *abc_; }
        ArtificialBeeColony &optimizer() { return *abc_; }
        ///@}

    private:
        std::shared_ptr<ArtificialBeeColony> abc_;
    };

    using ArtificialBeeColonyPlannerPtr = std::shared_ptr<ArtificialBeeColonyPlanner>;
}  // namespace twinmcs
