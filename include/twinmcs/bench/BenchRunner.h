// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/RunRecord.h>
#include <twinmcs/model/Scenario.h>

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace twinmcs
{
    class PlanValidator;

    /** How BenchRunner runs its child processes. */
    struct BenchRunnerOptions
    {
        /** The twinmcs executable the children run; empty (default): this process's own (/proc/self/exe). */
        std::string executable;
        /**
         * The output directory. Each run's standard output and error go to `directory/logs/<run id>.log` and
         * its plan file to `directory/plans/<run id>.json` (RunRecord::id()); both are kept, and the two
         * subdirectories are created if needed.
         */
        std::string directory;
        /** Most child processes at once (>= 1). */
        unsigned jobs{1};
        /**
         * A child still running this long after it started is killed (SIGKILL) and recorded as a timeout, s
         * (finite, >= 0); 0 (default): 2 * the run's time limit + 30 s.
         */
        double killAfter{0.0};
        /**
         * The address-space limit (RLIMIT_AS) of each child, MB (finite, >= 0); 0 (default): none. In a build
         * with AddressSanitizer, whose children cannot start under an address-space limit, it is their resident
         * memory limit instead (`hard_rss_limit_mb` appended to ASAN_OPTIONS).
         */
        double memoryLimitMb{0.0};
        /** Where the progress bar is drawn (usually std::cerr); null (default): nowhere. */
        std::ostream *progress{nullptr};
        /**
         * True if `progress` is a terminal: the bar is redrawn in place (a carriage return). Otherwise one line
         * is written every 5 % of the runs (and at the end).
         */
        bool progressIsTerminal{false};
        /**
         * Polled by run() between its waits for the children (every 20 ms at most, and at once when a signal
         * interrupts the wait): a non-zero result, the number of the signal that asks the bench to stop
         * (SignalInterruption::signal()), stops it. Empty (default): the bench is never stopped.
         */
        std::function<int()> stopRequested;
        /**
         * How long the children that a stop finds running get to end after SIGTERM before they are killed
         * (SIGKILL), s (finite, >= 0).
         */
        double stopGrace{3.0};
        /**
         * Called with each run's record as soon as the run is recorded, in the order the runs finish (e.g. to
         * journal it); empty (default): nothing is called. What it throws ends run() as a failure does.
         */
        std::function<void(const RunRecord &)> finished;
    };

    /**
     * Runs bench runs as child processes, `twinmcs plan SCENARIO --planner P --seed S --time-limit T --out
     * PLAN.json [--param K=V ...] [--iterations N]`, at most `jobs` at once (fork/exec and wait4), and reads
     * each outcome from the child's exit status and plan file (readPlanFile): status, planning_time, the
     * per-pair metrics and, for exact plans, the metrics keys first_exact_time and final_time (s, taken when
     * >= 0); exact and approximate plans are checked with the independent PlanValidator. A child
     * that exits 2 without a plan is an `error`; one that exits otherwise without a readable plan file, whose
     * exit status does not match its plan's status, whose plan belongs to another run, or that a signal ends,
     * is a `crash`; one that outlives the kill deadline is killed and recorded as a `timeout` with its wall
     * time as planning time. The child's peak resident memory comes from wait4().
     *
     * The progress bar shows runs done of total, failures (runs that did not succeed) and the expected time
     * left.
     *
     * Each child runs in a process group of its own (a terminal's Ctrl-C reaches the bench alone), and is
     * killed if the bench dies before reaping it. When BenchRunnerOptions::stopRequested answers a signal, the
     * bench starts no more runs, records the children that have already exited, and stops the others: SIGTERM
     * to their process groups, BenchRunnerOptions::stopGrace s, then SIGKILL, every one reaped. The runs it
     * stopped and those it never started are left out: it removes the stopped runs' log and plan files (and
     * the temporary file of a plan being written), so that DIR/logs and DIR/plans hold the finished runs only.
     */
    class BenchRunner
    {
    public:
        /**
         * @param scenarios the scenarios the specs name (by Scenario::name()); their validators are built here.
         * @param options how the children run.
         * @throws ompl::Exception if jobs is 0, killAfter, memoryLimitMb or stopGrace is negative or not finite,
         *         or two scenarios share a name; ModelError if a scenario's obstacles cannot be prepared for
         *         validation.
         */
        BenchRunner(const std::vector<Scenario> &scenarios, BenchRunnerOptions options);
        ~BenchRunner();
        BenchRunner(const BenchRunner &) = delete;
        BenchRunner &operator=(const BenchRunner &) = delete;

        /**
         * Runs every spec and returns their records in the order of `specs`, whatever the order in which the
         * runs finish. If a stop is requested (BenchRunnerOptions::stopRequested), it returns the records of the
         * runs that finished before, in the order of `specs`: fewer than `specs`, maybe none. If run() throws,
         * every child it started has been killed and reaped.
         * @throws ompl::Exception if a spec names an unknown scenario, two specs are the same run (scenario,
         *         planner and seed), a directory or log file cannot be created, or a child process cannot be
         *         forked.
         */
        std::vector<RunRecord> run(const std::vector<RunSpec> &specs) const;

    private:
        const PlanValidator &validatorOf(const std::string &scenario) const;

        BenchRunnerOptions options_;
        std::vector<std::unique_ptr<PlanValidator>> validators_;
    };
}  // namespace twinmcs
