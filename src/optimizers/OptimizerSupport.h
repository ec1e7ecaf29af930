// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/NumberText.h>
#include <twinmcs/optimizers/StepOptimizer.h>

#include <ompl/util/Exception.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

// Internal helpers shared by the optimisers of this component; not installed.
namespace twinmcs::detail
{
    /**
     * Validates a parameter setting.
     * @throws ompl::Exception(who, "<name> must be <range>, given <value>") unless `ok`.
     */
    inline void requireParameter(bool ok, const char *who, const char *name, const char *range, double value)
    {
        if (!ok)
        {
            throw ompl::Exception(who, std::string(name) + " must be " + range + ", given " + formatNumber(value));
        }
    }

    /**
     * Checks a problem before a search.
     * @return the number of variables.
     * @throws ompl::Exception prefixed with `who` if there are no variables, the box and the initial point
     *         have different sizes, a bound is not finite, lower > upper, the initial point is not finite, or
     *         the fitness is empty.
     */
    std::size_t checkProblem(const StepProblem &problem, const char *who);

    /** `value` clipped to [lower, upper]; `fallback` if `value` is NaN. */
    inline double clip(double value, double lower, double upper, double fallback)
    {
        if (std::isnan(value))
        {
            return fallback;
        }
        return value < lower ? lower : (value > upper ? upper : value);
    }

    /** Draws `x` uniformly in the problem's box (x has one entry per variable). */
    void drawUniform(const StepProblem &problem, ompl::RNG &rng, std::vector<double> &x);

    /**
     * The indices of the variables whose box has positive width (upper > lower), in order, into `out`
     * (cleared first; its capacity is kept, so a buffer sized once per search does not reallocate).
     */
    void freeVariables(const StepProblem &problem, std::vector<std::size_t> &out);

    /**
     * The loop condition of an optimiser's iterations: with an evaluation budget (problem.maxEvaluations > 0)
     * the search runs until the Evaluator refuses, otherwise for `maxIterations` iterations.
     */
    inline bool continueIterating(const StepProblem &problem, std::size_t iteration, std::size_t maxIterations)
    {
        return problem.maxEvaluations > 0 || iteration < maxIterations;
    }

    /**
     * Counts fitness evaluations into a result and polls the termination condition before each one, so a
     * search stops within one evaluation of the condition firing; refuses evaluations beyond the problem's
     * evaluation budget (maxEvaluations, when > 0) and, with a patience (StepProblem::patience > 0), once that
     * many evaluations in a row have found nothing better than the best so far.
     */
    class Evaluator
    {
    public:
        Evaluator(const StepProblem &problem, const ompl::base::PlannerTerminationCondition &ptc,
                  StepResult &result)
          : problem_(problem), ptc_(ptc), result_(result)
        {
        }

        /** Evaluates `x` unconditionally (the initial point, so that every search has a result). */
        double evaluateNow(const std::vector<double> &x)
        {
            ++result_.evaluations;
            const double value = problem_.fitness(x);
            if (result_.evaluations == 1 || value < best_)
            {
                best_ = value;
                sinceBest_ = 0;
            }
            else
                ++sinceBest_;
            return value;
        }

        /** True once the evaluation budget (if any) is spent, or the search has run out of patience (if any). */
        bool exhausted() const
        {
            return (problem_.maxEvaluations > 0 && result_.evaluations >= problem_.maxEvaluations) ||
                   (problem_.patience > 0 && sinceBest_ >= problem_.patience);
        }

        /** True if an egg equal to its nest keeps the nest's fitness unevaluated (StepProblem::skipUnchanged). */
        bool skipsUnchanged() const { return problem_.skipUnchanged; }

        /**
         * Evaluates `x` into `value` unless the budget is spent or the termination condition has fired.
         * @return false, evaluating nothing, if the budget is spent, or if the condition has fired (then the
         *         result is marked interrupted).
         */
        bool evaluate(const std::vector<double> &x, double &value)
        {
            if (exhausted())
            {
                return false;
            }
            if (ptc_())
            {
                result_.interrupted = true;
                return false;
            }
            value = evaluateNow(x);
            return true;
        }

    private:
        const StepProblem &problem_;
        const ompl::base::PlannerTerminationCondition &ptc_;
        StepResult &result_;
        double best_{0.0};
        std::size_t sinceBest_{0};
    };

    /**
     * The best point evaluated so far, kept apart from a population whose members may move away from it
     * (ICFA's colonies move without a greedy check; ABCO's scouts re-draw a source).
     */
    struct BestSoFar
    {
        /** An empty record for points of `dim` variables. */
        explicit BestSoFar(std::size_t dim) : point(dim) {}

        /** Keeps a copy of `x` if it is the first point offered or strictly better (<) than the best. */
        void offer(const std::vector<double> &x, double value)
        {
            if (!found || value < fitness)
            {
                point = x;
                fitness = value;
                found = true;
            }
        }

        /** Writes the best point and its fitness into `result`. */
        void report(StepResult &result) const
        {
            result.best = point;
            result.fitness = fitness;
        }

        std::vector<double> point;
        double fitness{0.0};
        bool found{false};
    };

    /** The nests of one search and their eggs: buffers allocated once per minimize() call. */
    struct Population
    {
        /** n nests of `dim` variables each. */
        Population(std::size_t n, std::size_t dim);

        /**
         * Lays the first nests: nest 0 is the problem's initial point clipped onto the box (evaluated even if
         * the condition has fired), the others are uniform in the box.
         * @return false if the condition fired before every nest was evaluated.
         */
        bool initialize(const StepProblem &problem, ompl::RNG &rng, Evaluator &evaluator);

        /**
         * Evaluates every egg in nest order and keeps it where it is not worse (<=) than its nest, updating
         * the best; an egg equal to its nest is skipped when the evaluator skips unchanged points.
         * @return false if the evaluator refused (the condition fired, the budget or the patience ran out: the
         *         remaining eggs are not evaluated).
         */
        bool replaceWhereNotWorse(Evaluator &evaluator);

        /** Writes the best nest and its fitness into `result`. */
        void report(StepResult &result) const;

        std::vector<std::vector<double>> nests;
        std::vector<double> fitness;
        std::vector<std::vector<double>> eggs;
        /** Index of the best nest among the evaluated ones. */
        std::size_t best{0};
    };
}  // namespace twinmcs::detail
