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

        /** @throws ompl::Exception naming nests and the value if < 2. */
        void setNestCount(unsigned int count);
        unsigned int getNestCount() const;
        /** p_a. @throws ompl::Exception naming discovery_probability and the value unless in (0, 1). */
        void setDiscoveryProbability(double pa);
        double getDiscoveryProbability() const;
        /** @throws ompl::Exception naming beta and the value unless in (0, 2). */
        void setBeta(double beta);
        double getBeta() const;
        /** @throws ompl::Exception naming step_scale and the value unless finite and > 0. */
        void setStepScale(double scale);
        double getStepScale() const;
        /** @throws ompl::Exception naming max_iterations and the value if < 1. */
        void setMaxIterations(unsigned int iterations);
        unsigned int getMaxIterations() const;

        /** The cuckoo search the planner uses. */
        const CuckooSearch &optimizer() const { return *cs_; }

    private:
        std::shared_ptr<CuckooSearch> cs_;
    };

    using CuckooSearchPlannerPtr = std::shared_ptr<CuckooSearchPlanner>;
}  // namespace twinmcs
