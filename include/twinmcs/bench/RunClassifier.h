// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/RunRecord.h>
#include <twinmcs/model/Plan.h>

#include <optional>
#include <string>

namespace twinmcs
{
    class PlanValidator;

    /** What the bench saw of one ended child process `twinmcs plan`: the facts a run's outcome is decided from. */
    struct ChildExit
    {
        /** Wall-clock time from starting the child to reaping it, s (finite, >= 0). */
        double wallTime{0.0};
        /** True if the bench killed the child at its deadline. */
        bool killed{false};
        /** The child's exit status; empty if a signal ended it. */
        std::optional<int> exitCode;
        /** The signal that ended the child, if any. */
        std::optional<int> signal;
        /** The child's peak resident memory, MB, if known. */
        std::optional<double> memoryMb;
        /** The child's log file (its standard output and error). */
        std::string logFile;
        /** The last non-empty line of that log (shortened), quoted in messages; empty if none. */
        std::string lastLogLine;
        /** The child's plan file if it exists, else empty. */
        std::string planFile;
        /** The plan read from planFile; empty if there is none or it could not be read. */
        std::optional<Plan> plan;
        /** Why planFile could not be read (readPlanFile's message); empty if it was read or does not exist. */
        std::string planError;
    };

    /**
     * Decides a bench run's outcome from what its child process left (BenchRunner's rules, without any process):
     * a killed child is a `timeout` with its wall time as planning time; one that a signal ended is a `crash`;
     * one without a readable plan is an `error` if it exited 2, else a `crash`; a plan of another run (scenario,
     * planner or seed), or an exit status that does not match the plan's status (0 exact, 3 approximate or
     * timeout, 4 invalid start or goal, 1 error), is a `crash`; otherwise the plan's status, planning_time and
     * message, and for exact and approximate plans the pairs' metrics (computed from the waypoints where the
     * plan lacks them), fitness_evaluations, for exact plans first_exact_time and final_time (when >= 0), and
     * the verdict of the independent PlanValidator (its first violation appended to the message).
     */
    class RunClassifier
    {
    public:
        /** Classifies runs on `validator`'s scenario; the validator must outlive the classifier. */
        explicit RunClassifier(const PlanValidator &validator);

        /**
         * The outcome of run `spec` whose child ended as `child` says.
         * @throws nothing of its own: a plan the validator cannot check is an outcome that says so.
         */
        RunOutcome classify(const RunSpec &spec, const ChildExit &child) const;

    private:
        const PlanValidator &validator_;
    };
}  // namespace twinmcs
