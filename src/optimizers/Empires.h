// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/util/RandomNumbers.h>

#include <cstddef>
#include <vector>

// Internal to the optimizers component; not installed.
namespace twinmcs::detail
{
    /**
     * The empires of one ICFA search (ImperialistFireflySearch.h, steps 4-6): which country slot belongs to
     * which imperialist, and the imperialistic competition between them. Countries are slots 0..n-1 of a
     * population whose costs the caller keeps; slots never move, only their roles do: a country's
     * imperialist is a slot (itself for an imperialist). Buffers are allocated once, in the constructor.
     */
    class Empires
    {
    public:
        /**
         * Room for `countries` countries and `imperialists` empires, none founded yet.
         * @param powerExponent the a of the power exp(-a c / max|c|) by which colonies and absorbed empires are
         *        dealt out (> 0).
         */
        Empires(std::size_t countries, std::size_t imperialists, double powerExponent);

        /**
         * Founds the empires: the `imperialists` countries of lowest cost (ties in slot order) become the
         * imperialists, and every other country becomes a colony of one drawn by power.
         */
        void found(const std::vector<double> &cost, ompl::RNG &rng);

        /** The slot of the imperialist of the country in `slot` (`slot` itself for an imperialist). */
        std::size_t imperialistOf(std::size_t slot) const { return owner_[slot]; }

        /** The number of empires left. */
        std::size_t count() const { return imperialists_.size(); }

        /**
         * Step 4: in every empire whose best colony is strictly cheaper than its imperialist, the two swap
         * their points and costs (the slots keep their roles).
         */
        void promoteBestColonies(std::vector<std::vector<double>> &points, std::vector<double> &cost);

        /**
         * Steps 5 and 6: the total cost of every empire (imperialist cost + colonyCostWeight * mean colony
         * cost); with two empires or more, the weakest empire's weakest colony goes to another empire drawn by
         * power of the total costs, then every empire left without colonies is absorbed the same way.
         */
        void compete(const std::vector<double> &cost, double colonyCostWeight, ompl::RNG &rng);

    private:
        /** The position (index into imperialists_) of an empire other than `skip`, drawn by power of `cost`. */
        std::size_t drawByPower(const std::vector<double> &cost, std::size_t skip, ompl::RNG &rng) const;

        double powerExponent_;
        std::size_t founding_;
        /** Per country slot: the slot of its imperialist. */
        std::vector<std::size_t> owner_;
        /** The imperialists' slots, in founding order. */
        std::vector<std::size_t> imperialists_;
        /** Per imperialist slot: its best and weakest colony, colony count, colony cost sum and total cost. */
        std::vector<std::size_t> bestColony_;
        std::vector<std::size_t> weakestColony_;
        std::vector<std::size_t> colonies_;
        std::vector<double> colonyCost_;
        std::vector<double> totalCost_;
        /** Founding order of the slots by cost. */
        std::vector<std::size_t> order_;
    };
}  // namespace twinmcs::detail
