// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchMerge.h>

#include <twinmcs/bench/BenchSession.h>
#include <twinmcs/bench/BenchShard.h>
#include <twinmcs/bench/RunTableReader.h>
#include <twinmcs/io/ScenarioLoader.h>

#include "TextFormat.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace twinmcs
{
    namespace fs = std::filesystem;

    namespace
    {
        [[noreturn]] void refuse(const std::string &why)
        {
            throw ompl::Exception("bench-merge", why);
        }

        std::string slurp(const fs::path &path)
        {
            std::ifstream in(path, std::ios::binary);
            std::stringstream text;
            text << in.rdbuf();
            return text.str();
        }

        // What a run's result is, apart from timing and where its files are.
        std::string resultOf(const RunRecord &record)
        {
            const RunOutcome &o = record.outcome();
            std::string text = std::string(toString(o.status)) + "|" + (o.validated ? (*o.validated ? "y" : "n") : "") +
                               "|" + (o.exitCode ? std::to_string(*o.exitCode) : "") + "|" +
                               (o.signal ? std::to_string(*o.signal) : "") + "|" + (o.killed ? "k" : "") + "|" +
                               (o.fitnessEvaluations ? std::to_string(*o.fitnessEvaluations) : "") + "|" + o.message;
            for (const PairRunMetrics &p : o.pairs)
                text += "|" + p.name + " " + formatShortest(p.pathLength) + " " + std::to_string(p.steps) + " " +
                        std::to_string(p.turns) + " " + formatShortest(p.deviation);
            return text;
        }

        // A shard's arguments as the unsharded bench into `out` has them: without --shard, --resume and --force.
        std::vector<std::string> unshardedArgs(const std::vector<std::string> &given, const std::string &out)
        {
            std::vector<std::string> args;
            for (std::size_t i = 0; i < given.size(); ++i)
            {
                const std::string &a = given[i];
                if (a == "--resume" || a == "--force" || a.rfind("--shard=", 0) == 0)
                    continue;
                if (a == "--shard" || (a == "--out" && i + 1 < given.size()))
                {
                    if (a == "--out")
                        args.insert(args.end(), {a, out});
                    ++i;
                    continue;
                }
                args.push_back(a.rfind("--out=", 0) == 0 ? "--out=" + out : a);
            }
            return args;
        }
    }  // namespace

    BenchMerge::BenchMerge(std::vector<std::string> shards) : shards_(std::move(shards))
    {
        if (shards_.empty())
            refuse("no shard folders are given");
        for (const std::string &dir : shards_)
        {
            const fs::path manifest = fs::path(dir) / BenchSession::manifestFile();
            if (!fs::exists(manifest))
                refuse("'" + dir + "' has no " + BenchSession::manifestFile() + ": it is not the folder of a bench");
            manifests_.push_back(BenchManifest::read(manifest.string()));
        }
        const BenchManifest &first = manifests_.front();
        for (std::size_t k = 1; k < shards_.size(); ++k)
        {
            const std::string pair = "shards '" + shards_.front() + "' and '" + shards_[k] + "'";
            if (const std::string d = first.binaryDifference(manifests_[k]); !d.empty())
                refuse(pair + " were made by different binaries: " + d);
            if (const std::string d = first.matrixDifference(manifests_[k], "in '" + shards_.front() + "'",
                                                             "in '" + shards_[k] + "'");
                !d.empty())
                refuse(pair + " are of different run matrices: " + d);
            if (first.shard.count() != manifests_[k].shard.count())
                refuse(pair + " split the matrix differently: shard " + first.shard.text() + " and " +
                       manifests_[k].shard.text());
        }
        std::vector<Scenario> scenarios;
        for (std::size_t k = 0; k < first.scenarioFiles.size(); ++k)
        {
            const std::string &file = first.scenarioFiles[k];
            if (BenchManifest::fingerprint(file) != first.scenarioFingerprints.at(k))
                refuse("scenario file " + file + " has changed since the shards ran (its fingerprint was " +
                       first.scenarioFingerprints[k] + ")");
            scenarios.push_back(loadScenario(file));
        }
        matrix_.emplace(first.scenarioFiles, std::move(scenarios), first.settings);

        const std::vector<RunSpec> specs = matrix_->specs();
        const RunTableReader reader(specs);
        std::map<std::string, std::pair<RunRecord, std::size_t>> found;
        std::vector<std::size_t> finishedIn(shards_.size(), 0);
        for (std::size_t k = 0; k < shards_.size(); ++k)
        {
            const fs::path journal = fs::path(shards_[k]) / BenchSession::journalFile();
            if (!fs::exists(journal))
                refuse("'" + shards_[k] + "' has no " + BenchSession::journalFile());
            for (RunRecord &record : reader.read(slurp(journal), journal.string(), true))
            {
                const auto it = found.find(record.id());
                if (it != found.end())
                    refuse("run " + record.id() + " is in both '" + shards_[it->second.second] + "' and '" +
                           shards_[k] + "'" +
                           (resultOf(it->second.first) == resultOf(record) ? " (with the same result)"
                                                                            : " with different results"));
                ++finishedIn[k];
                const std::string id = record.id();
                found.emplace(id, std::make_pair(std::move(record), k));
            }
        }
        const std::vector<std::size_t> part = BenchShard(1, first.shard.count()).assign(specs);
        for (std::size_t i = 0; i < specs.size(); ++i)
        {
            const auto it = found.find(runId(specs[i]));
            if (it == found.end())
            {
                std::string holder = "no shard folder given holds shard " + std::to_string(part[i]) + "/" +
                                     std::to_string(first.shard.count());
                for (std::size_t k = 0; k < shards_.size(); ++k)
                    if (manifests_[k].shard.index() == part[i])
                        holder = "its shard " + manifests_[k].shard.text() + " in '" + shards_[k] + "' has finished " +
                                 std::to_string(finishedIn[k]) + " of its " + std::to_string(manifests_[k].runs.size()) +
                                 " runs";
                refuse("run " + runId(specs[i]) + " of the matrix is in none of the shards (" + holder + ")");
            }
            records_.push_back(it->second.first);
            folderOf_.push_back(shards_[it->second.second]);
        }
    }

    std::string BenchMerge::command(const std::string &out) const
    {
        return BenchManifest::commandOf(unshardedArgs(manifests_.front().args, out));
    }

    void BenchMerge::write(const std::string &out) const
    {
        const fs::path root = out;
        fs::create_directories(root / "logs");
        fs::create_directories(root / "plans");
        std::vector<RunRecord> records;
        for (std::size_t i = 0; i < records_.size(); ++i)
        {
            const std::string id = records_[i].id();
            const fs::path from = folderOf_[i];
            for (const auto &[folder, name] : {std::make_pair("logs", id + ".log"), std::make_pair("plans", id + ".json")})
                if (fs::exists(from / folder / name))
                    fs::copy_file(from / folder / name, root / folder / name, fs::copy_options::overwrite_existing);
            RunOutcome outcome = records_[i].outcome();
            outcome.logFile = (root / "logs" / (id + ".log")).string();
            records.emplace_back(records_[i].spec(), std::move(outcome));
        }

        BenchManifest merged = manifests_.front();
        merged.shard = BenchShard();
        merged.runs.clear();
        for (const RunRecord &record : records)
            merged.runs.push_back(record.id());
        merged.mergedFrom = shards_;
        for (const BenchManifest &m : manifests_)
            merged.startTime = std::min(merged.startTime, m.startTime);
        merged.args = unshardedArgs(manifests_.front().args, out);

        const BenchSession session(*matrix_, out);
        session.begin(merged, records);
        BenchSessionContext context;
        context.command = BenchManifest::commandOf(merged.args);
        context.jobs = merged.jobs;
        context.header.omplVersion = merged.omplVersion;
        context.header.twinmcsVersion = merged.twinmcsVersion;
        context.header.host = merged.host;
        context.header.cpuInfo = merged.cpuInfo;
        context.header.startTime = merged.startTime;
        context.plannedRuns = records.size();
        session.write(records, context);
    }
}  // namespace twinmcs
