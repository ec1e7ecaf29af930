// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/StepOptimizer.h>

#include <ompl/util/RandomNumbers.h>

#include <cstddef>
#include <vector>

// Internal to the optimizers component; not installed.
namespace twinmcs::detail
{
    /** The settings of ICFA's colony move (ImperialistFireflySearch.h, steps 1-3). */
    struct FireflyMoveSettings
    {
        double beta0;
        double betaMin;
        double gamma;
        /** a_FA, the scale of the random walk. */
        double randomization;
        /** True for the position-dependent walk s = |u - u_imp|, false for s = 1. */
        bool positionWalk;
        double revolutionProbability;
        double revolutionScale;
        double revolutionFraction;
    };

    /**
     * ICFA's move of one colony toward its imperialist in coordinates normalised to the problem's box: the
     * firefly attraction with its random walk, the revolution, and the clip onto the box. Buffers are
     * allocated once, in the constructor.
     */
    class FireflyMove
    {
    public:
        FireflyMove(const StepProblem &problem, const FireflyMoveSettings &settings);

        /** The moved colony `x` (attracted by its imperialist `y`) into `trial`, clipped onto the box. */
        void move(const std::vector<double> &x, const std::vector<double> &y, ompl::RNG &rng,
                  std::vector<double> &trial);

    private:
        FireflyMoveSettings settings_;
        std::vector<double> lower_;
        std::vector<double> upper_;
        std::vector<double> width_;
        /** The variables of positive width, and a buffer to draw the revolved ones from. */
        std::vector<std::size_t> freeVars_;
        std::vector<std::size_t> pick_;
        /** How many variables a revolution moves: ceil(revolutionFraction * free variables). */
        std::size_t revolved_{0};
    };
}  // namespace twinmcs::detail
