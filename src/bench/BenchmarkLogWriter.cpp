// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchmarkLogWriter.h>

#include "TextFormat.h"

#include <twinmcs/bench/SignalInterruption.h>
#include <twinmcs/model/Version.h>

#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Exception.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>
#include <sstream>
#include <utility>

namespace twinmcs
{
    namespace
    {
        using Status = ompl::base::PlannerStatus;

        const char *const kVersionProperty = "twinmcs_version TEXT";
        const char *const kInterruptedProperty = "interrupted_by TEXT";

        bool isOneWord(const std::string &text)
        {
            return !text.empty() &&
                   std::none_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c) != 0; });
        }

        // OMPL's text blocks end at a line starting with "|>>>"; the block must end with a newline for that.
        std::string textBlock(const std::string &text, const std::string &what)
        {
            std::istringstream lines(text);
            for (std::string line; std::getline(lines, line);)
                if (line.rfind("|>>>", 0) == 0)
                    throw ompl::Exception("BenchmarkLogWriter", what + " has a line starting with '|>>>'");
            return text.empty() || text.back() == '\n' ? text : text + "\n";
        }

        int omplStatusOf(RunStatus status)
        {
            switch (status)
            {
                case RunStatus::Exact:
                    return Status::EXACT_SOLUTION;
                case RunStatus::Approximate:
                    return Status::APPROXIMATE_SOLUTION;
                case RunStatus::Timeout:
                    return Status::TIMEOUT;
                case RunStatus::InvalidStart:
                    return Status::INVALID_START;
                case RunStatus::InvalidGoal:
                    return Status::INVALID_GOAL;
                case RunStatus::Error:
                    return Status::ABORT;
                case RunStatus::Crash:
                    break;
            }
            return Status::CRASH;
        }

        std::string pairProperty(std::size_t k, const std::string &what)
        {
            return "pair " + std::to_string(k + 1) + " " + what;
        }

        // The run's properties: name and type -> value (absent where the run has none).
        std::map<std::string, std::string> runProperties(const RunRecord &record, std::size_t pairCount,
                                                         bool countsFitnessEvaluations)
        {
            const RunSpec &spec = record.spec();
            const RunOutcome &out = record.outcome();
            const bool hasPlan = out.status == RunStatus::Exact || out.status == RunStatus::Approximate;
            std::map<std::string, std::string> p;
            p["time REAL"] = formatShortest(out.planningTime);
            p["wall time REAL"] = formatShortest(out.wallTime);
            p["status ENUM"] = std::to_string(omplStatusOf(out.status));
            p["solved BOOLEAN"] = out.status == RunStatus::Exact ? "1" : "0";
            p["seed INTEGER"] = std::to_string(spec.seed);
            p["memory REAL"] = out.memoryMb ? formatShortest(*out.memoryMb) : "";
            p["approximate solution BOOLEAN"] = hasPlan ? (out.status == RunStatus::Approximate ? "1" : "0") : "";
            p["correct solution BOOLEAN"] = out.validated ? (*out.validated ? "1" : "0") : "";
            double length = 0.0;
            for (const PairRunMetrics &pair : out.pairs)
                length += pair.pathLength;
            p["solution length REAL"] = hasPlan && !out.pairs.empty() ? formatShortest(length) : "";
            p["time to first exact REAL"] = out.firstExactTime ? formatShortest(*out.firstExactTime) : "";
            p["final time REAL"] = out.finalTime ? formatShortest(*out.finalTime) : "";
            for (std::size_t k = 0; k < pairCount; ++k)
            {
                const bool has = k < out.pairs.size();
                const PairRunMetrics pair = has ? out.pairs[k] : PairRunMetrics{};
                p[pairProperty(k, "path length REAL")] = has ? formatShortest(pair.pathLength) : "";
                p[pairProperty(k, "steps INTEGER")] = has ? std::to_string(pair.steps) : "";
                p[pairProperty(k, "turns INTEGER")] = has ? std::to_string(pair.turns) : "";
                p[pairProperty(k, "deviation REAL")] = has ? formatShortest(pair.deviation) : "";
                p[pairProperty(k, "performance REAL")] = has ? formatShortest(pair.performance) : "";
            }
            if (countsFitnessEvaluations)
                p["fitness evaluations INTEGER"] =
                    out.fitnessEvaluations ? std::to_string(*out.fitnessEvaluations) : "";
            return p;
        }
    }  // namespace

    BenchmarkLogHeader BenchmarkLogHeader::forThisMachine()
    {
        BenchmarkLogHeader header;
        const std::string configured = OMPL_VERSION;
        header.omplVersion = !configured.empty() ? configured
                                                 : std::to_string(OMPL_MAJOR_VERSION) + "." +
                                                       std::to_string(OMPL_MINOR_VERSION) + "." +
                                                       std::to_string(OMPL_PATCH_VERSION);
        header.twinmcsVersion = version();
        header.host = ompl::machine::getHostname();
        header.cpuInfo = ompl::machine::getCPUInfo();
        header.startTime = ompl::time::as_string(ompl::time::now());
        return header;
    }

    BenchmarkLogWriter::BenchmarkLogWriter(BenchmarkLogHeader header, std::vector<PlannerConfig> configs)
      : header_(std::move(header)), configs_(std::move(configs))
    {
        if (!isOneWord(header_.omplVersion))
            throw ompl::Exception("BenchmarkLogWriter", "the OMPL version must be one word, got '" +
                                                            header_.omplVersion + "'");
        if (!header_.twinmcsVersion.empty() && !isOneWord(header_.twinmcsVersion))
            throw ompl::Exception("BenchmarkLogWriter", "the twinmcs version must be one word, got '" +
                                                            header_.twinmcsVersion + "'");
        if (!isOneWord(header_.host))
            throw ompl::Exception("BenchmarkLogWriter", "the host name must be one word, got '" + header_.host + "'");
        if (!std::isfinite(header_.timeLimit) || header_.timeLimit <= 0.0)
            throw ompl::Exception("BenchmarkLogWriter", "the time limit must be finite and > 0, got " +
                                                            std::to_string(header_.timeLimit));
        if (!std::isfinite(header_.memoryLimitMb) || header_.memoryLimitMb < 0.0)
            throw ompl::Exception("BenchmarkLogWriter", "the memory limit must be finite and >= 0, got " +
                                                            std::to_string(header_.memoryLimitMb));
        if (header_.runCount == 0)
            throw ompl::Exception("BenchmarkLogWriter", "the run count must be at least 1");
        header_.setup = textBlock(header_.setup, "the setup text");
        header_.cpuInfo = textBlock(header_.cpuInfo, "the CPU information");
    }

    const PlannerConfig &BenchmarkLogWriter::configOf(const std::string &scenario, const std::string &planner) const
    {
        for (const PlannerConfig &config : configs_)
            if (config.scenario == scenario && config.planner == planner)
                return config;
        throw ompl::Exception("BenchmarkLogWriter",
                              "no planner configuration for planner '" + planner + "' on scenario '" + scenario + "'");
    }

    std::string BenchmarkLogWriter::experiment(const std::string &name, const std::vector<RunRecord> &records,
                                               const std::map<std::string, std::string> &given) const
    {
        if (!isOneWord(name))
            throw ompl::Exception("BenchmarkLogWriter", "the experiment name must be one word, got '" + name + "'");
        if (records.empty())
            throw ompl::Exception("BenchmarkLogWriter", "experiment '" + name + "' has no runs");
        static const std::regex kPropertyKey("[A-Za-z0-9_]+ [A-Za-z0-9_()]+");
        for (const auto &[key, value] : given)
            if (!std::regex_match(key, kPropertyKey) || value.find('\n') != std::string::npos)
                throw ompl::Exception("BenchmarkLogWriter", "experiment property '" + key +
                                                                "' must be 'name TYPE' with a one-line value");
        // The header's properties first: the property lines are in the order written.
        std::vector<std::pair<std::string, std::string>> properties;
        if (!header_.twinmcsVersion.empty())
            properties.emplace_back(kVersionProperty, header_.twinmcsVersion);
        if (header_.interruptedBy != 0)
            properties.emplace_back(kInterruptedProperty, signalName(header_.interruptedBy));
        for (const auto &property : properties)
            if (given.count(property.first) > 0)
                throw ompl::Exception("BenchmarkLogWriter",
                                      "experiment property '" + property.first + "' is the header's to give");
        properties.insert(properties.end(), given.begin(), given.end());

        // The planner blocks: (scenario, planner) in the order of first appearance.
        std::vector<std::pair<std::string, std::string>> blocks;
        std::vector<std::string> scenarios;
        double totalTime = 0.0;
        for (const RunRecord &record : records)
        {
            const std::pair<std::string, std::string> block{record.spec().scenario, record.spec().planner};
            if (std::find(blocks.begin(), blocks.end(), block) == blocks.end())
                blocks.push_back(block);
            if (std::find(scenarios.begin(), scenarios.end(), block.first) == scenarios.end())
                scenarios.push_back(block.first);
            totalTime += record.outcome().wallTime;
        }

        std::ostringstream out;
        out << "OMPL version " << header_.omplVersion << "\n";
        out << "Experiment " << name << "\n";
        out << properties.size() << " experiment properties\n";
        for (const auto &[key, value] : properties)
            out << key << " = " << value << "\n";
        out << "Running on " << header_.host << "\n";
        out << "Starting at " << header_.startTime << "\n";
        out << "<<<|\n";
        if (header_.interruptedBy != 0)
            out << "INCOMPLETE: the bench was interrupted by " << signalName(header_.interruptedBy)
                << " before all its runs finished; this experiment holds the " << records.size()
                << " run(s) of it that did.\n";
        out << header_.setup << "|>>>\n";
        out << "<<<|\n" << header_.cpuInfo << "|>>>\n";
        out << header_.firstSeed << " is the random seed\n";
        out << formatShortest(header_.timeLimit) << " seconds per run\n";
        out << formatShortest(header_.memoryLimitMb) << " MB per run\n";
        out << header_.runCount << " runs per planner\n";
        out << formatShortest(totalTime) << " seconds spent to collect the data\n";
        out << "1 enum type\n";
        out << "status";
        for (int i = 0; i < Status::TYPE_COUNT; ++i)
            out << '|' << Status(static_cast<Status::StatusType>(i)).asString();
        out << "\n";
        out << blocks.size() << " planners\n";
        for (const auto &[scenario, planner] : blocks)
        {
            const PlannerConfig &config = configOf(scenario, planner);
            out << "geometric_" << planner << (scenarios.size() > 1 ? "@" + scenario : "") << "\n";
            out << config.params.size() << " common properties\n";
            for (const auto &[key, value] : config.params)
                out << key << " = " << value << "\n";

            std::vector<const RunRecord *> runs;
            std::size_t pairCount = 0;
            for (const RunRecord &record : records)
                if (record.spec().scenario == scenario && record.spec().planner == planner)
                {
                    runs.push_back(&record);
                    pairCount = std::max(pairCount, record.outcome().pairs.size());
                }
            std::vector<std::map<std::string, std::string>> values;
            for (const RunRecord *run : runs)
                values.push_back(runProperties(*run, pairCount, config.countsFitnessEvaluations));
            out << values.front().size() << " properties for each run\n";
            for (const auto &property : values.front())
                out << property.first << "\n";
            out << values.size() << " runs\n";
            for (const auto &run : values)
            {
                for (const auto &property : run)
                    out << property.second << "; ";
                out << "\n";
            }
            out << ".\n";
        }
        return out.str();
    }
}  // namespace twinmcs
