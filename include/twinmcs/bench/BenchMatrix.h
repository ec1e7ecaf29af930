// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/PlannerConfig.h>
#include <twinmcs/bench/RunRecord.h>
#include <twinmcs/model/Scenario.h>

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    /** How every run of a bench is made: `twinmcs bench`'s options besides the scenarios and the output. */
    struct BenchMatrixSettings
    {
        /** The planners' registry names, in order (at least one, no name twice). */
        std::vector<std::string> planners;
        /** Per planner, the parameters given as `--param KEY=VALUE`, in command-line order. */
        std::map<std::string, std::vector<std::pair<std::string, std::string>>> params;
        /** Seeds per planner and scenario (>= 1). */
        unsigned long seeds{10};
        /** The seeds are seedOffset + 1 .. seedOffset + seeds. */
        unsigned long seedOffset{0};
        /** The time limit of each run, s (finite, > 0). */
        double timeLimit{10.0};
        /** If > 0, each run also stops after this many planner iterations. */
        unsigned long iterations{0};
        /** The address-space limit of each run, MB (finite, >= 0; 0: none). */
        double memoryLimitMb{4096.0};
        /** A run still going after this many s is killed (finite; 0: 2 * time limit + 30 s; else >= the limit). */
        double killAfter{0.0};
    };

    /**
     * The run matrix of a bench: every planner on every scenario with every seed, in (scenario, planner, seed)
     * order, and how each run is made; with each planner as set up on each scenario (PlannerConfig, what
     * benchmark.log records).
     */
    class BenchMatrix
    {
    public:
        /**
         * @param scenarioFiles the scenario files as given (the children read them), one per scenario.
         * @param scenarios the scenarios loaded from them.
         * @param settings the planners, seeds and limits.
         * @throws ompl::Exception if the two lists differ in length or are empty, two scenarios share a name, a
         *         setting is out of its range (the value in the message), or a planner is unknown or refuses a
         *         parameter (makePlannerConfig()).
         */
        BenchMatrix(std::vector<std::string> scenarioFiles, std::vector<Scenario> scenarios,
                    BenchMatrixSettings settings);

        /** The scenario files, as given. */
        const std::vector<std::string> &scenarioFiles() const { return scenarioFiles_; }
        /** The scenarios, in the order given. */
        const std::vector<Scenario> &scenarios() const { return scenarios_; }
        /** The planners, seeds and limits. */
        const BenchMatrixSettings &settings() const { return settings_; }
        /** Each planner as set up on each scenario, scenario by scenario in the planners' order. */
        const std::vector<PlannerConfig> &plannerConfigs() const { return configs_; }

        /** Every run, in (scenario, planner, seed) order: scenarios x planners x seeds runs. */
        std::vector<RunSpec> specs() const;

        /** The most pairs of any scenario: the pair column groups of runs.csv. */
        std::size_t mostPairs() const;

        /** The kill deadline of every run, s: killAfter, or 2 * time limit + 30 s when that is 0. */
        double killDeadline() const;

        /**
         * The setup block of the benchmark log: the version, `command`, the scenarios of indices `which`, the
         * limits and what the run properties mean.
         */
        std::string setupText(const std::string &command, const std::vector<std::size_t> &which) const;

    private:
        std::vector<std::string> scenarioFiles_;
        std::vector<Scenario> scenarios_;
        BenchMatrixSettings settings_;
        std::vector<PlannerConfig> configs_;
    };
}  // namespace twinmcs
