// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/RunRecord.h>

#include <cstddef>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * runs.csv: one row per run, in the order of the records, under a header row. Columns: scenario,
     * scenario_file, obstacles, dynamic (yes/no), planner, seed, status (RunStatus spelling), validated (yes/no
     * for exact and approximate plans, empty otherwise), planning_time, wall_time and time_limit (s),
     * exit_code (empty if a signal ended the child), signal, killed (yes/no), memory_mb, fitness_evaluations,
     * first_exact_time and final_time (s from the start of the child's planning call to its first exact path
     * and to its final one, for exact plans that report them), then for each pair k = 1..K (K the most pairs
     * of any record, or the constructor's minimum if larger) pairk_name, pairk_path_length (px), pairk_steps,
     * pairk_turns, pairk_deviation (px) and pairk_performance (Eq. 16), and last message and log. Cells without
     * a value are empty; numbers are written so that they read back exactly; text cells are quoted as RFC 4180
     * says when they hold a comma, a quote or a line break. Lines end with "\n". Readers should find columns by
     * name: new columns are added among the run-level ones. A table of no records is the header row alone.
     */
    class RunTable
    {
    public:
        /**
         * The table of `records`, with at least `pairColumnGroups` per-pair column groups (e.g. the most pairs of
         * the bench's scenarios, so that a bench whose runs have no plan, or no run at all, keeps its columns).
         */
        explicit RunTable(std::vector<RunRecord> records, std::size_t pairColumnGroups = 0);

        /** The most pairs of any record, or the given minimum if larger (the number of per-pair column groups). */
        std::size_t pairColumnGroups() const { return pairGroups_; }

        /** The header row's column names. */
        std::vector<std::string> columns() const;

        /** The whole CSV text. */
        std::string csv() const;

    private:
        std::vector<RunRecord> records_;
        std::size_t pairGroups_{0};
    };
}  // namespace twinmcs
