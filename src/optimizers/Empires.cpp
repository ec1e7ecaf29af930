// SPDX-License-Identifier: BSD-3-Clause
#include "Empires.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace twinmcs::detail
{
    namespace
    {
        constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

        // The power of an empire (or imperialist) of cost c: exp(-a c / scale), scale = max |cost| over all
        // of them; 1 (equal powers) when the scale is 0.
        double power(double c, double a, double scale)
        {
            return scale > 0.0 ? std::exp(-a * c / scale) : 1.0;
        }
    }  // namespace

    Empires::Empires(std::size_t countries, std::size_t imperialists, double powerExponent)
      : powerExponent_(powerExponent)
      , founding_(imperialists)
      , owner_(countries, kNone)
      , bestColony_(countries)
      , weakestColony_(countries)
      , colonies_(countries)
      , colonyCost_(countries)
      , totalCost_(countries)
      , order_(countries)
    {
        imperialists_.reserve(imperialists);
    }

    void Empires::found(const std::vector<double> &cost, ompl::RNG &rng)
    {
        std::iota(order_.begin(), order_.end(), std::size_t{0});
        std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return cost[a] < cost[b]; });
        for (std::size_t e = 0; e < founding_; ++e)
        {
            imperialists_.push_back(order_[e]);
            owner_[order_[e]] = order_[e];
        }
        for (std::size_t i = 0; i < owner_.size(); ++i)
        {
            if (owner_[i] == kNone)
            {
                owner_[i] = imperialists_[drawByPower(cost, kNone, rng)];
            }
        }
    }

    void Empires::promoteBestColonies(std::vector<std::vector<double>> &points, std::vector<double> &cost)
    {
        for (const std::size_t imp : imperialists_)
        {
            bestColony_[imp] = kNone;
        }
        for (std::size_t i = 0; i < owner_.size(); ++i)
        {
            const std::size_t imp = owner_[i];
            if (imp != i && (bestColony_[imp] == kNone || cost[i] < cost[bestColony_[imp]]))
            {
                bestColony_[imp] = i;
            }
        }
        for (const std::size_t imp : imperialists_)
        {
            const std::size_t c = bestColony_[imp];
            if (c != kNone && cost[c] < cost[imp])
            {
                std::swap(points[c], points[imp]);
                std::swap(cost[c], cost[imp]);
            }
        }
    }

    void Empires::compete(const std::vector<double> &cost, double colonyCostWeight, ompl::RNG &rng)
    {
        // Step 5: total costs.
        for (const std::size_t imp : imperialists_)
        {
            weakestColony_[imp] = kNone;
            colonies_[imp] = 0;
            colonyCost_[imp] = 0.0;
        }
        for (std::size_t i = 0; i < owner_.size(); ++i)
        {
            const std::size_t imp = owner_[i];
            if (imp != i)
            {
                ++colonies_[imp];
                colonyCost_[imp] += cost[i];
                if (weakestColony_[imp] == kNone || cost[i] > cost[weakestColony_[imp]])
                {
                    weakestColony_[imp] = i;
                }
            }
        }
        std::size_t weakest = 0;
        for (std::size_t e = 0; e < imperialists_.size(); ++e)
        {
            const std::size_t imp = imperialists_[e];
            const double mean = colonies_[imp] > 0 ? colonyCost_[imp] / static_cast<double>(colonies_[imp]) : 0.0;
            totalCost_[imp] = cost[imp] + colonyCostWeight * mean;
            if (totalCost_[imp] > totalCost_[imperialists_[weakest]])
            {
                weakest = e;
            }
        }

        // Step 6: the weakest empire loses its weakest colony; empires without colonies are absorbed.
        if (imperialists_.size() < 2)
        {
            return;
        }
        const std::size_t loser = imperialists_[weakest];
        if (colonies_[loser] > 0)
        {
            const std::size_t winner = imperialists_[drawByPower(totalCost_, weakest, rng)];
            owner_[weakestColony_[loser]] = winner;
            --colonies_[loser];
            ++colonies_[winner];
        }
        for (std::size_t e = 0; e < imperialists_.size() && imperialists_.size() >= 2;)
        {
            const std::size_t imp = imperialists_[e];
            if (colonies_[imp] > 0)
            {
                ++e;
                continue;
            }
            const std::size_t winner = imperialists_[drawByPower(totalCost_, e, rng)];
            owner_[imp] = winner;
            ++colonies_[winner];
            imperialists_.erase(imperialists_.begin() + static_cast<std::ptrdiff_t>(e));
        }
    }

    // Equal chances if the powers do not sum to a positive finite number (infinite costs).
    std::size_t Empires::drawByPower(const std::vector<double> &cost, std::size_t skip, ompl::RNG &rng) const
    {
        double scale = 0.0;
        for (const std::size_t slot : imperialists_)
        {
            if (std::isfinite(cost[slot]))
            {
                scale = std::max(scale, std::abs(cost[slot]));
            }
        }
        double sum = 0.0;
        for (std::size_t e = 0; e < imperialists_.size(); ++e)
        {
            sum += e == skip ? 0.0 : power(cost[imperialists_[e]], powerExponent_, scale);
        }
        const bool weighted = std::isfinite(sum) && sum > 0.0;
        const std::size_t candidates = imperialists_.size() - (skip < imperialists_.size() ? 1 : 0);
        double target = rng.uniform01() * (weighted ? sum : static_cast<double>(candidates));
        std::size_t last = kNone;
        for (std::size_t e = 0; e < imperialists_.size(); ++e)
        {
            if (e == skip)
            {
                continue;
            }
            last = e;
            target -= weighted ? power(cost[imperialists_[e]], powerExponent_, scale) : 1.0;
            if (target < 0.0)
            {
                return e;
            }
        }
        return last;
    }
}  // namespace twinmcs::detail
