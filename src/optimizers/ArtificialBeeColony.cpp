// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/optimizers/ArtificialBeeColony.h>

#include "OptimizerSupport.h"

#include <twinmcs/optimizers/OptimizerParameters.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace twinmcs
{
    namespace
    {
        constexpr const char *kName = "ArtificialBeeColony";
    }  // namespace

    ArtificialBeeColony::ArtificialBeeColony() = default;

    const char *ArtificialBeeColony::name() const
    {
        return "ABCO";
    }

    double ArtificialBeeColony::quality(double f)
    {
        return f >= 0.0 ? 1.0 / (1.0 + f) : 1.0 + std::abs(f);
    }

    void ArtificialBeeColony::setFoodSourceCount(std::size_t count)
    {
        detail::requireParameter(count >= 2, kName, "foodSourceCount", "at least 2", static_cast<double>(count));
        foodSourceCount_ = count;
    }

    void ArtificialBeeColony::setTrialLimit(std::size_t limit)
    {
        detail::requireParameter(limit >= 1, kName, "trialLimit", "at least 1", static_cast<double>(limit));
        trialLimit_ = limit;
    }

    void ArtificialBeeColony::setMaxIterations(std::size_t iterations)
    {
        detail::requireParameter(iterations >= 1, kName, "maxIterations", "at least 1",
                                 static_cast<double>(iterations));
        maxIterations_ = iterations;
    }

    StepResult ArtificialBeeColony::minimize(const StepProblem &problem, ompl::RNG &rng,
                                             const ompl::base::PlannerTerminationCondition &ptc) const
    {
        const std::size_t dim = detail::checkProblem(problem, kName);
        const std::vector<double> &lower = problem.lower;
        const std::vector<double> &upper = problem.upper;
        const std::size_t n = foodSourceCount_;

        StepResult result;
        detail::Evaluator evaluator(problem, ptc, result);
        // The food sources are pop.nests with their fitness in pop.fitness; pop.eggs[0] is the candidate.
        detail::Population pop(n, dim);
        detail::BestSoFar best(dim);
        std::vector<double> &candidate = pop.eggs[0];
        std::vector<std::size_t> trials(n, 0);
        std::vector<double> probability(n);
        std::vector<std::size_t> freeVars;
        freeVars.reserve(dim);
        detail::freeVariables(problem, freeVars);
        const int lastVariable = static_cast<int>(freeVars.empty() ? dim : freeVars.size()) - 1;
        const int lastOther = static_cast<int>(n) - 2;

        // The move from source i (employed bee or onlooker), with greedy selection; false if the evaluation
        // was refused (budget spent or condition fired).
        const auto moveFrom = [&](std::size_t i) {
            const auto drawn = static_cast<std::size_t>(rng.uniformInt(0, lastVariable));
            const std::size_t j = freeVars.empty() ? drawn : freeVars[drawn];
            auto k = static_cast<std::size_t>(rng.uniformInt(0, lastOther));
            k += k >= i ? 1 : 0;
            const double phi = rng.uniformReal(-1.0, 1.0);
            const std::vector<double> &x = pop.nests[i];
            candidate = x;
            candidate[j] = detail::clip(x[j] + phi * (x[j] - pop.nests[k][j]), lower[j], upper[j], x[j]);
            double value = 0.0;
            if (!evaluator.evaluate(candidate, value))
            {
                return false;
            }
            if (value < pop.fitness[i])
            {
                std::swap(pop.nests[i], candidate);
                pop.fitness[i] = value;
                trials[i] = 0;
                best.offer(pop.nests[i], value);
            }
            else
            {
                ++trials[i];
            }
            return true;
        };

        bool stopped = !pop.initialize(problem, rng, evaluator);
        best.offer(pop.nests[pop.best], pop.fitness[pop.best]);
        for (std::size_t cycle = 0; !stopped && detail::continueIterating(problem, cycle, maxIterations_); ++cycle)
        {
            // 1. Employed bees: the move from every source.
            for (std::size_t i = 0; i < n && !stopped; ++i)
            {
                stopped = !moveFrom(i);
            }
            if (stopped)
            {
                break;
            }

            // 2. Onlookers: source i is taken with probability 0.9 q_i / max q + 0.1.
            double maxQuality = 0.0;
            for (std::size_t i = 0; i < n; ++i)
            {
                probability[i] = quality(pop.fitness[i]);
                maxQuality = std::max(maxQuality, probability[i]);
            }
            for (double &p : probability)
            {
                p = maxQuality > 0.0 ? 0.9 * p / maxQuality + 0.1 : 1.0;
            }
            for (std::size_t onlookers = 0, i = 0; onlookers < n && !stopped; i = (i + 1) % n)
            {
                if (rng.uniform01() < probability[i])
                {
                    ++onlookers;
                    stopped = !moveFrom(i);
                }
            }
            if (stopped)
            {
                break;
            }

            // 3. Scout: the most tried source is re-drawn once its counter reaches the limit.
            const auto scout =
                static_cast<std::size_t>(std::max_element(trials.begin(), trials.end()) - trials.begin());
            if (trials[scout] >= trialLimit_)
            {
                detail::drawUniform(problem, rng, candidate);
                double value = 0.0;
                if (!evaluator.evaluate(candidate, value))
                {
                    break;
                }
                std::swap(pop.nests[scout], candidate);
                pop.fitness[scout] = value;
                trials[scout] = 0;
                best.offer(pop.nests[scout], value);
            }
            ++result.iterations;
        }

        best.report(result);
        return result;
    }

    void ArtificialBeeColony::declareParameters(OptimizerParameters &table)
    {
        table.add<unsigned int>("food_sources", "2:1:1000", [this](unsigned int v) { setFoodSourceCount(v); },
                       [this] { return static_cast<unsigned int>(getFoodSourceCount()); });
        table.add<unsigned int>("trial_limit", "1:1:10000", [this](unsigned int v) { setTrialLimit(v); },
                       [this] { return static_cast<unsigned int>(getTrialLimit()); });
        table.add<unsigned int>("max_iterations", "1:1:10000", [this](unsigned int v) { setMaxIterations(v); },
                       [this] { return static_cast<unsigned int>(getMaxIterations()); });
    }
}  // namespace twinmcs
