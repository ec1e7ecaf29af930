// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/CuckooSearch.h>
#include <twinmcs/planners/StepwisePlanner.h>

#include <memory>

namespace twinmcs
{
    /**
     * The CS baseline of B. Sahu, P. K. Das and M. R. Kabat, "Multi-robot cooperation and path planning
     * using modified cuckoo search": the same step-wise planning and fitness as TwinMCS (StepwisePlanner,
     * StepFitness), with each step chosen by basic cuckoo search (CuckooSearch: X.-S. Yang and S. Deb,
     * "Cuckoo search via Levy flights", NaBIC 2009, doi 10.1109/NABIC.2009.5393690, as Yang's reference
     * code runs it).
     *
     * Parameters: those of StepwisePlanner, and nests, discovery_probability (p_a), beta, step_scale
     * (Yang's 0.01) and max_iterations.
     */
    class CuckooSearchPlanner : public StepwisePlanner
    {
    public:
        /** @throws ompl::Exception if si is null. */
        explicit CuckooSearchPlanner(const ompl::base::SpaceInformationPtr &si);
        ~CuckooSearchPlanner() override = default;

        ///@{
        /**
         * The cuckoo search the planner uses, whose parameters the planner declares (its table,
         * CuckooSearch::declareParameters): by name through params(), or typed here.
         */
        const CuckooSearch &optimizer() const { return *cs_; }
        CuckooSearch &optimizer() { return *cs_; }
        ///@}

    private:
        std::shared_ptr<CuckooSearch> cs_;
    };

    using CuckooSearchPlannerPtr = std::shared_ptr<CuckooSearchPlanner>;
}  // namespace twinmcs
