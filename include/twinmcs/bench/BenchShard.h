// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/RunRecord.h>

#include <cstddef>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * Part K of N of a bench's run matrix (`twinmcs bench --shard K/N`). The N parts are disjoint, together
     * they are the whole matrix, and which run goes where depends on the matrix alone: the runs are dealt out by
     * expected cost, longest first (ties in matrix order), each to the part with the least expected cost so far
     * (ties to the lower K), and each part keeps its runs in matrix order. A run's expected cost is its time
     * limit for an anytime planner (PlannerInfo::optimizing: it uses the whole limit) and a quarter of it for
     * the others, which stop at their first solution.
     */
    class BenchShard
    {
    public:
        /** The whole matrix: part 1 of 1. */
        BenchShard() = default;

        /**
         * Part `index` of `count`.
         * @throws ompl::Exception unless 1 <= index <= count.
         */
        BenchShard(std::size_t index, std::size_t count);

        /**
         * "K/N", e.g. "2/4".
         * @throws ompl::Exception naming the text if it is not two whole numbers K/N with 1 <= K <= N.
         */
        static BenchShard parse(const std::string &text);

        /** K, from 1. */
        std::size_t index() const { return index_; }
        /** N. */
        std::size_t count() const { return count_; }
        /** "K/N". */
        std::string text() const;

        /** The expected cost of `spec`, s (its time limit, or a quarter of it for a planner that is not anytime). */
        static double expectedCost(const RunSpec &spec);

        /**
         * For each run of `matrix` (in its order), the part it belongs to, 1..count().
         * @throws ompl::Exception if a spec names a planner that is not registered.
         */
        std::vector<std::size_t> assign(const std::vector<RunSpec> &matrix) const;

        /** The runs of `matrix` in this part, in matrix order. @throws as assign(). */
        std::vector<RunSpec> select(const std::vector<RunSpec> &matrix) const;

    private:
        std::size_t index_{1};
        std::size_t count_{1};
    };
}  // namespace twinmcs
