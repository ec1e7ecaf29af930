// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/RunTable.h>

#include "TextFormat.h"

#include <algorithm>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        const char *const kPairColumns[] = {"name", "path_length", "steps", "turns", "deviation", "performance"};

        std::string quoted(const std::string &text)
        {
            if (text.find_first_of(",\"\r\n") == std::string::npos)
                return text;
            std::string out = "\"";
            for (const char c : text)
            {
                if (c == '"')
                    out += '"';
                out += c;
            }
            return out + "\"";
        }

        std::string yesNo(bool value)
        {
            return value ? "yes" : "no";
        }
    }  // namespace

    RunTable::RunTable(std::vector<RunRecord> records, std::size_t pairColumnGroups)
      : records_(std::move(records)), pairGroups_(pairColumnGroups)
    {
        for (const RunRecord &record : records_)
            pairGroups_ = std::max(pairGroups_, record.outcome().pairs.size());
    }

    std::vector<std::string> RunTable::columns() const
    {
        std::vector<std::string> names = {"scenario",      "scenario_file", "obstacles",  "dynamic",
                                          "planner",       "seed",          "status",     "validated",
                                          "planning_time", "wall_time",     "time_limit", "exit_code",
                                          "signal",        "killed",        "memory_mb",  "fitness_evaluations",
                                          "first_exact_time", "final_time"};
        for (std::size_t k = 0; k < pairGroups_; ++k)
            for (const char *column : kPairColumns)
                names.push_back("pair" + std::to_string(k + 1) + "_" + column);
        names.push_back("message");
        names.push_back("log");
        return names;
    }

    std::string RunTable::csv() const
    {
        std::ostringstream out;
        const std::vector<std::string> header = columns();
        for (std::size_t i = 0; i < header.size(); ++i)
            out << (i ? "," : "") << header[i];
        out << "\n";
        for (const RunRecord &record : records_)
        {
            const RunSpec &spec = record.spec();
            const RunOutcome &o = record.outcome();
            std::vector<std::string> cells = {
                spec.scenario,
                quoted(spec.scenarioFile),
                std::to_string(spec.obstacleCount),
                yesNo(spec.dynamic),
                spec.planner,
                std::to_string(spec.seed),
                toString(o.status),
                o.validated ? yesNo(*o.validated) : "",
                formatShortest(o.planningTime),
                formatShortest(o.wallTime),
                formatShortest(spec.timeLimit),
                o.exitCode ? std::to_string(*o.exitCode) : "",
                o.signal ? std::to_string(*o.signal) : "",
                yesNo(o.killed),
                o.memoryMb ? formatShortest(*o.memoryMb) : "",
                o.fitnessEvaluations ? std::to_string(*o.fitnessEvaluations) : "",
                o.firstExactTime ? formatShortest(*o.firstExactTime) : "",
                o.finalTime ? formatShortest(*o.finalTime) : ""};
            for (std::size_t k = 0; k < pairGroups_; ++k)
            {
                if (k < o.pairs.size())
                {
                    const PairRunMetrics &p = o.pairs[k];
                    cells.insert(cells.end(), {quoted(p.name), formatShortest(p.pathLength), std::to_string(p.steps),
                                               std::to_string(p.turns), formatShortest(p.deviation),
                                               formatShortest(p.performance)});
                }
                else
                    cells.insert(cells.end(), std::size(kPairColumns), "");
            }
            cells.push_back(quoted(o.message));
            cells.push_back(quoted(o.logFile));
            for (std::size_t i = 0; i < cells.size(); ++i)
                out << (i ? "," : "") << cells[i];
            out << "\n";
        }
        return out.str();
    }
}  // namespace twinmcs
