// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/ModifiedCuckooSearch.h>
#include <twinmcs/planners/StepwisePlanner.h>

#include <memory>
#include <string>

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

        /** The number of nests n. @throws ompl::Exception naming nests and the value if < 3. */
        void setNestCount(unsigned int count);
        unsigned int getNestCount() const;
        /** Max_ITER, iterations per step. @throws ompl::Exception naming max_iterations and the value if < 1. */
        void setMaxIterations(unsigned int iterations);
        unsigned int getMaxIterations() const;
        /** p_s0. @throws ompl::Exception naming switching_probability and the value unless in (0, 1]. */
        void setSwitchingProbability(double p);
        double getSwitchingProbability() const;
        /** The clamp of p_s. @throws ompl::Exception naming switching_clamp and the value unless in (0, 1]. */
        void setSwitchingClamp(double clamp);
        double getSwitchingClamp() const;
        /** alpha0 / step_size. @throws ompl::Exception naming alpha and the value unless in (0, 1]. */
        void setAlpha(double fraction);
        double getAlpha() const;
        /** The Levy exponent beta. @throws ompl::Exception naming beta and the value unless in (0, 2). */
        void setBeta(double beta);
        double getBeta() const;
        /** E of Eq. 1. @throws ompl::Exception naming elr_coefficient and the value unless finite and > 0. */
        void setElrCoefficient(double coefficient);
        double getElrCoefficient() const;
        /** Min_egg. @throws ompl::Exception naming min_eggs and the value unless 1 <= it <= max_eggs. */
        void setMinEggs(unsigned int eggs);
        unsigned int getMinEggs() const;
        /** Max_egg. @throws ompl::Exception naming max_eggs and the value unless >= min_eggs. */
        void setMaxEggs(unsigned int eggs);
        unsigned int getMaxEggs() const;
        /** Redraws of an egg outside its ELR. @throws ompl::Exception naming max_redraws if > 1000. */
        void setMaxRedraws(unsigned int redraws);
        unsigned int getMaxRedraws() const;
        /** "increasing" (Eq. 11, the paper) or "decreasing". @throws ompl::Exception naming alpha_update. */
        void setAlphaUpdate(const std::string &update);
        std::string getAlphaUpdate() const;
        /** "paper" (Eq. 10 updates p_s) or "fixed". @throws ompl::Exception naming switching_update. */
        void setSwitchingUpdate(const std::string &update);
        std::string getSwitchingUpdate() const;
        /** "relative" (alpha / alphaMax) or "literal" (alpha). @throws ompl::Exception naming local_walk_scale. */
        void setLocalWalkScale(const std::string &scale);
        std::string getLocalWalkScale() const;

        /** The modified cuckoo search the planner uses. */
        const ModifiedCuckooSearch &optimizer() const { return *mcs_; }

    protected:
        void configureOptimizer() override;

    private:
        std::shared_ptr<ModifiedCuckooSearch> mcs_;
    };

    using TwinMCSPtr = std::shared_ptr<TwinMCS>;
}  // namespace twinmcs
