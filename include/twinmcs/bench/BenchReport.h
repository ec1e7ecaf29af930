// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/RunRecord.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    /** What report.md says about the bench besides its runs. */
    struct BenchReportContext
    {
        /** The command line that ran the bench (shown verbatim; may be empty). */
        std::string command;
        /** The machine's host name (may be empty). */
        std::string host;
        /** When the bench started, local time (may be empty). */
        std::string startTime;
        /** Parallel runs (--jobs). */
        unsigned jobs{1};
        /** The version of twinmcs that ran the bench (twinmcs::version()); may be empty. */
        std::string version;
        /** The version of OMPL it ran on, e.g. "1.5.2"; may be empty. */
        std::string omplVersion;
        /**
         * The signal that interrupted the bench before all its runs finished (e.g. SIGINT), or 0 if it ran them
         * all. When not 0, the report says at its top that the bench was interrupted, by which signal, and how
         * many of plannedRuns runs finished (the records).
         */
        int interruptedBy{0};
        /** The runs the bench was to make (scenarios x planners x seeds); read when interruptedBy is not 0. */
        std::size_t plannedRuns{0};
        /** The figure files written next to the report (file name, caption), in order. */
        std::vector<std::pair<std::string, std::string>> figures;
    };

    /**
     * report.md: the summary of a bench in Markdown.
     *
     * - At the top, for an interrupted bench (BenchReportContext::interruptedBy), that it is incomplete: the
     *   signal, and how many of the planned runs finished; everything below covers those runs only.
     * - When and where it ran, with the twinmcs and OMPL versions, and its command.
     * - Per scenario (in the records' order) and planner: the outcomes, the success rate (exact plans that
     *   PlanValidator accepted, RunRecord::succeeded()), planning time over all runs (s), the time to the
     *   first exact plan (RunOutcome::firstExactTime, s) over the successful runs that report it, and per pair
     *   path traveled, turns, steps, deviation and overall performance (Eq. 16) over the successful runs, each
     *   as "mean ± sample standard deviation" (a single value is shown alone, "–" when there is none). Rows
     *   after a planner's first, one per further pair, leave the run-level cells empty.
     * - Per planner, the worst overrun of the time limit: the largest planning_time - time_limit and
     *   wall_time - time_limit over its runs, and how many runs the bench killed.
     * - The paper's Table 1 (turns) and Table 2 (steps) layout: rows MCS (twin-mcs), ICFA (icfa), CS (cs),
     *   SDA (sda), ABCO (abco), then any other planner of the bench; columns static robot pair 1 and 2 and
     *   dynamic robot pair 1 and 2; each cell our mean of that pair's figure over the successful runs on the
     *   static (no moving obstacle) or dynamic scenarios, next to the paper's published value. A cell says
     *   "not run" when the planner has no run in that environment, "no success" when none succeeded.
     * - The figures of the context, as image links.
     */
    class BenchReport
    {
    public:
        /** The report of `records` (possibly none). */
        BenchReport(std::vector<RunRecord> records, BenchReportContext context);

        /** The whole report text. */
        std::string markdown() const;

    private:
        std::string scenarioSection() const;
        std::string overrunSection() const;
        std::string paperTable(bool turns) const;

        std::vector<RunRecord> records_;
        BenchReportContext context_;
    };
}  // namespace twinmcs
