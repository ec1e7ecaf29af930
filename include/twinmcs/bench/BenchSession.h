// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/BenchManifest.h>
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
     * atomically. It also keeps the folder resumable: bench.json (BenchManifest) says which part of which
     * matrix the folder holds, and journal.csv (runs.csv's columns) gets each run's row as soon as the run
     * ends, so that the finished runs of a bench that was killed outright are known.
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
         * The finished runs of the folder, for `--resume`: none if it holds no bench.json (and nothing else the
         * bench writes); else the runs of its journal.csv (a last row cut short is left out), checked against
         * `manifest`. Reads only.
         * @throws ompl::Exception saying what differs if the folder holds other bench files but no bench.json,
         *         or its bench.json is of another binary (BenchManifest::binaryDifference()), another matrix
         *         (matrixDifference()) or another shard; InputError if bench.json or journal.csv is malformed.
         */
        std::vector<RunRecord> finishedRuns(const BenchManifest &manifest) const;

        /**
         * Starts the folder's bench: writes bench.json and a journal.csv of `finished` (runs already made),
         * each atomically, creating the folder if needed.
         * @throws std::exception if a file cannot be written.
         */
        void begin(const BenchManifest &manifest, const std::vector<RunRecord> &finished) const;

        /**
         * Runs `specs` (runs of the matrix) as BenchRunner::run() does, with `options`' jobs, progress and stop
         * request; its directory, memory limit and kill deadline are the session's. Each finished run's row is
         * appended to journal.csv (and flushed) when it is recorded.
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

        /** The manifest's file name in the folder. */
        static const char *manifestFile() { return "bench.json"; }
        /** The journal's file name in the folder. */
        static const char *journalFile() { return "journal.csv"; }

    private:
        BenchMatrix matrix_;
        BenchOutputFolder folder_;
    };
}  // namespace twinmcs
