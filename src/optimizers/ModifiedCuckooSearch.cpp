// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/optimizers/ModifiedCuckooSearch.h>

#include "OptimizerSupport.h"

#include <twinmcs/optimizers/OptimizerParameters.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace twinmcs
{
    namespace
    {
        constexpr const char *kName = "ModifiedCuckooSearch";

        // The squared ELR-normalised length of an offset: sum over variables of (offset_k / radius_k)^2,
        // where radius_k = scale * width_k; variables of zero width are ignored.
        double normalizedSquaredLength(const std::vector<double> &offset, const std::vector<double> &width,
                                       double scale)
        {
            double sum = 0.0;
            for (std::size_t k = 0; k < offset.size(); ++k)
            {
                const double radius = scale * width[k];
                if (radius > 0.0)
                {
                    const double t = offset[k] / radius;
                    sum += t * t;
                }
            }
            return sum;
        }

        // Draws an egg offset with `draw` until it lies within the ELR (at most 1 + maxRedraws draws), then
        // scales a last offset that is still outside onto the ELR boundary.
        template <typename Draw>
        void drawWithinRadius(std::vector<double> &offset, const std::vector<double> &width, double scale,
                              std::size_t maxRedraws, Draw &&draw)
        {
            double length2 = 0.0;
            for (std::size_t attempt = 0; attempt <= maxRedraws; ++attempt)
            {
                draw(offset);
                length2 = normalizedSquaredLength(offset, width, scale);
                if (length2 <= 1.0)
                {
                    return;
                }
            }
            const double shrink = 1.0 / std::sqrt(length2);
            for (double &o : offset)
            {
                o *= shrink;
            }
        }
    }  // namespace

    ModifiedCuckooSearch::ModifiedCuckooSearch() = default;

    const char *ModifiedCuckooSearch::name() const
    {
        return "MCS";
    }

    double ModifiedCuckooSearch::nextAlpha(double alpha, std::size_t n, AlphaUpdate update, double alphaMax)
    {
        const double exponent = (update == AlphaUpdate::Increasing ? 1.0 : -1.0) / static_cast<double>(n);
        return std::min(alphaMax, alpha * std::exp(exponent));
    }

    double ModifiedCuckooSearch::nextSwitching(double p, double rand, std::size_t n, double clamp)
    {
        return std::min(clamp, p + rand * p / static_cast<double>(n));
    }

    double ModifiedCuckooSearch::eggLayingRadius(double coefficient, std::size_t eggs, std::size_t totalEggs,
                                                 double width)
    {
        return coefficient * static_cast<double>(eggs) / static_cast<double>(totalEggs) * width;
    }

    void ModifiedCuckooSearch::setNestCount(std::size_t count)
    {
        if (count < 3)
        {
            throw ompl::Exception(kName, "nestCount must be at least 3, given " + std::to_string(count));
        }
        nestCount_ = count;
    }

    void ModifiedCuckooSearch::setMaxIterations(std::size_t iterations)
    {
        if (iterations < 1)
        {
            throw ompl::Exception(kName, "maxIterations must be at least 1, given " + std::to_string(iterations));
        }
        maxIterations_ = iterations;
    }

    void ModifiedCuckooSearch::setInitialSwitchingProbability(double p)
    {
        detail::requireParameter(p > 0.0 && p <= 1.0, kName, "initialSwitchingProbability", "in (0, 1]", p);
        initialSwitching_ = p;
    }

    void ModifiedCuckooSearch::setSwitchingClamp(double clamp)
    {
        detail::requireParameter(clamp > 0.0 && clamp <= 1.0, kName, "switchingClamp", "in (0, 1]", clamp);
        switchingClamp_ = clamp;
    }

    void ModifiedCuckooSearch::setMaxStepSize(double alphaMax)
    {
        detail::requireParameter(std::isfinite(alphaMax) && alphaMax > 0.0, kName, "maxStepSize", "finite and > 0", alphaMax);
        maxStep_ = alphaMax;
    }

    void ModifiedCuckooSearch::setInitialStepFraction(double fraction)
    {
        detail::requireParameter(fraction > 0.0 && fraction <= 1.0, kName, "initialStepFraction", "in (0, 1]", fraction);
        initialStepFraction_ = fraction;
    }

    void ModifiedCuckooSearch::setLevyExponent(double beta)
    {
        detail::requireParameter(beta > 0.0 && beta < 2.0, kName, "levyExponent", "in (0, 2)", beta);
        levy_ = LevyFlight(beta);
    }

    void ModifiedCuckooSearch::setEggLayingCoefficient(double coefficient)
    {
        detail::requireParameter(std::isfinite(coefficient) && coefficient > 0.0, kName, "eggLayingCoefficient", "finite and > 0", coefficient);
        eggLayingCoefficient_ = coefficient;
    }

    void ModifiedCuckooSearch::setEggRange(std::size_t minEggs, std::size_t maxEggs)
    {
        if (minEggs < 1 || maxEggs < minEggs)
        {
            throw ompl::Exception(kName, "the egg range needs 1 <= minEggs <= maxEggs, given minEggs = " +
                                             std::to_string(minEggs) + ", maxEggs = " + std::to_string(maxEggs));
        }
        minEggs_ = minEggs;
        maxEggs_ = maxEggs;
    }

    StepResult ModifiedCuckooSearch::minimize(const StepProblem &problem, ompl::RNG &rng,
                                              const ompl::base::PlannerTerminationCondition &ptc) const
    {
        const std::size_t dim = detail::checkProblem(problem, kName);
        const std::vector<double> &lower = problem.lower;
        const std::vector<double> &upper = problem.upper;
        const std::size_t n = nestCount_;

        StepResult result;
        detail::Evaluator evaluator(problem, ptc, result);
        detail::Population pop(n, dim);
        std::vector<double> width(dim);
        for (std::size_t k = 0; k < dim; ++k)
        {
            width[k] = upper[k] - lower[k];
        }
        std::vector<std::size_t> eggCount(n);
        std::vector<double> radiusScale(n);
        std::vector<double> offset(dim);

        double switching = std::min(initialSwitching_, switchingClamp_);
        double alpha = getInitialStepSize();
        const int minEggs = static_cast<int>(minEggs_);
        const int maxEggs = static_cast<int>(maxEggs_);

        if (pop.initialize(problem, rng, evaluator))
        {
            for (std::size_t iteration = 0; detail::continueIterating(problem, iteration, maxIterations_); ++iteration)
            {
                // 1. Egg-laying radii (Eq. 1): ELR_i,k = radiusScale[i] * width[k].
                std::size_t totalEggs = 0;
                for (std::size_t i = 0; i < n; ++i)
                {
                    eggCount[i] = static_cast<std::size_t>(rng.uniformInt(minEggs, maxEggs));
                    totalEggs += eggCount[i];
                }
                for (std::size_t i = 0; i < n; ++i)
                {
                    radiusScale[i] = eggLayingRadius(eggLayingCoefficient_, eggCount[i], totalEggs, 1.0);
                }

                // Egg i is its nest moved by `offset`, clipped to the box.
                const auto layEgg = [&](std::size_t i) {
                    const std::vector<double> &x = pop.nests[i];
                    std::vector<double> &egg = pop.eggs[i];
                    for (std::size_t k = 0; k < dim; ++k)
                    {
                        egg[k] = detail::clip(x[k] + offset[k], lower[k], upper[k], x[k]);
                    }
                };

                // 2. Global walk (Eq. 2): C + alpha * Levy(beta), within the ELR.
                const auto levyOffset = [&](std::vector<double> &o) {
                    for (double &component : o)
                    {
                        component = alpha * levy_.sample(rng);
                    }
                };
                for (std::size_t i = 0; i < n; ++i)
                {
                    drawWithinRadius(offset, width, radiusScale[i], maxRedraws_, levyOffset);
                    layEgg(i);
                }
                if (!pop.replaceWhereNotWorse(evaluator))
                {
                    break;
                }

                // 3. Local walk (Eq. 5): C + s * r * (C_j - C_m) where H(p_s - eps) = 1, within the ELR.
                const double scale = localWalkScale_ == LocalWalkScale::Relative ? alpha / maxStep_ : alpha;
                const int last = static_cast<int>(n) - 1;
                for (std::size_t i = 0; i < n; ++i)
                {
                    const auto localOffset = [&](std::vector<double> &o) {
                        // j and m: two distinct nests other than i.
                        auto j = static_cast<std::size_t>(rng.uniformInt(0, last - 1));
                        j += j >= i ? 1 : 0;
                        auto m = static_cast<std::size_t>(rng.uniformInt(0, last - 2));
                        const std::size_t low = std::min(i, j);
                        const std::size_t high = std::max(i, j);
                        m += m >= low ? 1 : 0;
                        m += m >= high ? 1 : 0;
                        const std::vector<double> &a = pop.nests[j];
                        const std::vector<double> &b = pop.nests[m];
                        const double r = rng.uniform01();
                        for (std::size_t k = 0; k < o.size(); ++k)
                        {
                            o[k] = rng.uniform01() < switching ? scale * r * (a[k] - b[k]) : 0.0;
                        }
                    };
                    drawWithinRadius(offset, width, radiusScale[i], maxRedraws_, localOffset);
                    layEgg(i);
                }
                if (!pop.replaceWhereNotWorse(evaluator))
                {
                    break;
                }

                // 4. The best was updated by each replacement; 5. the modifications (Eq. 10-11).
                ++result.iterations;
                const double rand = rng.uniform01();
                if (switchingUpdate_ == SwitchingUpdate::Paper)
                {
                    switching = nextSwitching(switching, rand, maxIterations_, switchingClamp_);
                }
                alpha = nextAlpha(alpha, maxIterations_, alphaUpdate_, maxStep_);
            }
        }

        pop.report(result);
        return result;
    }

    void ModifiedCuckooSearch::setMaxRedraws(std::size_t redraws)
    {
        if (redraws > 1000)
            throw ompl::Exception(kName, "max_redraws must be at most 1000, got " + std::to_string(redraws));
        maxRedraws_ = redraws;
    }

    void ModifiedCuckooSearch::declareParameters(OptimizerParameters &table)
    {
        table.add<unsigned int>("nests", "3:1:1000", [this](unsigned int v) { setNestCount(v); },
                       [this] { return static_cast<unsigned int>(getNestCount()); });
        table.add<unsigned int>("max_iterations", "1:1:10000", [this](unsigned int v) { setMaxIterations(v); },
                       [this] { return static_cast<unsigned int>(getMaxIterations()); });
        table.add<double>("switching_probability", "0.01:0.01:1.", [this](double v) { setInitialSwitchingProbability(v); },
                       [this] { return static_cast<double>(getInitialSwitchingProbability()); });
        table.add<double>("switching_clamp", "0.01:0.01:1.", [this](double v) { setSwitchingClamp(v); },
                       [this] { return static_cast<double>(getSwitchingClamp()); });
        table.add<double>("alpha", "0.01:0.01:1.", [this](double v) { setInitialStepFraction(v); },
                       [this] { return static_cast<double>(getInitialStepFraction()); });
        table.add<double>("beta", "0.1:0.1:1.9", [this](double v) { setLevyExponent(v); },
                       [this] { return static_cast<double>(getLevyExponent()); });
        table.add<double>("elr_coefficient", "0.1:0.1:100.", [this](double v) { setEggLayingCoefficient(v); },
                       [this] { return static_cast<double>(getEggLayingCoefficient()); });
        table.add<unsigned int>("min_eggs", "1:1:100", [this](unsigned int v) { setEggRange(v, getMaxEggs()); },
                       [this] { return static_cast<unsigned int>(getMinEggs()); });
        table.add<unsigned int>("max_eggs", "1:1:100", [this](unsigned int v) { setEggRange(getMinEggs(), v); },
                       [this] { return static_cast<unsigned int>(getMaxEggs()); });
        table.add<unsigned int>("max_redraws", "0:1:1000", [this](unsigned int v) { setMaxRedraws(v); },
                       [this] { return static_cast<unsigned int>(getMaxRedraws()); });
        table.addChoice<AlphaUpdate>("alpha_update",
                                     {{"increasing", AlphaUpdate::Increasing}, {"decreasing", AlphaUpdate::Decreasing}},
                                     [this](AlphaUpdate u) { setAlphaUpdate(u); }, [this] { return getAlphaUpdate(); });
        table.addChoice<SwitchingUpdate>("switching_update",
                                         {{"paper", SwitchingUpdate::Paper}, {"fixed", SwitchingUpdate::Fixed}},
                                         [this](SwitchingUpdate u) { setSwitchingUpdate(u); },
                                         [this] { return getSwitchingUpdate(); });
        table.addChoice<LocalWalkScale>("local_walk_scale",
                                        {{"relative", LocalWalkScale::Relative}, {"literal", LocalWalkScale::Literal}},
                                        [this](LocalWalkScale s) { setLocalWalkScale(s); },
                                        [this] { return getLocalWalkScale(); });
    }
}  // namespace twinmcs
