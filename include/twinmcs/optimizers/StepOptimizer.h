// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace twinmcs
{
    class OptimizerParameters;

    /**
     * One per-step search problem: minimise `fitness` over the box [lower, upper] (one entry per decision
     * variable, e.g. the next centres of a pair's two robots, px). An optimiser sees the box, the fitness and
     * its budget, nothing else: that is what makes CS, MCS, ICFA and ABCO interchangeable and comparable at
     * equal cost.
     */
    struct StepProblem
    {
        /** Lower corner of the box, one entry per variable. */
        std::vector<double> lower;
        /** Upper corner of the box (upper[k] >= lower[k]). */
        std::vector<double> upper;
        /** The current decision (inside the box): the habitat the first nests are laid around. */
        std::vector<double> initial;
        /** The value to minimise; may return a large penalty for infeasible points, never NaN. */
        std::function<double(const std::vector<double> &)> fitness;
        /**
         * The evaluation budget of the search: 0 (default) lets the optimiser's own iteration budget decide;
         * n > 0 makes the optimiser iterate until it has made exactly n fitness evaluations (or the
         * termination condition fires), whatever its iteration budget. This is how CS, MCS, ICFA and ABCO are
         * compared at equal cost.
         */
        std::size_t maxEvaluations{0};
        /**
         * Convergence: 0 (default) is off; n > 0 also ends the search after n evaluations in a row that find
         * nothing better than the best so far (or when the budget is spent, whichever comes first).
         */
        std::size_t patience{0};
        /**
         * False (default): every egg is evaluated. True: an egg equal to its nest in every variable (a local walk
         * in which no variable switched) keeps its nest's fitness without an evaluation; the fitness is a
         * function of the point, so only the count of evaluations changes (population methods that lay eggs:
         * CS, MCS).
         */
        bool skipUnchanged{false};
    };

    /** What an optimiser found. */
    struct StepResult
    {
        /** The best point found (inside the box). */
        std::vector<double> best;
        /** Its fitness. */
        double fitness{0.0};
        /** Fitness evaluations made. */
        std::size_t evaluations{0};
        /** Iterations (generations) completed. */
        std::size_t iterations{0};
        /** True if the termination condition stopped the search before its iteration budget. */
        bool interrupted{false};
    };

    /** A per-step optimiser (cuckoo search, modified cuckoo search, ...). */
    class StepOptimizer
    {
    public:
        virtual ~StepOptimizer() = default;

        /** A short name, e.g. "CS". */
        virtual const char *name() const = 0;

        /**
         * Minimises problem.fitness over the box. Polls `ptc` inside its iteration loop and returns the best so
         * far (interrupted = true) as soon as it fires. Draws all randomness from `rng`, so the same seed gives
         * the same result. const: the optimiser's parameters are not changed by a search.
         * @throws ompl::Exception if the box and initial point have different sizes, or lower > upper.
         */
        virtual StepResult minimize(const StepProblem &problem, ompl::RNG &rng,
                                    const ompl::base::PlannerTerminationCondition &ptc) const = 0;

        /**
         * Declares the optimiser's parameters, one row each, in the table of the planner that owns it (its
         * ParamSet): names, range hints and the validating setters and getters. Default: none.
         */
        virtual void declareParameters(OptimizerParameters & /*table*/) {}
    };

    using StepOptimizerPtr = std::shared_ptr<StepOptimizer>;
}  // namespace twinmcs
