// SPDX-License-Identifier: BSD-3-Clause
#include "FireflyMove.h"

#include "OptimizerSupport.h"

#include <algorithm>
#include <cmath>

namespace twinmcs::detail
{
    FireflyMove::FireflyMove(const StepProblem &problem, const FireflyMoveSettings &settings)
      : settings_(settings)
      , lower_(problem.lower)
      , upper_(problem.upper)
      , width_(problem.lower.size())
      , pick_(problem.lower.size())
    {
        for (std::size_t k = 0; k < width_.size(); ++k)
        {
            width_[k] = problem.upper[k] - problem.lower[k];
        }
        freeVars_.reserve(width_.size());
        freeVariables(problem, freeVars_);
        const double revolved = std::ceil(settings.revolutionFraction * static_cast<double>(freeVars_.size()));
        revolved_ = std::min(freeVars_.size(), static_cast<std::size_t>(revolved));
    }

    void FireflyMove::move(const std::vector<double> &x, const std::vector<double> &y, ompl::RNG &rng,
                           std::vector<double> &trial)
    {
        const FireflyMoveSettings &s = settings_;
        double r2 = 0.0;
        for (const std::size_t k : freeVars_)
        {
            const double d = (x[k] - y[k]) / width_[k];
            r2 += d * d;
        }
        const double b = (s.beta0 - s.betaMin) * std::exp(-s.gamma * r2) + s.betaMin;
        trial = x;
        for (const std::size_t k : freeVars_)
        {
            const double u = (x[k] - lower_[k]) / width_[k];
            const double v = (y[k] - lower_[k]) / width_[k];
            const double walk = s.positionWalk ? std::abs(u - v) : 1.0;
            const double moved = u * (1.0 - b) + v * b + s.randomization * (rng.uniform01() - 0.5) * walk;
            trial[k] = lower_[k] + moved * width_[k];
        }
        if (rng.uniform01() < s.revolutionProbability)
        {
            // ceil(fraction * D) distinct free variables, by a partial Fisher-Yates shuffle.
            std::copy(freeVars_.begin(), freeVars_.end(), pick_.begin());
            const int lastPick = static_cast<int>(freeVars_.size()) - 1;
            for (std::size_t t = 0; t < revolved_; ++t)
            {
                const int drawn = rng.uniformInt(static_cast<int>(t), lastPick);
                std::swap(pick_[t], pick_[static_cast<std::size_t>(drawn)]);
                const std::size_t k = pick_[t];
                trial[k] += s.revolutionScale * width_[k] * rng.gaussian01();
            }
        }
        for (const std::size_t k : freeVars_)
        {
            trial[k] = clip(trial[k], lower_[k], upper_[k], x[k]);
        }
    }
}  // namespace twinmcs::detail
