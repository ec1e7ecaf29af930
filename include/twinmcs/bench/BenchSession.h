// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/BenchMatrix.h>
#include <twinmcs/bench/BenchOutputFolder.h>
#include <twinmcs/bench/BenchRunner.h>
#include <twinmcs/bench/BenchmarkLogWriter.h>
#include <twinmcs/bench/RunRecord.h>

#include <cstddef>
#include <string>
#include <vector>

namespace twinmcs
{
    /** What the files of a bench say besides its runs. */
    struct BenchSessionContext
    {
        /** The command line of the bench, as report.md and the benchmark logs show it. */
        std::string command;
        /** Parallel runs (--jobs). */
        unsigned jobs{1};
        /**
         * The header of the benchmark logs: machine, versions, start time, and interruptedBy (the signal that
         * stopped the bench before every run finished, or 0). Its limits and run count are the matrix's.
         */
        BenchmarkLogHeader header;
        /** The runs the bench was to make (read when it was interrupted). */
        std::size_t plannedRuns{0};
    };

    /**
     * One bench: its run matrix and its output folder. It runs runs of the matrix as child processes
     * (BenchRunner, with the matrix's memory limit and kill deadline, logs and plans under the folder) and
     * writes the bench's files for a set of records: the figures, runs.csv, benchmark.log (all scenarios, one
     * experiment), experiments/SCENARIO.log (one experiment per scenario with runs) and, last, report.md, each
     * atomically.
     */
    class BenchSession
    {
    public:
        /** A bench of `matrix` writing into `directory` (BenchOutputFolder). */
        BenchSession(BenchMatrix matrix, std::string directory);

        /** The run matrix. */
        const BenchMatrix &matrix() const { return matrix_; }
        /** The output folder. */
        const BenchOutputFolder &folder() const { return folder_; }

        /**
         * Runs `specs` (runs of the matrix) as BenchRunner::run() does, with `options`' jobs, progress and stop
         * request; its directory, memory limit and kill deadline are the session's.
         * @throws ompl::Exception as BenchRunner.
         */
        std::vector<RunRecord> run(const std::vector<RunSpec> &specs, BenchRunnerOptions options) const;

        /**
         * Creates the folder if needed and writes the bench's files for `records` (in matrix order). A bench
         * stopped before any run ended writes no benchmark log (OMPL's format has no experiment without runs).
         * @return the number of figures written.
         * @throws ompl::Exception or std::exception if a file cannot be written.
         */
        std::size_t write(const std::vector<RunRecord> &records, const BenchSessionContext &context) const;

    private:
        BenchMatrix matrix_;
        BenchOutputFolder folder_;
    };
}  // namespace twinmcs
