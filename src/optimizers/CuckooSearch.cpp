// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/optimizers/CuckooSearch.h>

#include "OptimizerSupport.h"

#include <twinmcs/optimizers/OptimizerParameters.h>

#include <ompl/util/Exception.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace twinmcs
{
    namespace
    {
        constexpr const char *kName = "CuckooSearch";
    }  // namespace

    CuckooSearch::CuckooSearch() = default;

    const char *CuckooSearch::name() const
    {
        return "CS";
    }

    void CuckooSearch::setNestCount(std::size_t count)
    {
        if (count < 2)
        {
            throw ompl::Exception(kName, "nestCount must be at least 2, given " + std::to_string(count));
        }
        nestCount_ = count;
    }

    void CuckooSearch::setDiscoveryProbability(double pa)
    {
        detail::requireParameter(pa > 0.0 && pa < 1.0, kName, "discoveryProbability", "in (0, 1)", pa);
        discoveryProbability_ = pa;
    }

    void CuckooSearch::setLevyExponent(double beta)
    {
        detail::requireParameter(beta > 0.0 && beta < 2.0, kName, "levyExponent", "in (0, 2)", beta);
        levy_ = LevyFlight(beta);
    }

    void CuckooSearch::setStepScale(double scale)
    {
        detail::requireParameter(std::isfinite(scale) && scale > 0.0, kName, "stepScale", "finite and > 0", scale);
        stepScale_ = scale;
    }

    void CuckooSearch::setMaxIterations(std::size_t iterations)
    {
        if (iterations < 1)
        {
            throw ompl::Exception(kName, "maxIterations must be at least 1, given " + std::to_string(iterations));
        }
        maxIterations_ = iterations;
    }

    StepResult CuckooSearch::minimize(const StepProblem &problem, ompl::RNG &rng,
                                      const ompl::base::PlannerTerminationCondition &ptc) const
    {
        const std::size_t dim = detail::checkProblem(problem, kName);
        const std::vector<double> &lower = problem.lower;
        const std::vector<double> &upper = problem.upper;
        const std::size_t n = nestCount_;

        StepResult result;
        detail::Evaluator evaluator(problem, ptc, result);
        detail::Population pop(n, dim);
        std::vector<double> best(dim);
        std::vector<std::size_t> perm1(n);
        std::vector<std::size_t> perm2(n);

        if (pop.initialize(problem, rng, evaluator))
        {
            for (std::size_t iteration = 0; detail::continueIterating(problem, iteration, maxIterations_); ++iteration)
            {
                // 1. Levy proposals around every nest, scaled by its offset from the best.
                best = pop.nests[pop.best];
                for (std::size_t i = 0; i < n; ++i)
                {
                    const std::vector<double> &x = pop.nests[i];
                    std::vector<double> &egg = pop.eggs[i];
                    for (std::size_t k = 0; k < dim; ++k)
                    {
                        const double step = stepScale_ * levy_.sample(rng) * (x[k] - best[k]);
                        egg[k] = detail::clip(x[k] + step * rng.gaussian01(), lower[k], upper[k], x[k]);
                    }
                }
                if (!pop.replaceWhereNotWorse(evaluator))
                {
                    break;
                }

                // 2. Discovery: rebuild a fraction 1 - p_a of the components from two random nests.
                std::iota(perm1.begin(), perm1.end(), std::size_t{0});
                std::iota(perm2.begin(), perm2.end(), std::size_t{0});
                rng.shuffle(perm1.begin(), perm1.end());
                rng.shuffle(perm2.begin(), perm2.end());
                const double r = rng.uniform01();
                for (std::size_t i = 0; i < n; ++i)
                {
                    const std::vector<double> &x = pop.nests[i];
                    const std::vector<double> &a = pop.nests[perm1[i]];
                    const std::vector<double> &b = pop.nests[perm2[i]];
                    std::vector<double> &egg = pop.eggs[i];
                    for (std::size_t k = 0; k < dim; ++k)
                    {
                        const bool rebuilt = rng.uniform01() > discoveryProbability_;
                        egg[k] = rebuilt ? detail::clip(x[k] + r * (a[k] - b[k]), lower[k], upper[k], x[k]) : x[k];
                    }
                }
                if (!pop.replaceWhereNotWorse(evaluator))
                {
                    break;
                }

                // 3. The best was updated by each replacement.
                ++result.iterations;
            }
        }

        pop.report(result);
        return result;
    }

    void CuckooSearch::declareParameters(OptimizerParameters &table)
    {
        table.add<unsigned int>("nests", "2:1:1000", [this](unsigned int v) { setNestCount(v); },
                       [this] { return static_cast<unsigned int>(getNestCount()); });
        table.add<double>("discovery_probability", "0.01:0.01:0.99", [this](double v) { setDiscoveryProbability(v); },
                       [this] { return static_cast<double>(getDiscoveryProbability()); });
        table.add<double>("beta", "0.1:0.1:1.9", [this](double v) { setLevyExponent(v); },
                       [this] { return static_cast<double>(getLevyExponent()); });
        table.add<double>("step_scale", "0.001:0.001:10.", [this](double v) { setStepScale(v); },
                       [this] { return static_cast<double>(getStepScale()); });
        table.add<unsigned int>("max_iterations", "1:1:10000", [this](unsigned int v) { setMaxIterations(v); },
                       [this] { return static_cast<unsigned int>(getMaxIterations()); });
    }
}  // namespace twinmcs
