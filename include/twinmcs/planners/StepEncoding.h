// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/StepOptimizer.h>
#include <twinmcs/planners/StepSettings.h>

#include <ompl/base/State.h>

#include <vector>

namespace twinmcs
{
    /**
     * How a step-wise planner reads its problem (StepwisePlanner, Algorithm 2 of Sahu, Das and Kabat): the
     * decision variables of a step, the box and initial habitat C around the current state, the decoding of a
     * decision C' into a state, and its fitness F(C'). Two encodings:
     * - PairEncoding: robot pairs; the next centres of both robots of every pair (4 numbers a pair).
     * - RealVectorEncoding: any space with real coordinates (copyToReals / copyFromReals).
     * An encoding lives for one solve(); evaluate() and decode() do not allocate.
     */
    class StepEncoding
    {
    public:
        virtual ~StepEncoding() = default;

        /** What the encoding reads, for the log ("robot pairs", "generic real coordinates"). */
        virtual const char *name() const = 0;

        /** The number of decision variables. */
        virtual unsigned int dimension() const = 0;

        /**
         * Fills the box and the initial decision (the habitat) of a step from `current`; `previous` is the
         * path's state before `current` when the last step moved (null otherwise), the smoothness reference.
         */
        virtual void makeBox(const ompl::base::State *current, const ompl::base::State *previous,
                             StepProblem &problem) = 0;

        /** Decodes decision x from `current` into `out`; false if it is infeasible before any check. */
        virtual bool decode(const std::vector<double> &x, const ompl::base::State *current,
                            ompl::base::State *out) const = 0;

        /**
         * The fitness of decision x from `current`, decoded into `scratch` (`decoded` tells whether it decoded;
         * if not, scratch is stale and the fitness is above the collision penalty). `checkMotion` also requires
         * the motion from `current` to be valid.
         */
        virtual double evaluate(const std::vector<double> &x, const ompl::base::State *current,
                                ompl::base::State *scratch, bool checkMotion, bool &decoded) const = 0;

        /** True if the goal state is within one step of `current` (every robot, or the state's distance). */
        virtual bool goalWithinStep(const ompl::base::State *current) const = 0;

        /** The measure of progress that stuck detection watches (the sum of the goal distances). */
        virtual double progress(const ompl::base::State *state) const = 0;
    };
}  // namespace twinmcs
