// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/LevyFlight.h>
#include <twinmcs/optimizers/StepOptimizer.h>

#include <cstddef>
#include <memory>

namespace twinmcs
{
    /**
     * Basic cuckoo search, the CS baseline: X.-S. Yang and S. Deb, "Cuckoo search via Levy flights", World
     * Congress on Nature & Biologically Inspired Computing (NaBIC), 2009, doi 10.1109/NABIC.2009.5393690,
     * as Yang's reference implementation runs it (see also Yang & Deb, "Cuckoo search: recent advances and
     * applications", Neural Computing and Applications 24, 2014, doi 10.1007/s00521-013-1367-1). It is the
     * CS competitor of B. Sahu, P. K. Das and M. R. Kabat, "Multi-robot cooperation and path planning using
     * modified cuckoo search".
     *
     * @par Algorithm
     * n nests; the first is the problem's initial point (clipped onto the box), the others are uniform in
     * the box. Each iteration:
     * 1. Levy proposal for every nest x: new = x + stepScale * L * (x - best) * N(0, 1) per component, with
     *    L a Mantegna Levy step (LevyFlight) and best the best nest at the start of the phase; clip to the
     *    box; keep the new point where it is not worse (<=).
     * 2. Discovery: per component the mask K = (U(0, 1) > p_a); new = x + r * (x[perm1] - x[perm2]) * K,
     *    with perm1, perm2 two random permutations of the nests and one scalar r ~ U(0, 1) per iteration
     *    (as in Yang's code; the papers write a step size without saying how often it is drawn); clip; keep
     *    where not worse.
     * 3. Update the best.
     * That is n evaluations to start and 2n per iteration. All proposals of a phase are drawn before any
     * of them is evaluated, as in Yang's vectorised code.
     *
     * minimize() polls the termination condition before every evaluation but the first.
     */
    class CuckooSearch : public StepOptimizer
    {
    public:
        /** CS with Yang's defaults: 25 nests, p_a = 0.25, beta = 1.5, step scale 0.01, 50 iterations. */
        CuckooSearch();

        /** "CS". */
        const char *name() const override;

        /**
         * @copydoc StepOptimizer::minimize
         * An initial point outside the box is clipped onto it.
         * @throws ompl::Exception also if the problem has no variables, a bound or the initial point is not
         *         finite, or the fitness is empty.
         */
        StepResult minimize(const StepProblem &problem, ompl::RNG &rng,
                            const ompl::base::PlannerTerminationCondition &ptc) const override;
        /** The table: nests, discovery_probability, beta, step_scale, max_iterations. */
        void declareParameters(OptimizerParameters &table) override;

        /**
         * The number of nests n (population size).
         * @throws ompl::Exception naming nestCount and the value if count < 2.
         */
        void setNestCount(std::size_t count);
        /** The number of nests, >= 2; default 25. */
        std::size_t getNestCount() const { return nestCount_; }

        /**
         * The discovery (abandonment) probability p_a: each component of a nest is rebuilt in the discovery
         * phase with probability 1 - p_a.
         * @throws ompl::Exception naming discoveryProbability and the value if pa is not in (0, 1).
         */
        void setDiscoveryProbability(double pa);
        /** p_a, in (0, 1); default 0.25. */
        double getDiscoveryProbability() const { return discoveryProbability_; }

        /**
         * The Levy exponent beta of the proposals.
         * @throws ompl::Exception naming levyExponent and the value if beta is not in (0, 2) (see LevyFlight).
         */
        void setLevyExponent(double beta);
        /** beta, in (0, 2); default 1.5. */
        double getLevyExponent() const { return levy_.beta(); }

        /**
         * The step scale of the Levy proposal (Yang's 0.01; dimensionless, it multiplies x - best).
         * @throws ompl::Exception naming stepScale and the value if scale is not finite and > 0.
         */
        void setStepScale(double scale);
        /** The step scale, > 0; default 0.01. */
        double getStepScale() const { return stepScale_; }

        /**
         * The iteration budget of one minimize() call (a problem's evaluation budget, when set, replaces it).
         * @throws ompl::Exception naming maxIterations and the value if iterations < 1.
         */
        void setMaxIterations(std::size_t iterations);
        /** The iteration budget, >= 1; default 50. */
        std::size_t getMaxIterations() const { return maxIterations_; }

    private:
        std::size_t nestCount_{25};
        double discoveryProbability_{0.25};
        LevyFlight levy_{1.5};
        double stepScale_{0.01};
        std::size_t maxIterations_{50};
    };

    using CuckooSearchPtr = std::shared_ptr<CuckooSearch>;
}  // namespace twinmcs
