// SPDX-License-Identifier: BSD-3-Clause
// Hand-made run records and a scratch directory for the bench tests.
#pragma once

#include <twinmcs/bench/RunRecord.h>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace twinmcs
{
    /** A fresh, empty directory that is removed with everything in it at the end of the test. */
    class TempDir
    {
    public:
        explicit TempDir(const std::string &tag)
        {
            static int counter = 0;
            path_ = std::filesystem::temp_directory_path() /
                    ("twinmcs-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
            std::filesystem::remove_all(path_);
            std::filesystem::create_directories(path_);
        }
        ~TempDir()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        TempDir(const TempDir &) = delete;
        TempDir &operator=(const TempDir &) = delete;

        std::string path() const { return path_.string(); }
        std::string file(const std::string &name) const { return (path_ / name).string(); }

    private:
        std::filesystem::path path_;
    };

    /** Pair figures with performance by Eq. 16. */
    inline PairRunMetrics pairOf(const std::string &name, double path, std::size_t steps, std::size_t turns,
                                 double deviation)
    {
        return {name, path, steps, turns, deviation, 3.0 * steps + 2.0 * turns + path};
    }

    /** Where a hand-made run ran. */
    struct TestScenario
    {
        std::string name;
        std::size_t obstacles;
        bool dynamic;
    };

    /**
     * A run of `planner` with `seed` on `scenario`: exit status and validation as a real run would have them,
     * planning time `planning` s, wall time planning + 0.2 s, time limit 5 s.
     */
    inline RunRecord makeRecord(const TestScenario &scenario, const std::string &planner, std::uint64_t seed,
                                RunStatus status, std::vector<PairRunMetrics> pairs, double planning = 0.5)
    {
        RunSpec spec;
        spec.scenario = scenario.name;
        spec.scenarioFile = "scenarios/" + scenario.name + ".yaml";
        spec.obstacleCount = scenario.obstacles;
        spec.dynamic = scenario.dynamic;
        spec.planner = planner;
        spec.seed = seed;
        spec.timeLimit = 5.0;
        RunOutcome out;
        out.status = status;
        out.planningTime = planning;
        out.wallTime = planning + 0.2;
        out.exitCode = status == RunStatus::Exact ? 0 : status == RunStatus::Crash ? 1 : 3;
        out.memoryMb = 17.5;
        if (status == RunStatus::Exact || status == RunStatus::Approximate)
            out.validated = true;
        out.pairs = std::move(pairs);
        return RunRecord(std::move(spec), std::move(out));
    }

    /** `record` with the times of its first exact path and of its final path, s (an exact run's). */
    inline RunRecord withTimes(const RunRecord &record, double firstExact, double finalTime)
    {
        RunOutcome out = record.outcome();
        out.firstExactTime = firstExact;
        out.finalTime = finalTime;
        return RunRecord(record.spec(), std::move(out));
    }
}  // namespace twinmcs
