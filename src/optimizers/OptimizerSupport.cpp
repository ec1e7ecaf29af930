// SPDX-License-Identifier: BSD-3-Clause
#include "OptimizerSupport.h"

#include <ompl/util/Exception.h>

#include <cmath>
#include <sstream>
#include <utility>

namespace twinmcs::detail
{
    std::size_t checkProblem(const StepProblem &problem, const char *who)
    {
        const std::size_t dim = problem.lower.size();
        if (dim == 0)
        {
            throw ompl::Exception(who, "the problem has no variables");
        }
        if (problem.upper.size() != dim || problem.initial.size() != dim)
        {
            throw ompl::Exception(who, "lower, upper and initial must have the same size, given " +
                                           std::to_string(dim) + ", " + std::to_string(problem.upper.size()) +
                                           " and " + std::to_string(problem.initial.size()));
        }
        for (std::size_t k = 0; k < dim; ++k)
        {
            const double lo = problem.lower[k];
            const double hi = problem.upper[k];
            if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
            {
                throw ompl::Exception(who, "variable " + std::to_string(k) +
                                               " needs finite bounds with lower <= upper, given [" +
                                               formatNumber(lo) + ", " + formatNumber(hi) + "]");
            }
            if (!std::isfinite(problem.initial[k]))
            {
                throw ompl::Exception(who, "initial[" + std::to_string(k) + "] must be finite, given " +
                                               formatNumber(problem.initial[k]));
            }
        }
        if (!problem.fitness)
        {
            throw ompl::Exception(who, "the problem has no fitness function");
        }
        return dim;
    }

    void drawUniform(const StepProblem &problem, ompl::RNG &rng, std::vector<double> &x)
    {
        for (std::size_t k = 0; k < x.size(); ++k)
        {
            x[k] = rng.uniformReal(problem.lower[k], problem.upper[k]);
        }
    }

    void freeVariables(const StepProblem &problem, std::vector<std::size_t> &out)
    {
        out.clear();
        for (std::size_t k = 0; k < problem.lower.size(); ++k)
        {
            if (problem.upper[k] > problem.lower[k])
            {
                out.push_back(k);
            }
        }
    }

    Population::Population(std::size_t n, std::size_t dim)
      : nests(n, std::vector<double>(dim)), fitness(n, 0.0), eggs(n, std::vector<double>(dim))
    {
    }

    bool Population::initialize(const StepProblem &problem, ompl::RNG &rng, Evaluator &evaluator)
    {
        const std::size_t dim = problem.lower.size();
        best = 0;
        for (std::size_t i = 0; i < nests.size(); ++i)
        {
            std::vector<double> &x = nests[i];
            if (i == 0)
            {
                for (std::size_t k = 0; k < dim; ++k)
                {
                    x[k] = clip(problem.initial[k], problem.lower[k], problem.upper[k], problem.lower[k]);
                }
                fitness[i] = evaluator.evaluateNow(x);
            }
            else
            {
                drawUniform(problem, rng, x);
                if (!evaluator.evaluate(x, fitness[i]))
                {
                    return false;
                }
            }
            if (fitness[i] < fitness[best])
            {
                best = i;
            }
        }
        return true;
    }

    bool Population::replaceWhereNotWorse(Evaluator &evaluator)
    {
        for (std::size_t i = 0; i < nests.size(); ++i)
        {
            // The same point has the same fitness: replacing the nest by it would change nothing.
            if (evaluator.skipsUnchanged() && eggs[i] == nests[i])
                continue;
            double value = 0.0;
            if (!evaluator.evaluate(eggs[i], value))
            {
                return false;
            }
            if (value <= fitness[i])
            {
                std::swap(nests[i], eggs[i]);
                fitness[i] = value;
                if (value < fitness[best])
                {
                    best = i;
                }
            }
        }
        return true;
    }

    void Population::report(StepResult &result) const
    {
        result.best = nests[best];
        result.fitness = fitness[best];
    }
}  // namespace twinmcs::detail
