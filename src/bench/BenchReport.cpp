// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchReport.h>

#include <twinmcs/bench/BenchStatistics.h>
#include <twinmcs/bench/SignalInterruption.h>

#include "TextFormat.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <set>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        /** A method of the paper's Tables 1 and 2, with its published values. */
        struct PaperMethod
        {
            const char *label;
            const char *planner;
            // Static pair 1, static pair 2, dynamic pair 1, dynamic pair 2.
            std::array<int, 4> turns;
            std::array<int, 4> steps;
        };

        // Sahu, Das & Kabat, Table 1 (turns) and Table 2 (steps); the paper's "Proposed" row is MCS.
        const std::array<PaperMethod, 5> kPaperMethods{{{"MCS", "twin-mcs", {7, 11, 9, 12}, {17, 30, 21, 29}},
                                                        {"ICFA", "icfa", {9, 13, 13, 17}, {20, 24, 24, 31}},
                                                        {"CS", "cs", {12, 16, 15, 20}, {22, 25, 27, 35}},
                                                        {"SDA", "sda", {14, 19, 19, 23}, {25, 30, 31, 39}},
                                                        {"ABCO", "abco", {16, 22, 20, 25}, {29, 34, 39, 41}}}};

        const std::array<BenchMetric, 5> kScenarioMetrics{BenchMetric::PathLength, BenchMetric::Turns,
                                                          BenchMetric::Steps, BenchMetric::Deviation,
                                                          BenchMetric::Performance};

        const std::array<RunStatus, 7> kStatuses{RunStatus::Exact,        RunStatus::Approximate, RunStatus::Timeout,
                                                 RunStatus::InvalidStart, RunStatus::InvalidGoal, RunStatus::Error,
                                                 RunStatus::Crash};

        struct ScenarioSummary
        {
            std::string name;
            std::size_t obstacles{0};
            bool dynamic{false};
            std::vector<std::string> pairNames;
        };

        std::vector<ScenarioSummary> scenariosOf(const std::vector<RunRecord> &records)
        {
            std::vector<ScenarioSummary> scenarios;
            for (const RunRecord &record : records)
            {
                auto it = std::find_if(scenarios.begin(), scenarios.end(),
                                       [&](const ScenarioSummary &s) { return s.name == record.spec().scenario; });
                if (it == scenarios.end())
                {
                    scenarios.push_back({record.spec().scenario, record.spec().obstacleCount, record.spec().dynamic, {}});
                    it = scenarios.end() - 1;
                }
                const std::vector<PairRunMetrics> &pairs = record.outcome().pairs;
                if (pairs.size() > it->pairNames.size())
                {
                    it->pairNames.clear();
                    for (const PairRunMetrics &pair : pairs)
                        it->pairNames.push_back(pair.name);
                }
            }
            return scenarios;
        }

        std::vector<std::string> plannersOf(const std::vector<RunRecord> &records)
        {
            std::vector<std::string> planners;
            for (const RunRecord &record : records)
                if (std::find(planners.begin(), planners.end(), record.spec().planner) == planners.end())
                    planners.push_back(record.spec().planner);
            return planners;
        }

        std::vector<const RunRecord *> select(const std::vector<RunRecord> &records,
                                              const std::function<bool(const RunRecord &)> &keep)
        {
            std::vector<const RunRecord *> selected;
            for (const RunRecord &record : records)
                if (keep(record))
                    selected.push_back(&record);
            return selected;
        }

        std::string statText(const SampleStatistics &s, int digits)
        {
            if (s.count == 0)
                return "–";
            if (s.count == 1)
                return formatFixed(s.mean, digits);
            return formatFixed(s.mean, digits) + " ± " + formatFixed(s.stddev, digits);
        }

        std::string signedSeconds(double value)
        {
            return (value >= 0.0 ? "+" : "") + formatFixed(value, 3);
        }

        std::string outcomesText(const std::vector<const RunRecord *> &runs)
        {
            std::string text;
            for (const RunStatus status : kStatuses)
            {
                const auto n = std::count_if(runs.begin(), runs.end(),
                                             [&](const RunRecord *r) { return r->outcome().status == status; });
                if (n > 0)
                    text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + toString(status);
            }
            const auto refused = std::count_if(runs.begin(), runs.end(), [](const RunRecord *r) {
                return r->outcome().validated && !*r->outcome().validated;
            });
            if (refused > 0)
                text += " (" + std::to_string(refused) + " refused by the validator)";
            return text;
        }

        int digitsOf(BenchMetric metric)
        {
            return metric == BenchMetric::Turns || metric == BenchMetric::Steps ? 2 : 1;
        }
    }  // namespace

    BenchReport::BenchReport(std::vector<RunRecord> records, BenchReportContext context)
      : records_(std::move(records)), context_(std::move(context))
    {
    }

    std::string BenchReport::markdown() const
    {
        std::ostringstream out;
        const std::vector<ScenarioSummary> scenarios = scenariosOf(records_);
        const std::vector<std::string> planners = plannersOf(records_);
        std::set<std::uint64_t> seeds;
        std::set<double> limits;
        for (const RunRecord &record : records_)
        {
            seeds.insert(record.spec().seed);
            limits.insert(record.spec().timeLimit);
        }
        std::string limitText;
        for (const double limit : limits)
            limitText += (limitText.empty() ? "" : ", ") + formatShortest(limit);

        out << "# twinmcs bench report\n\n";
        if (context_.interruptedBy != 0)
        {
            const std::size_t planned = std::max(context_.plannedRuns, records_.size());
            out << "**Incomplete: this bench was interrupted by " << signalName(context_.interruptedBy) << ".** "
                << records_.size() << " of " << planned
                << " runs finished; the report, runs.csv and benchmark.log hold those only. The "
                << planned - records_.size()
                << " other run(s) were stopped while running or never started, and none of their logs or plans "
                   "is kept.\n\n";
        }
        if (!context_.startTime.empty() || !context_.host.empty())
            out << "Started " << context_.startTime << (context_.host.empty() ? "" : " on `" + context_.host + "`")
                << ". ";
        if (!context_.version.empty())
            out << "twinmcs " << context_.version
                << (context_.omplVersion.empty() ? "" : ", OMPL " + context_.omplVersion) << ". ";
        out << records_.size() << " runs: " << scenarios.size() << " scenario(s) × " << planners.size()
            << " planner(s) × " << seeds.size() << " seed(s), time limit " << (limitText.empty() ? "–" : limitText)
            << " s, " << context_.jobs << " parallel job(s).\n\n";
        if (!context_.command.empty())
            out << "Command: `" << context_.command << "`\n\n";
        out << "A run succeeds when its plan is exact and the independent validator (`twinmcs validate`'s "
               "PlanValidator) accepts it. Planning time is over all runs; the time to the first exact plan (the "
               "plan file's first_exact_time, from the start of planning, before any improvement of the path) is "
               "over the successful runs, and so are, per pair, path traveled, turns, steps, deviation and overall "
               "performance (the paper's Eq. 16: 3 steps + 2 turns + path). Values are mean ± sample standard "
               "deviation (n - 1); a single value is shown alone, – means no value. runs.csv has every run, "
               "benchmark.log the same runs for ompl_benchmark_statistics and Planner Arena.\n\n";

        out << scenarioSection() << overrunSection() << paperTable(true) << paperTable(false);

        out << "## Figures\n\n";
        if (context_.figures.empty())
            out << "No figures: no scenario was run.\n\n";
        for (const auto &[file, caption] : context_.figures)
            out << "![" << caption << "](" << file << ")\n\n";
        return out.str();
    }

    std::string BenchReport::scenarioSection() const
    {
        std::ostringstream out;
        out << "## Results per scenario\n\n";
        if (records_.empty())
            out << "No runs.\n\n";
        for (const ScenarioSummary &scenario : scenariosOf(records_))
        {
            out << "### " << scenario.name << ": " << scenario.obstacles << " obstacles, "
                << (scenario.dynamic ? "dynamic" : "static");
            if (!scenario.pairNames.empty())
                out << ", " << scenario.pairNames.size() << " pair(s)";
            out << "\n\n";
            out << "| planner | runs | success | planning time (s) | first exact plan (s) | pair";
            for (const BenchMetric metric : kScenarioMetrics)
                out << " | " << metricLabel(metric);
            out << " |\n|---|---|---|---|---|---";
            for (std::size_t i = 0; i < kScenarioMetrics.size(); ++i)
                out << "|---";
            out << "|\n";
            for (const std::string &planner : plannersOf(records_))
            {
                const std::vector<const RunRecord *> runs = select(records_, [&](const RunRecord &r) {
                    return r.spec().scenario == scenario.name && r.spec().planner == planner;
                });
                if (runs.empty())
                    continue;
                std::vector<double> times, firstExactTimes;
                for (const RunRecord *run : runs)
                {
                    times.push_back(run->outcome().planningTime);
                    if (run->succeeded() && run->outcome().firstExactTime)
                        firstExactTimes.push_back(*run->outcome().firstExactTime);
                }
                const auto successes = std::count_if(runs.begin(), runs.end(),
                                                     [](const RunRecord *r) { return r->succeeded(); });
                const std::string success =
                    std::to_string(successes) + "/" + std::to_string(runs.size()) + " (" +
                    formatFixed(100.0 * static_cast<double>(successes) / static_cast<double>(runs.size()), 0) + " %)";
                const std::size_t rows = std::max<std::size_t>(1, scenario.pairNames.size());
                for (std::size_t k = 0; k < rows; ++k)
                {
                    if (k == 0)
                        out << "| " << planner << " | " << outcomesText(runs) << " | " << success << " | "
                            << statText(SampleStatistics::of(times), 3) << " | "
                            << statText(SampleStatistics::of(firstExactTimes), 3);
                    else
                        out << "| | | | | ";
                    out << " | " << (k < scenario.pairNames.size() ? scenario.pairNames[k] : "–");
                    for (const BenchMetric metric : kScenarioMetrics)
                        out << " | " << statText(SampleStatistics::of(successfulValues(runs, metric, k)),
                                                 digitsOf(metric));
                    out << " |\n";
                }
            }
            out << "\n";
        }
        return out.str();
    }

    std::string BenchReport::overrunSection() const
    {
        std::ostringstream out;
        out << "## Time-limit overruns\n\n"
               "The worst overrun of the time limit per planner over all its runs (negative: every run finished "
               "within the limit). Planning time is the plan file's planning_time; wall time is the whole child "
               "process, start-up and scenario loading included. Killed runs ran past the bench's deadline and are "
               "counted as timeouts.\n\n";
        out << "| planner | worst planning time - limit (s) | worst wall time - limit (s) | worst run | killed runs |\n"
               "|---|---|---|---|---|\n";
        for (const std::string &planner : plannersOf(records_))
        {
            const std::vector<const RunRecord *> runs =
                select(records_, [&](const RunRecord &r) { return r.spec().planner == planner; });
            const RunRecord *worstWall = runs.front();
            double planning = runs.front()->outcome().planningTime - runs.front()->spec().timeLimit;
            std::size_t killed = 0;
            for (const RunRecord *run : runs)
            {
                planning = std::max(planning, run->outcome().planningTime - run->spec().timeLimit);
                if (run->outcome().wallTime - run->spec().timeLimit >
                    worstWall->outcome().wallTime - worstWall->spec().timeLimit)
                    worstWall = run;
                killed += run->outcome().killed ? 1 : 0;
            }
            out << "| " << planner << " | " << signedSeconds(planning) << " | "
                << signedSeconds(worstWall->outcome().wallTime - worstWall->spec().timeLimit) << " | "
                << worstWall->id() << " | " << killed << " |\n";
        }
        out << "\n";
        return out.str();
    }

    std::string BenchReport::paperTable(bool turns) const
    {
        const BenchMetric metric = turns ? BenchMetric::Turns : BenchMetric::Steps;
        std::ostringstream out;
        out << (turns ? "## Table 1: Number of turns required for the robot pairs to reach the target\n\n"
                      : "## Table 2: Number of steps required for the robot pairs to reach the target\n\n");
        std::string staticNames, dynamicNames;
        for (const ScenarioSummary &s : scenariosOf(records_))
        {
            std::string &names = s.dynamic ? dynamicNames : staticNames;
            names += (names.empty() ? "" : ", ") + s.name;
        }
        out << "The paper's layout (Sahu, Das & Kabat, Table " << (turns ? 1 : 2)
            << "; its \"Proposed\" row is MCS). Each cell: our mean " << (turns ? "turns" : "steps")
            << " of that robot pair over the successful runs, then the paper's value. Static scenarios: "
            << (staticNames.empty() ? "none" : staticNames)
            << "; dynamic scenarios (with moving obstacles): " << (dynamicNames.empty() ? "none" : dynamicNames)
            << ".\n\n";
        out << "| Algorithm | Static: robot pair 1 | Static: robot pair 2 | Dynamic: robot pair 1 | Dynamic: robot pair "
               "2 |\n|---|---|---|---|---|\n";

        std::vector<std::pair<std::string, std::string>> rows;  // label, planner
        for (const PaperMethod &method : kPaperMethods)
            rows.emplace_back(std::string(method.label) + " (" + method.planner + ")", method.planner);
        for (const std::string &planner : plannersOf(records_))
            if (std::none_of(kPaperMethods.begin(), kPaperMethods.end(),
                             [&](const PaperMethod &m) { return planner == m.planner; }))
                rows.emplace_back(planner + " (not in the paper)", planner);

        for (const auto &row : rows)
        {
            const std::string &label = row.first;
            const std::string &planner = row.second;  // a reference, not a binding: lambdas capture it in C++17
            const auto method = std::find_if(kPaperMethods.begin(), kPaperMethods.end(),
                                             [&](const PaperMethod &m) { return planner == m.planner; });
            out << "| " << label;
            for (int column = 0; column < 4; ++column)
            {
                const bool dynamic = column >= 2;
                const std::size_t pair = static_cast<std::size_t>(column % 2);
                const std::vector<const RunRecord *> runs = select(records_, [&](const RunRecord &r) {
                    return r.spec().planner == planner && r.spec().dynamic == dynamic;
                });
                const SampleStatistics s = SampleStatistics::of(successfulValues(runs, metric, pair));
                std::string cell = runs.empty() ? "not run" : s.count == 0 ? "no success" : formatFixed(s.mean, 1);
                if (method != kPaperMethods.end())
                {
                    const auto &published = turns ? method->turns : method->steps;
                    cell += " (paper " + std::to_string(published[static_cast<std::size_t>(column)]) + ")";
                }
                out << " | " << cell;
            }
            out << " |\n";
        }
        out << "\n";
        return out.str();
    }
}  // namespace twinmcs
