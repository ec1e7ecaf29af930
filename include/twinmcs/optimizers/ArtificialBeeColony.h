// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/StepOptimizer.h>

#include <cstddef>
#include <memory>

namespace twinmcs
{
    /**
     * The ABCO competitor: the artificial bee colony of D. Karaboga and B. Basturk, "A powerful and efficient
     * algorithm for numerical function optimization: artificial bee colony (ABC) algorithm", Journal of
     * Global Optimization 39, 2007, doi 10.1007/s10898-007-9149-x, as Karaboga's reference code runs it; used
     * for multi-robot path planning by P. Bhattacharjee, P. Rakshit, I. Goswami, A. Konar and A. K. Nagar,
     * "Multi-robot path-planning using artificial bee colony optimization algorithm", NaBIC 2011.
     *
     * @par Algorithm (one minimize() call, i.e. one planning step)
     * SN food sources; the first is the problem's initial point (clipped onto the box), the others uniform
     * in the box; every source has a trial counter, 0 to start. The move from source i: v = x_i except in
     * one variable j, v_j = x_ij + phi (x_ij - x_kj), with j drawn among the variables of positive width
     * (reading: a fixed variable cannot move, so drawing it would waste the evaluation), k != i a random
     * other source and phi ~ U(-1, 1); v is clipped to the box and evaluated; if it is strictly better the
     * source moves there and its counter is reset, otherwise the counter grows by one. Greedy selection
     * compares the fitness f itself, which orders points as the quality 1/(1+f) (f >= 0), 1 + |f| (f < 0)
     * does, without that quality's rounding near f = 0. Each cycle:
     * 1. Employed bees: the move from every source, in order.
     * 2. Onlookers (SN of them): with the qualities q after the employed phase, p_i = 0.9 q_i / max q + 0.1;
     *    the sources are visited in turn (i = 0, 1, ..., wrapping around) and an onlooker takes source i with
     *    probability p_i and makes the move from it, until SN onlookers have moved.
     * 3. Scout: the source with the most trials (the first of them), once its counter reaches trialLimit,
     *    is abandoned and re-drawn uniformly in the box (evaluated, kept whatever its fitness, counter 0).
     *    Reading: Karaboga's code waits until the counter exceeds the limit; here it fires at the limit.
     * That is SN evaluations to start, 2 SN a cycle, and one more in a cycle whose scout fires. The best
     * point ever evaluated is kept apart and returned, so a scout that abandons the best source does not
     * lose it.
     *
     * minimize() polls the termination condition before every evaluation but the first.
     */
    class ArtificialBeeColony : public StepOptimizer
    {
    public:
        /** ABC with the defaults: 25 food sources, trial limit 10, 50 cycles. */
        ArtificialBeeColony();

        /** "ABCO". */
        const char *name() const override;

        /**
         * @copydoc StepOptimizer::minimize
         * An initial point outside the box is clipped onto it.
         * @throws ompl::Exception also if the problem has no variables, a bound or the initial point is not
         *         finite, or the fitness is empty.
         */
        StepResult minimize(const StepProblem &problem, ompl::RNG &rng,
                            const ompl::base::PlannerTerminationCondition &ptc) const override;
        /** The table: food_sources, trial_limit, max_iterations. */
        void declareParameters(OptimizerParameters &table) override;

        /**
         * SN, the number of food sources (and of employed bees, and of onlookers).
         * @throws ompl::Exception naming foodSourceCount and the value if count < 2 (a move needs another
         *         source).
         */
        void setFoodSourceCount(std::size_t count);
        /** SN, >= 2; default 25. */
        std::size_t getFoodSourceCount() const { return foodSourceCount_; }

        /**
         * limit: the number of failed moves from a source after which a scout may abandon it.
         * @throws ompl::Exception naming trialLimit and the value if limit < 1.
         */
        void setTrialLimit(std::size_t limit);
        /** limit, >= 1; default 10 (so scouts act within a step's 50 cycles). */
        std::size_t getTrialLimit() const { return trialLimit_; }

        /**
         * The cycle budget of one minimize() call (a problem's evaluation budget, when set, replaces it).
         * @throws ompl::Exception naming maxIterations and the value if iterations < 1.
         */
        void setMaxIterations(std::size_t iterations);
        /** The cycle budget, >= 1; default 50. */
        std::size_t getMaxIterations() const { return maxIterations_; }

        /**
         * The quality of a fitness value: 1 / (1 + f) for f >= 0, 1 + |f| for f < 0 (higher is better);
         * 0 for f = +inf.
         */
        static double quality(double f);

    private:
        std::size_t foodSourceCount_{25};
        std::size_t trialLimit_{10};
        std::size_t maxIterations_{50};
    };

    using ArtificialBeeColonyPtr = std::shared_ptr<ArtificialBeeColony>;
}  // namespace twinmcs
