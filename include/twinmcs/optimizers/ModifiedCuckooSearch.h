// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/LevyFlight.h>
#include <twinmcs/optimizers/StepOptimizer.h>

#include <cstddef>
#include <memory>

namespace twinmcs
{
    /**
     * The paper's modified cuckoo search (MCS): B. Sahu, P. K. Das and M. R. Kabat, "Multi-robot cooperation
     * and path planning using modified cuckoo search", Algorithms 1 and 2 with Eq. 1-11, read as
     * docs/ALGORITHMS.md describes. Its parts come from X.-S. Yang and S. Deb, "Cuckoo search via Levy
     * flights", NaBIC 2009, doi 10.1109/NABIC.2009.5393690; Yang & Deb, "Cuckoo search: recent advances and
     * applications", Neural Computing and Applications 24, 2014, doi 10.1007/s00521-013-1367-1 (the local
     * walk); and R. Rajabioun, "Cuckoo optimization algorithm", Applied Soft Computing 11, 2011,
     * doi 10.1016/j.asoc.2011.05.008 (the egg-laying radius).
     *
     * @par Algorithm (one minimize() call, i.e. one planning step)
     * n nests; the first is the problem's initial point (the current habitat, clipped onto the box), the
     * others uniform in the box; p_s = min(p_s0, clamp), alpha = alpha0. Each of Max_ITER iterations:
     * 1. Egg-laying radius (Eq. 1, Rajabioun): every nest i draws eggs_i uniformly in [Min_egg, Max_egg];
     *    ELR_i,k = E * eggs_i / sum(eggs) * (upper_k - lower_k) for each variable k. Reading: the paper's
     *    (Max_egg - Min_egg) is the search range of the variable, as in Rajabioun's (var_hi - var_lo); the
     *    radius is per variable, so the egg must lie in the ellipsoid with these semi-axes (a ball of radius
     *    E * eggs_i / sum(eggs) * width when all widths are equal, as in the planners' step boxes). A
     *    variable with zero width is fixed by the box and ignored.
     * 2. Global walk (Eq. 2): every nest lays the egg C + alpha * L per component, L a Mantegna Levy step
     *    of exponent beta; the egg is clipped to the box, evaluated and kept where it is not worse (<=).
     * 3. Local walk (Eq. 5, in the Yang & Deb 2014 review form): every nest lays the egg whose component k
     *    is C_k + s * r * (C_j,k - C_m,k) if H(p_s - eps_k) = 1 (eps_k ~ U(0, 1) per component) and C_k
     *    otherwise; C_j and C_m are two other nests drawn at random (distinct from each other and from the
     *    nest), r ~ U(0, 1) is one scalar per egg, and s = alpha / alphaMax (LocalWalkScale::Relative,
     *    default) or s = alpha (LocalWalkScale::Literal). Reading: alpha is a length (px for the planners)
     *    while C_j - C_m already is one, so the literal alpha * (C_j - C_m) has the wrong unit and, with
     *    alpha near s_max = 20 px, throws every egg onto the box; the default uses the dimensionless
     *    alpha / alphaMax, which follows the same schedule. Clip, evaluate, keep where not worse.
     * 4. Update the best nest (Algorithm 1, lines 9-10).
     * 5. The modifications, once per iteration, Eq. 10-11 with n = Max_ITER (nextSwitching(), nextAlpha()):
     *    p_s <- min(clamp, p_s + rand * p_s / Max_ITER) with one rand ~ U(0, 1) (reading: the paper's p_c
     *    is the switching probability p_s; SwitchingUpdate::Fixed keeps p_s constant), and
     *    alpha <- min(alphaMax, alpha * exp(1 / Max_ITER)) (AlphaUpdate::Increasing, the paper; the
     *    ablation AlphaUpdate::Decreasing uses exp(-1 / Max_ITER)).
     *
     * Every egg, global or local, must lie within its nest's ELR before it is evaluated (Algorithm 1 lines
     * 6-7, Algorithm 2 line 6): an egg outside is dropped and drawn afresh, at most maxRedraws times; after
     * that its offset from the nest is scaled back onto the ELR boundary. Redraws cost no evaluations, and
     * clipping to the box only shortens an offset, so evaluated eggs are always within the ELR.
     *
     * Reading of how the walks combine: Algorithm 1 leaves it open; here both walks run every iteration
     * (global, then local, each followed by greedy replacement), which makes 2n evaluations per iteration
     * plus n to start, the same as CuckooSearch, so the two compare at equal cost. Algorithm 2's pair
     * coupling (both robots' eggs accepted together, the stick-length check) is the fitness's job: the
     * planner passes both robots' centres as one decision.
     *
     * minimize() polls the termination condition before every evaluation but the first.
     */
    class ModifiedCuckooSearch : public StepOptimizer
    {
    public:
        /** The sign of the step-size update, Eq. 11. */
        enum class AlphaUpdate
        {
            /** alpha <- alpha * exp(1 / Max_ITER), the paper. */
            Increasing,
            /** alpha <- alpha * exp(-1 / Max_ITER), the ablation (a shrinking step, like other MCS variants). */
            Decreasing
        };

        /** The reading of Eq. 10. */
        enum class SwitchingUpdate
        {
            /** Eq. 10 updates the switching probability p_s (the paper's p_c). */
            Paper,
            /** p_s stays at its initial value (p_c read as a quantity MCS does not use). */
            Fixed
        };

        /** The scale of the local walk's difference vector. */
        enum class LocalWalkScale
        {
            /** alpha / alphaMax, dimensionless (default). */
            Relative,
            /** alpha itself, as Eq. 5 is written. */
            Literal
        };

        /**
         * MCS with the defaults: 25 nests, Max_ITER = 50, p_s0 = 0.25, clamp 0.75, alphaMax = 20 (the
         * planners' step bound s_max, px), alpha0 = 0.1 alphaMax, beta = 1.5, E = 5, 2..4 eggs, 10 redraws,
         * AlphaUpdate::Increasing, SwitchingUpdate::Paper, LocalWalkScale::Relative.
         */
        ModifiedCuckooSearch();

        /** "MCS". */
        const char *name() const override;

        /**
         * @copydoc StepOptimizer::minimize
         * An initial point outside the box is clipped onto it.
         * @throws ompl::Exception also if the problem has no variables, a bound or the initial point is not
         *         finite, or the fitness is empty.
         */
        StepResult minimize(const StepProblem &problem, ompl::RNG &rng,
                            const ompl::base::PlannerTerminationCondition &ptc) const override;
        /** The table: nests, max_iterations, switching_probability, switching_clamp, alpha, beta, elr_coefficient, min_eggs, max_eggs, max_redraws, alpha_update, switching_update, local_walk_scale. */
        void declareParameters(OptimizerParameters &table) override;

        /**
         * Eq. 11 with its clamp: min(alphaMax, alpha * exp(+-1 / n)).
         * @param alpha the current step size (> 0); @param n Max_ITER (>= 1); @param update the sign of the
         *        exponent (AlphaUpdate); @param alphaMax the clamp.
         */
        static double nextAlpha(double alpha, std::size_t n, AlphaUpdate update, double alphaMax);

        /**
         * Eq. 10 with its clamp: min(clamp, p + rand * p / n).
         * @param p the current switching probability; @param rand a draw in [0, 1); @param n Max_ITER (>= 1);
         * @param clamp the largest result.
         */
        static double nextSwitching(double p, double rand, std::size_t n, double clamp);

        /**
         * Eq. 1 (Rajabioun): the egg-laying radius E * eggs / totalEggs * width for one variable.
         * @param coefficient E (elr_coefficient); @param eggs the cuckoo's eggs; @param totalEggs all cuckoos'
         *        eggs (>= 1); @param width the variable's search range (upper - lower), in its unit.
         */
        static double eggLayingRadius(double coefficient, std::size_t eggs, std::size_t totalEggs, double width);

        /**
         * The number of nests n.
         * @throws ompl::Exception naming nestCount and the value if count < 3 (the local walk needs two
         *         nests other than the one laying).
         */
        void setNestCount(std::size_t count);
        /** The number of nests, >= 3; default 25. */
        std::size_t getNestCount() const { return nestCount_; }

        /**
         * Max_ITER: the iteration budget of one minimize() call (a problem's evaluation budget, when set,
         * replaces it), and the n of Eq. 10-11.
         * @throws ompl::Exception naming maxIterations and the value if iterations < 1.
         */
        void setMaxIterations(std::size_t iterations);
        /** Max_ITER, >= 1; default 50. */
        std::size_t getMaxIterations() const { return maxIterations_; }

        /**
         * p_s0, the switching probability at the start of a search (capped by the switching clamp).
         * @throws ompl::Exception naming initialSwitchingProbability and the value if p is not in (0, 1].
         */
        void setInitialSwitchingProbability(double p);
        /** p_s0, in (0, 1]; default 0.25. */
        double getInitialSwitchingProbability() const { return initialSwitching_; }

        /**
         * The upper clamp of p_s under Eq. 10.
         * @throws ompl::Exception naming switchingClamp and the value if clamp is not in (0, 1].
         */
        void setSwitchingClamp(double clamp);
        /** The clamp of p_s, in (0, 1]; default 0.75. */
        double getSwitchingClamp() const { return switchingClamp_; }

        /**
         * alphaMax, the upper clamp of alpha under Eq. 11, in the unit of the variables (the planners pass
         * their step bound s_max, px).
         * @throws ompl::Exception naming maxStepSize and the value if alphaMax is not finite and > 0.
         */
        void setMaxStepSize(double alphaMax);
        /** alphaMax, > 0; default 20. */
        double getMaxStepSize() const { return maxStep_; }

        /**
         * alpha0 as a fraction of alphaMax (so alpha0 follows alphaMax when the planner sets it).
         * @throws ompl::Exception naming initialStepFraction and the value if fraction is not in (0, 1].
         */
        void setInitialStepFraction(double fraction);
        /** alpha0 / alphaMax, in (0, 1]; default 0.1. */
        double getInitialStepFraction() const { return initialStepFraction_; }
        /** alpha0 = initialStepFraction * alphaMax, in the unit of the variables. */
        double getInitialStepSize() const { return initialStepFraction_ * maxStep_; }

        /**
         * The Levy exponent beta of the global walk.
         * @throws ompl::Exception naming levyExponent and the value if beta is not in (0, 2) (see LevyFlight).
         */
        void setLevyExponent(double beta);
        /** beta, in (0, 2); default 1.5. */
        double getLevyExponent() const { return levy_.beta(); }

        /**
         * E, the egg-laying radius coefficient of Eq. 1 (Rajabioun's "maximum radius", dimensionless).
         * @throws ompl::Exception naming eggLayingCoefficient and the value if E is not finite and > 0.
         */
        void setEggLayingCoefficient(double coefficient);
        /** E, > 0; default 5. */
        double getEggLayingCoefficient() const { return eggLayingCoefficient_; }

        /**
         * [Min_egg, Max_egg], the range of each nest's egg count in Eq. 1.
         * @throws ompl::Exception naming minEggs and maxEggs and their values unless 1 <= minEggs <= maxEggs.
         */
        void setEggRange(std::size_t minEggs, std::size_t maxEggs);
        /** Min_egg, >= 1; default 2. */
        std::size_t getMinEggs() const { return minEggs_; }
        /** Max_egg, >= Min_egg; default 4. */
        std::size_t getMaxEggs() const { return maxEggs_; }

        /**
         * How many times an egg outside its ELR is drawn afresh before it is scaled onto the ELR boundary
         * (0: scale at once). Redraws cost no fitness evaluations.
         * @throws ompl::Exception naming max_redraws and the value if > 1000.
         */
        void setMaxRedraws(std::size_t redraws);
        /** The redraw cap; default 10. */
        std::size_t getMaxRedraws() const { return maxRedraws_; }

        /** The sign of Eq. 11. */
        void setAlphaUpdate(AlphaUpdate update) { alphaUpdate_ = update; }
        /** Default AlphaUpdate::Increasing (the paper). */
        AlphaUpdate getAlphaUpdate() const { return alphaUpdate_; }

        /** The reading of Eq. 10. */
        void setSwitchingUpdate(SwitchingUpdate update) { switchingUpdate_ = update; }
        /** Default SwitchingUpdate::Paper. */
        SwitchingUpdate getSwitchingUpdate() const { return switchingUpdate_; }

        /** The scale of the local walk. */
        void setLocalWalkScale(LocalWalkScale scale) { localWalkScale_ = scale; }
        /** Default LocalWalkScale::Relative. */
        LocalWalkScale getLocalWalkScale() const { return localWalkScale_; }

    private:
        std::size_t nestCount_{25};
        std::size_t maxIterations_{50};
        double initialSwitching_{0.25};
        double switchingClamp_{0.75};
        double maxStep_{20.0};
        double initialStepFraction_{0.1};
        LevyFlight levy_{1.5};
        double eggLayingCoefficient_{5.0};
        std::size_t minEggs_{2};
        std::size_t maxEggs_{4};
        std::size_t maxRedraws_{10};
        AlphaUpdate alphaUpdate_{AlphaUpdate::Increasing};
        SwitchingUpdate switchingUpdate_{SwitchingUpdate::Paper};
        LocalWalkScale localWalkScale_{LocalWalkScale::Relative};
    };

    using ModifiedCuckooSearchPtr = std::shared_ptr<ModifiedCuckooSearch>;
}  // namespace twinmcs
