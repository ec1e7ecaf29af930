// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/PlannerConfig.h>
#include <twinmcs/bench/RunRecord.h>

#include <map>
#include <string>
#include <vector>

namespace twinmcs
{
    /** What the header of an experiment in OMPL's benchmark log says about the machine and the bench. */
    struct BenchmarkLogHeader
    {
        /** OMPL's version, e.g. "1.5.2" (one word): the log's "OMPL version" line, which Planner Arena reads. */
        std::string omplVersion;
        /**
         * The version of twinmcs that ran the bench (twinmcs::version(), one word), written as the experiment
         * property `twinmcs_version TEXT` (a column of ompl_benchmark_statistics' experiments table); empty: not
         * written.
         */
        std::string twinmcsVersion;
        /** The machine's host name (one word). */
        std::string host;
        /** The CPU description (OMPL's machine::getCPUInfo(), i.e. lscpu's output); may be empty. */
        std::string cpuInfo;
        /** When the bench started, local time "YYYY-MM-DD HH:MM:SS". */
        std::string startTime;
        /** The first seed; run k of a planner uses seed firstSeed + k - 1. */
        unsigned long firstSeed{1};
        /** The time limit of every run, s (finite, > 0). */
        double timeLimit{10.0};
        /** The memory limit of every run, MB (finite, >= 0; 0: none). */
        double memoryLimitMb{4096.0};
        /** Runs of each planner on each scenario (the number of seeds, >= 1). */
        unsigned long runCount{1};
        /** Free text for the experiment's setup block: the command, the scenarios, what the columns mean. */
        std::string setup;
        /**
         * The signal that interrupted the bench before all its runs finished (e.g. SIGINT), or 0 (default) if it
         * ran them all. When not 0, every experiment says so: the property `interrupted_by TEXT` (the signal's
         * name, signalName()) and a first line of the setup block starting "INCOMPLETE:".
         */
        int interruptedBy{0};

        /**
         * A header for this machine, now: OMPL's version (from OMPL_MAJOR/MINOR/PATCH_VERSION, as Debian's
         * build leaves OMPL_VERSION empty), twinmcs::version(), OMPL's machine::getHostname() and
         * machine::getCPUInfo(), and the current local time; the other fields keep their defaults.
         */
        static BenchmarkLogHeader forThisMachine();
    };

    /**
     * Writes bench runs in the log format of OMPL 1.5's Benchmark::saveResultsToStream(), which
     * ompl_benchmark_statistics loads into a database for Planner Arena.
     *
     * An experiment holds one planner block per (scenario, planner) of its records, in the records' order,
     * named "geometric_<planner>" (with "@<scenario>" appended when the experiment holds several scenarios),
     * with the planner's parameters (PlannerConfig) as its common properties and one line per run with these
     * properties, sorted by name as OMPL sorts them (a cell is empty where the run has no value):
     * `time REAL` (planning_time, s), `memory REAL` (the child's peak resident memory, MB), `status ENUM`
     * (OMPL's PlannerStatus: error is ABORT, crash is CRASH), `solved BOOLEAN` (exact plan),
     * `approximate solution BOOLEAN` (runs with a plan), `solution length REAL` (sum over the pairs of
     * path_length, px), `correct solution BOOLEAN` (accepted by PlanValidator), `seed INTEGER`,
     * `wall time REAL` (s), `time to first exact REAL` and `final time REAL` (the plan's first_exact_time and
     * final_time, s, for exact plans that report them), per pair k (1-based, the scenario's order)
     * `pair k path length REAL`, `pair k steps INTEGER`, `pair k turns INTEGER`, `pair k deviation REAL`,
     * `pair k performance REAL`, and, for planners that count them, `fitness evaluations INTEGER`. No progress
     * properties are written.
     */
    class BenchmarkLogWriter
    {
    public:
        /**
         * @throws ompl::Exception if the OMPL version or host name is empty or not one word, the twinmcs version
         *         is not one word (when given), the time limit is not finite and positive, the memory limit is
         *         negative or not finite, runCount is 0, or the setup or CPU text has a line that starts with
         *         "|>>>" (the end marker of OMPL's text blocks).
         */
        BenchmarkLogWriter(BenchmarkLogHeader header, std::vector<PlannerConfig> configs);

        /**
         * One experiment named `name` with every record.
         * @param name the experiment's name (the scenario's, in `twinmcs bench`).
         * @param records the runs, of any planners and seeds.
         * @param properties experiment properties, "name TYPE" -> value (OMPL's Benchmark::addExperimentParameter
         *        layout; name one word of [A-Za-z0-9_], TYPE an SQL type such as INTEGER, REAL, BOOLEAN, TEXT),
         *        written after `twinmcs_version TEXT` (when the header has a twinmcs version) and
         *        `interrupted_by TEXT` (when the header says the bench was interrupted), in key order.
         * @throws ompl::Exception if `name` is empty or not one word, there are no records, a property key is
         *         malformed or is one of those the header gives, or a record's (scenario, planner) has no
         *         PlannerConfig.
         */
        std::string experiment(const std::string &name, const std::vector<RunRecord> &records,
                               const std::map<std::string, std::string> &properties = {}) const;

        /** The header every experiment starts with (text blocks ending with a newline). */
        const BenchmarkLogHeader &header() const { return header_; }

    private:
        const PlannerConfig &configOf(const std::string &scenario, const std::string &planner) const;

        BenchmarkLogHeader header_;
        std::vector<PlannerConfig> configs_;
    };
}  // namespace twinmcs
