// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/optimizers/ImperialistFireflySearch.h>

#include "Empires.h"
#include "FireflyMove.h"
#include "OptimizerSupport.h"

#include <twinmcs/optimizers/OptimizerParameters.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace twinmcs
{
    namespace
    {
        constexpr const char *kName = "ImperialistFireflySearch";
    }  // namespace

    ImperialistFireflySearch::ImperialistFireflySearch() = default;

    const char *ImperialistFireflySearch::name() const
    {
        return "ICFA";
    }

    void ImperialistFireflySearch::setCountryCount(std::size_t count)
    {
        detail::requireParameter(count >= 2, kName, "countryCount", "at least 2", static_cast<double>(count));
        countryCount_ = count;
    }

    void ImperialistFireflySearch::setImperialistCount(std::size_t count)
    {
        detail::requireParameter(count >= 1, kName, "imperialistCount", "at least 1", static_cast<double>(count));
        imperialistCount_ = count;
    }

    void ImperialistFireflySearch::setMaxIterations(std::size_t iterations)
    {
        detail::requireParameter(iterations >= 1, kName, "maxIterations", "at least 1",
                                 static_cast<double>(iterations));
        maxIterations_ = iterations;
    }

    void ImperialistFireflySearch::setBeta0(double beta0)
    {
        detail::requireParameter(beta0 >= 0.0 && beta0 <= 1.0, kName, "beta0", "in [0, 1]", beta0);
        beta0_ = beta0;
    }

    void ImperialistFireflySearch::setBetaMin(double betaMin)
    {
        detail::requireParameter(betaMin >= 0.0 && betaMin <= 1.0, kName, "betaMin", "in [0, 1]", betaMin);
        betaMin_ = betaMin;
    }

    void ImperialistFireflySearch::setGamma(double gamma)
    {
        detail::requireParameter(std::isfinite(gamma) && gamma >= 0.0, kName, "gamma", "finite and >= 0", gamma);
        gamma_ = gamma;
    }

    void ImperialistFireflySearch::setRandomization(double scale)
    {
        detail::requireParameter(std::isfinite(scale) && scale >= 0.0, kName, "randomization", "finite and >= 0",
                                 scale);
        randomization_ = scale;
    }

    void ImperialistFireflySearch::setRevolutionProbability(double p)
    {
        detail::requireParameter(p >= 0.0 && p <= 1.0, kName, "revolutionProbability", "in [0, 1]", p);
        revolutionProbability_ = p;
    }

    void ImperialistFireflySearch::setRevolutionScale(double scale)
    {
        detail::requireParameter(std::isfinite(scale) && scale > 0.0, kName, "revolutionScale", "finite and > 0",
                                 scale);
        revolutionScale_ = scale;
    }

    void ImperialistFireflySearch::setRevolutionFraction(double fraction)
    {
        detail::requireParameter(fraction > 0.0 && fraction <= 1.0, kName, "revolutionFraction", "in (0, 1]",
                                 fraction);
        revolutionFraction_ = fraction;
    }

    void ImperialistFireflySearch::setColonyCostWeight(double xi)
    {
        detail::requireParameter(xi >= 0.0 && xi <= 1.0, kName, "colonyCostWeight", "in [0, 1]", xi);
        colonyCostWeight_ = xi;
    }

    void ImperialistFireflySearch::setPowerExponent(double a)
    {
        detail::requireParameter(std::isfinite(a) && a > 0.0, kName, "powerExponent", "finite and > 0", a);
        powerExponent_ = a;
    }

    StepResult ImperialistFireflySearch::minimize(const StepProblem &problem, ompl::RNG &rng,
                                                  const ompl::base::PlannerTerminationCondition &ptc) const
    {
        const std::size_t dim = detail::checkProblem(problem, kName);
        const std::size_t n = countryCount_;

        StepResult result;
        detail::Evaluator evaluator(problem, ptc, result);
        // The countries are pop.nests with their costs in pop.fitness.
        detail::Population pop(n, dim);
        detail::BestSoFar best(dim);
        detail::Empires empires(n, std::min(imperialistCount_, n - 1), powerExponent_);
        std::vector<double> trial(dim);
        detail::FireflyMove fireflies(problem, {beta0_, betaMin_, gamma_, randomization_,
                                                randomWalk_ == RandomWalk::Position, revolutionProbability_,
                                                revolutionScale_, revolutionFraction_});

        const bool initialized = pop.initialize(problem, rng, evaluator);
        best.offer(pop.nests[pop.best], pop.fitness[pop.best]);
        if (initialized)
        {
            empires.found(pop.fitness, rng);
        }
        bool stopped = !initialized;
        for (std::size_t iteration = 0; !stopped && detail::continueIterating(problem, iteration, maxIterations_);
             ++iteration)
        {
            // 1-3. Firefly move of every colony toward its imperialist, revolution, clip, evaluate.
            for (std::size_t i = 0; i < n && !stopped; ++i)
            {
                const std::size_t imp = empires.imperialistOf(i);
                if (imp == i)
                {
                    continue;
                }
                fireflies.move(pop.nests[i], pop.nests[imp], rng, trial);
                double value = 0.0;
                stopped = !evaluator.evaluate(trial, value);
                if (!stopped)
                {
                    std::swap(pop.nests[i], trial);
                    pop.fitness[i] = value;
                    best.offer(pop.nests[i], value);
                }
            }
            if (stopped)
            {
                break;
            }
            // 4-6. Colonies better than their imperialist take its place; imperialistic competition.
            empires.promoteBestColonies(pop.nests, pop.fitness);
            empires.compete(pop.fitness, colonyCostWeight_, rng);
            ++result.iterations;
        }

        best.report(result);
        return result;
    }

    void ImperialistFireflySearch::declareParameters(OptimizerParameters &table)
    {
        table.add<unsigned int>("population", "2:1:1000", [this](unsigned int v) { setCountryCount(v); },
                       [this] { return static_cast<unsigned int>(getCountryCount()); });
        table.add<unsigned int>("imperialists", "1:1:100", [this](unsigned int v) { setImperialistCount(v); },
                       [this] { return static_cast<unsigned int>(getImperialistCount()); });
        table.add<unsigned int>("max_iterations", "1:1:10000", [this](unsigned int v) { setMaxIterations(v); },
                       [this] { return static_cast<unsigned int>(getMaxIterations()); });
        table.add<double>("beta0", "0.:0.05:1.", [this](double v) { setBeta0(v); },
                       [this] { return static_cast<double>(getBeta0()); });
        table.add<double>("beta_min", "0.:0.05:1.", [this](double v) { setBetaMin(v); },
                       [this] { return static_cast<double>(getBetaMin()); });
        table.add<double>("gamma", "0.:0.1:100.", [this](double v) { setGamma(v); },
                       [this] { return static_cast<double>(getGamma()); });
        table.add<double>("randomization", "0.:0.05:10.", [this](double v) { setRandomization(v); },
                       [this] { return static_cast<double>(getRandomization()); });
        table.addChoice<RandomWalk>("random_walk", {{"position", RandomWalk::Position}, {"fixed", RandomWalk::Fixed}},
                                    [this](RandomWalk w) { setRandomWalk(w); }, [this] { return getRandomWalk(); });
        table.add<double>("revolution_probability", "0.:0.01:1.", [this](double v) { setRevolutionProbability(v); },
                       [this] { return static_cast<double>(getRevolutionProbability()); });
        table.add<double>("revolution_scale", "0.01:0.01:10.", [this](double v) { setRevolutionScale(v); },
                       [this] { return static_cast<double>(getRevolutionScale()); });
        table.add<double>("revolution_fraction", "0.05:0.05:1.", [this](double v) { setRevolutionFraction(v); },
                       [this] { return static_cast<double>(getRevolutionFraction()); });
        table.add<double>("colony_cost_weight", "0.:0.05:1.", [this](double v) { setColonyCostWeight(v); },
                       [this] { return static_cast<double>(getColonyCostWeight()); });
        table.add<double>("power_exponent", "0.1:0.1:100.", [this](double v) { setPowerExponent(v); },
                       [this] { return static_cast<double>(getPowerExponent()); });
    }
}  // namespace twinmcs
