// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    /**
     * The outcome of one bench run: a plan status (FORMATS.md section 2) or `crash`, for a child process that
     * died, exited 1 without a readable plan file, or wrote a plan file that does not belong to the run.
     */
    enum class RunStatus
    {
        Exact,
        Approximate,
        Timeout,
        InvalidStart,
        InvalidGoal,
        Error,
        Crash
    };

    /** The spelling of a run status in runs.csv: the plan file's ("exact", "invalid_start", ...) or "crash". */
    const char *toString(RunStatus status);

    /** The run status of a plan status. */
    RunStatus runStatusOf(PlanStatus status);

    /** One pair's figures of a run, from the plan file's metrics (FORMATS.md section 2, ALGORITHMS.md). */
    struct PairRunMetrics
    {
        /** The pair's name in the scenario. */
        std::string name;
        /** Mean of the two robot centres' travelled distances, px. */
        double pathLength{0.0};
        /** Number of waypoint segments. */
        std::size_t steps{0};
        /** Turns of the stick centre's direction of travel by more than 5 degrees. */
        std::size_t turns{0};
        /** Travelled length of the stick centre minus the straight start-goal distance, px (may be negative). */
        double deviation{0.0};
        /** The paper's Eq. 16: 3 * steps + 2 * turns + pathLength. */
        double performance{0.0};
    };

    /** What one bench run is: a scenario, a planner and a seed, and how the child process is asked to plan. */
    struct RunSpec
    {
        /** The scenario's name (FORMATS.md section 1 `name`). */
        std::string scenario;
        /** The scenario file as given on the command line (the child reads it). */
        std::string scenarioFile;
        /** Number of obstacles of the scenario. */
        std::size_t obstacleCount{0};
        /** True if at least one obstacle of the scenario moves (Scenario::hasMovingObstacles()). */
        bool dynamic{false};
        /** The planner's registry name, e.g. "twin-mcs". */
        std::string planner;
        /** The seed given to `twinmcs plan --seed`, >= 1. */
        std::uint64_t seed{1};
        /** The time limit given to `twinmcs plan --time-limit`, s (finite, > 0). */
        double timeLimit{10.0};
        /** Planner parameters given as `--param KEY=VALUE`, in order. */
        std::vector<std::pair<std::string, std::string>> params;
        /** If > 0, given as `--iterations N`. */
        unsigned long iterations{0};
    };

    /** What happened in one run. */
    struct RunOutcome
    {
        /** How the run ended. */
        RunStatus status{RunStatus::Crash};
        /** planning_time of the plan file, s; the wall time for a run without a plan file. */
        double planningTime{0.0};
        /** Wall-clock time from starting the child process to reaping it, s. */
        double wallTime{0.0};
        /** True if the child ran past the bench's kill deadline and was killed (recorded as a timeout). */
        bool killed{false};
        /** The child's exit status; empty if it was ended by a signal. */
        std::optional<int> exitCode;
        /** The signal that ended the child, if any. */
        std::optional<int> signal;
        /** The child's peak resident memory, MB (2^20 bytes), if known. */
        std::optional<double> memoryMb;
        /** For exact and approximate plans: whether PlanValidator accepted the plan; empty otherwise. */
        std::optional<bool> validated;
        /** Fitness evaluations of the whole run, for planners that count them, if the plan reported them. */
        std::optional<std::uint64_t> fitnessEvaluations;
        /**
         * For exact plans that report it: time from the start of the child's planning call to its first exact
         * path, s (the plan's metrics key `first_exact_time`, finite and >= 0); empty otherwise.
         */
        std::optional<double> firstExactTime;
        /**
         * For exact plans that report it: time from the start of the child's planning call to its final path,
         * after any anytime improvement or simplification, s (the plan's metrics key `final_time`, finite and
         * >= 0); empty otherwise.
         */
        std::optional<double> finalTime;
        /** Per pair of the plan, in the scenario's pair order; empty without a plan. */
        std::vector<PairRunMetrics> pairs;
        /** Why, for anything but an exact plan (the plan's message, or what the bench saw). */
        std::string message;
        /** The child's standard error, kept under DIR/logs/ (empty if none). */
        std::string logFile;
        /** The child's plan file, kept under DIR/plans/ (empty if none). */
        std::string planFile;
    };

    /** One run of a bench: its spec and its outcome, checked together. */
    class RunRecord
    {
    public:
        /**
         * @throws ompl::Exception if the scenario name is not a valid name, the planner name is empty, the
         *         seed is 0, the time limit is not finite and positive, a time (the first exact and the final
         *         time included, when present) or the memory is negative or not finite, a pair's figures are
         *         not finite or its path length is negative, a validation result is given for a status without
         *         a plan (neither exact nor approximate), or a first exact or final time is given for a run that
         *         is not exact.
         */
        RunRecord(RunSpec spec, RunOutcome outcome);

        /** What was run. */
        const RunSpec &spec() const { return spec_; }
        /** What happened. */
        const RunOutcome &outcome() const { return outcome_; }

        /** True for an exact plan that the validator did not refuse: what the report counts as a success. */
        bool succeeded() const;

        /** "<scenario>__<planner>__seed<N>": the run's name in DIR/logs/ and DIR/plans/. */
        std::string id() const;

    private:
        RunSpec spec_;
        RunOutcome outcome_;
    };

    /** "<scenario>__<planner>__seed<N>", the name of the run in DIR/logs/ and DIR/plans/. */
    std::string runId(const RunSpec &spec);
}  // namespace twinmcs
