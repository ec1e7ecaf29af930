// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/optimizers/ImperialistFireflySearch.h>

#include "OptimizerSupport.h"

#include <twinmcs/optimizers/OptimizerParameters.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

namespace twinmcs
{
    namespace
    {
        constexpr const char *kName = "ImperialistFireflySearch";
        constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

        // The power of an empire (or imperialist) of cost c: exp(-a c / scale), scale = max |cost| over all
        // of them; 1 (equal powers) when the scale is 0.
        double power(double c, double a, double scale)
        {
            return scale > 0.0 ? std::exp(-a * c / scale) : 1.0;
        }

        // Draws the position e of one of the empires (imperialist slots), e != skip, with probability
        // proportional to its power; cost is indexed by slot. Equal chances if the powers do not sum to a
        // positive finite number (infinite costs).
        std::size_t drawByPower(const std::vector<std::size_t> &empires, const std::vector<double> &cost,
                                std::size_t skip, double a, ompl::RNG &rng)
        {
            double scale = 0.0;
            for (const std::size_t slot : empires)
            {
                if (std::isfinite(cost[slot]))
                {
                    scale = std::max(scale, std::abs(cost[slot]));
                }
            }
            double sum = 0.0;
            for (std::size_t e = 0; e < empires.size(); ++e)
            {
                sum += e == skip ? 0.0 : power(cost[empires[e]], a, scale);
            }
            const bool weighted = std::isfinite(sum) && sum > 0.0;
            const std::size_t candidates = empires.size() - (skip < empires.size() ? 1 : 0);
            double target = rng.uniform01() * (weighted ? sum : static_cast<double>(candidates));
            std::size_t last = kNone;
            for (std::size_t e = 0; e < empires.size(); ++e)
            {
                if (e == skip)
                {
                    continue;
                }
                last = e;
                target -= weighted ? power(cost[empires[e]], a, scale) : 1.0;
                if (target < 0.0)
                {
                    return e;
                }
            }
            return last;
        }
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
        const std::vector<double> &lower = problem.lower;
        const std::vector<double> &upper = problem.upper;
        const std::size_t n = countryCount_;
        const std::size_t imperialists = std::min(imperialistCount_, n - 1);

        StepResult result;
        detail::Evaluator evaluator(problem, ptc, result);
        // The countries are pop.nests with their costs in pop.fitness; slots stay fixed, and a country's
        // role is owner[slot]: the slot of its imperialist (itself for an imperialist).
        detail::Population pop(n, dim);
        detail::BestSoFar best(dim);
        std::vector<double> width(dim);
        std::vector<double> trial(dim);
        std::vector<std::size_t> freeVars;
        freeVars.reserve(dim);
        std::vector<std::size_t> pick(dim);
        std::vector<std::size_t> order(n);
        std::vector<std::size_t> owner(n, kNone);
        std::vector<std::size_t> empires;
        empires.reserve(imperialists);
        // Per imperialist slot: best and weakest colony, colony count and cost sum, total cost.
        std::vector<std::size_t> bestColony(n);
        std::vector<std::size_t> weakestColony(n);
        std::vector<std::size_t> colonies(n);
        std::vector<double> colonyCost(n);
        std::vector<double> totalCost(n);

        for (std::size_t k = 0; k < dim; ++k)
        {
            width[k] = upper[k] - lower[k];
        }
        detail::freeVariables(problem, freeVars);
        const std::size_t revolved =
            std::min(freeVars.size(),
                     static_cast<std::size_t>(std::ceil(revolutionFraction_ * static_cast<double>(freeVars.size()))));
        const double attraction = beta0_ - betaMin_;

        const bool initialized = pop.initialize(problem, rng, evaluator);
        best.offer(pop.nests[pop.best], pop.fitness[pop.best]);
        if (initialized)
        {
            // The best countries are the imperialists; the others are dealt out by power.
            std::iota(order.begin(), order.end(), std::size_t{0});
            std::stable_sort(order.begin(), order.end(),
                             [&](std::size_t a, std::size_t b) { return pop.fitness[a] < pop.fitness[b]; });
            for (std::size_t e = 0; e < imperialists; ++e)
            {
                empires.push_back(order[e]);
                owner[order[e]] = order[e];
            }
            for (std::size_t i = 0; i < n; ++i)
            {
                if (owner[i] == kNone)
                {
                    owner[i] = empires[drawByPower(empires, pop.fitness, kNone, powerExponent_, rng)];
                }
            }
        }

        bool stopped = !initialized;
        for (std::size_t iteration = 0; !stopped && detail::continueIterating(problem, iteration, maxIterations_);
             ++iteration)
        {
            // 1-3. Firefly move of every colony toward its imperialist, revolution, clip, evaluate.
            for (std::size_t i = 0; i < n && !stopped; ++i)
            {
                const std::size_t imp = owner[i];
                if (imp == i)
                {
                    continue;
                }
                const std::vector<double> &x = pop.nests[i];
                const std::vector<double> &y = pop.nests[imp];
                double r2 = 0.0;
                for (const std::size_t k : freeVars)
                {
                    const double d = (x[k] - y[k]) / width[k];
                    r2 += d * d;
                }
                const double b = attraction * std::exp(-gamma_ * r2) + betaMin_;
                trial = x;
                for (const std::size_t k : freeVars)
                {
                    const double u = (x[k] - lower[k]) / width[k];
                    const double v = (y[k] - lower[k]) / width[k];
                    const double walk = randomWalk_ == RandomWalk::Position ? std::abs(u - v) : 1.0;
                    const double moved = u * (1.0 - b) + v * b + randomization_ * (rng.uniform01() - 0.5) * walk;
                    trial[k] = lower[k] + moved * width[k];
                }
                if (rng.uniform01() < revolutionProbability_)
                {
                    // ceil(fraction * D) distinct free variables, by a partial Fisher-Yates shuffle.
                    std::copy(freeVars.begin(), freeVars.end(), pick.begin());
                    const int lastPick = static_cast<int>(freeVars.size()) - 1;
                    for (std::size_t t = 0; t < revolved; ++t)
                    {
                        const int drawn = rng.uniformInt(static_cast<int>(t), lastPick);
                        std::swap(pick[t], pick[static_cast<std::size_t>(drawn)]);
                        const std::size_t k = pick[t];
                        trial[k] += revolutionScale_ * width[k] * rng.gaussian01();
                    }
                }
                for (const std::size_t k : freeVars)
                {
                    trial[k] = detail::clip(trial[k], lower[k], upper[k], x[k]);
                }
                double value = 0.0;
                if (!evaluator.evaluate(trial, value))
                {
                    stopped = true;
                    break;
                }
                std::swap(pop.nests[i], trial);
                pop.fitness[i] = value;
                best.offer(pop.nests[i], value);
            }
            if (stopped)
            {
                break;
            }

            // 4. A colony better than its imperialist (the best such colony of the empire) swaps with it.
            for (const std::size_t imp : empires)
            {
                bestColony[imp] = kNone;
            }
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::size_t imp = owner[i];
                if (imp != i && (bestColony[imp] == kNone || pop.fitness[i] < pop.fitness[bestColony[imp]]))
                {
                    bestColony[imp] = i;
                }
            }
            for (const std::size_t imp : empires)
            {
                const std::size_t c = bestColony[imp];
                if (c != kNone && pop.fitness[c] < pop.fitness[imp])
                {
                    std::swap(pop.nests[c], pop.nests[imp]);
                    std::swap(pop.fitness[c], pop.fitness[imp]);
                }
            }

            // 5. Total costs: imperialist + xi * mean colony cost.
            for (const std::size_t imp : empires)
            {
                weakestColony[imp] = kNone;
                colonies[imp] = 0;
                colonyCost[imp] = 0.0;
            }
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::size_t imp = owner[i];
                if (imp != i)
                {
                    ++colonies[imp];
                    colonyCost[imp] += pop.fitness[i];
                    if (weakestColony[imp] == kNone || pop.fitness[i] > pop.fitness[weakestColony[imp]])
                    {
                        weakestColony[imp] = i;
                    }
                }
            }
            std::size_t weakest = 0;
            for (std::size_t e = 0; e < empires.size(); ++e)
            {
                const std::size_t imp = empires[e];
                const double mean = colonies[imp] > 0 ? colonyCost[imp] / static_cast<double>(colonies[imp]) : 0.0;
                totalCost[imp] = pop.fitness[imp] + colonyCostWeight_ * mean;
                if (totalCost[imp] > totalCost[empires[weakest]])
                {
                    weakest = e;
                }
            }

            // 6. Imperialistic competition: the weakest colony of the weakest empire goes to an empire drawn
            // by power; an empire left without colonies is absorbed the same way.
            if (empires.size() >= 2)
            {
                const std::size_t loser = empires[weakest];
                if (colonies[loser] > 0)
                {
                    const std::size_t winner = empires[drawByPower(empires, totalCost, weakest, powerExponent_, rng)];
                    owner[weakestColony[loser]] = winner;
                    --colonies[loser];
                    ++colonies[winner];
                }
                for (std::size_t e = 0; e < empires.size() && empires.size() >= 2;)
                {
                    const std::size_t imp = empires[e];
                    if (colonies[imp] > 0)
                    {
                        ++e;
                        continue;
                    }
                    const std::size_t winner = empires[drawByPower(empires, totalCost, e, powerExponent_, rng)];
                    owner[imp] = winner;
                    ++colonies[winner];
                    empires.erase(empires.begin() + static_cast<std::ptrdiff_t>(e));
                }
            }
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
