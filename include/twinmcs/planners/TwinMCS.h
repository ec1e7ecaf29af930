// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/ModifiedCuckooSearch.h>
#include <twinmcs/planners/StepwisePlanner.h>

#include <memory>

namespace twinmcs
{
    /**
     * Twin-MCS, the planner of B. Sahu, P. K. Das and M. R. Kabat, "Multi-robot cooperation and path
     * planning using modified cuckoo search" (Algorithm 2): step-wise planning (StepwisePlanner) in which
     * each step's next state is chosen by the paper's modified cuckoo search (ModifiedCuckooSearch,
     * Algorithm 1 with Eq. 1-11) on the fitness of Eq. 12-14 with a goal term (StepFitness). The modified
     * search builds on X.-S. Yang and S. Deb, "Cuckoo search via Levy flights", NaBIC 2009,
     * doi 10.1109/NABIC.2009.5393690, and R. Rajabioun, "Cuckoo optimization algorithm", Applied Soft
     * Computing 11, 2011, doi 10.1016/j.asoc.2011.05.008. docs/algorithms.md maps every equation and
     * algorithm line to the code and lists the readings with their parameters.
     *
     * Works on robot pairs (StickPairStateSpace, MultiPairStateSpace: every step moves all pairs jointly)
     * and on any OMPL space with real coordinates (SE2StateSpace, RealVectorStateSpace, ...), like any
     * OMPL planner (SimpleSetup::setPlanner).
     *
     * Parameters (declareParam, so ParamSet::setParam and OMPL's Benchmark work by name): those of
     * StepwisePlanner, and nests, max_iterations, switching_probability (p_s0), switching_clamp, alpha
     * (alpha0 / step_size), beta, elr_coefficient (E), min_eggs, max_eggs, max_redraws, alpha_update
     * (increasing | decreasing), switching_update (paper | fixed: the reading of p_c in Eq. 10) and
     * local_walk_scale (relative | literal). The optimiser's alpha clamp is the step size.
     */
    class TwinMCS : public StepwisePlanner
    {
    public:
        /** @throws ompl::Exception if si is null. */
        explicit TwinMCS(const ompl::base::SpaceInformationPtr &si);
        ~TwinMCS() override = default;

        ///@{
        /**
         * The modified cuckoo search the planner uses, whose parameters the planner declares (its table,
         * ModifiedCuckooSearch::declareParameters): by name through params(), or typed here.
         */
        const ModifiedCuckooSearch &optimizer() const { return *mcs_; }
        ModifiedCuckooSearch &optimizer() { return *mcs_; }
        ///@}

    protected:
        void configureOptimizer() override;

    private:
        std::shared_ptr<ModifiedCuckooSearch> mcs_;
    };

    using TwinMCSPtr = std::shared_ptr<TwinMCS>;
}  // namespace twinmcs
