// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchSession.h>

#include <twinmcs/bench/BenchFigures.h>
#include <twinmcs/bench/BenchReport.h>
#include <twinmcs/bench/RunTable.h>
#include <twinmcs/bench/RunTableReader.h>
#include <twinmcs/files/AtomicFile.h>

#include <ompl/util/Exception.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace twinmcs
{
    namespace fs = std::filesystem;

    namespace
    {
        const char *const kWriter = "twinmcs bench";

        std::string slurp(const fs::path &path)
        {
            std::ifstream in(path, std::ios::binary);
            std::stringstream text;
            text << in.rdbuf();
            return text.str();
        }

        // The rows of `records` without the header row.
        std::string rowsOf(const std::vector<RunRecord> &records, std::size_t pairs)
        {
            const std::string csv = RunTable(records, pairs).csv();
            return csv.substr(csv.find('\n') + 1);
        }
    }  // namespace

    BenchSession::BenchSession(BenchMatrix matrix, std::string directory)
      : matrix_(std::move(matrix)), folder_(std::move(directory))
    {
    }

    std::vector<RunRecord> BenchSession::finishedRuns(const BenchManifest &manifest) const
    {
        const fs::path dir = folder_.path();
        if (!fs::exists(dir / manifestFile()))
        {
            if (!folder_.ownedEntries().empty())
                throw ompl::Exception("--out '" + folder_.path() + "' holds files of a bench but no " +
                                      manifestFile() + " to resume from");
            return {};
        }
        const BenchManifest there = BenchManifest::read((dir / manifestFile()).string());
        const std::string where = (dir / manifestFile()).string();
        if (const std::string d = manifest.binaryDifference(there); !d.empty())
            throw ompl::Exception("cannot resume the bench in '" + folder_.path() + "': it was made by another binary (" +
                                  d + ", " + where + ")");
        if (const std::string d = manifest.matrixDifference(there); !d.empty())
            throw ompl::Exception("cannot resume the bench in '" + folder_.path() + "': its run matrix differs (" + d +
                                  ", " + where + ")");
        if (manifest.shard.text() != there.shard.text())
            throw ompl::Exception("cannot resume the bench in '" + folder_.path() + "': it holds shard " +
                                  there.shard.text() + ", not " + manifest.shard.text());
        const fs::path journal = dir / journalFile();
        if (!fs::exists(journal))
            return {};
        return RunTableReader(manifest.shard.select(matrix_.specs())).read(slurp(journal), journal.string(), true);
    }

    void BenchSession::begin(const BenchManifest &manifest, const std::vector<RunRecord> &finished) const
    {
        const fs::path dir = folder_.path();
        fs::create_directories(dir);
        writeFileAtomically((dir / manifestFile()).string(), manifest.json(), kWriter);
        writeFileAtomically((dir / journalFile()).string(), RunTable(finished, matrix_.mostPairs()).csv(), kWriter);
    }

    std::vector<RunRecord> BenchSession::run(const std::vector<RunSpec> &specs, BenchRunnerOptions options) const
    {
        const fs::path journalPath = fs::path(folder_.path()) / journalFile();
        const auto journal = std::make_shared<std::ofstream>();
        const std::size_t pairs = matrix_.mostPairs();
        options.finished = [journal, journalPath, pairs](const RunRecord &record) {
            if (!journal->is_open())
                journal->open(journalPath, std::ios::app | std::ios::binary);
            *journal << rowsOf({record}, pairs) << std::flush;
            if (!*journal)
                throw ompl::Exception("BenchSession", "cannot append to " + journalPath.string());
        };
        options.directory = folder_.path();
        options.killAfter = matrix_.settings().killAfter;
        options.memoryLimitMb = matrix_.settings().memoryLimitMb;
        const BenchRunner runner(matrix_.scenarios(), options);
        return runner.run(specs);
    }

    std::size_t BenchSession::write(const std::vector<RunRecord> &records, const BenchSessionContext &context) const
    {
        const fs::path out = folder_.path();
        fs::create_directories(out);
        BenchmarkLogHeader header = context.header;
        header.timeLimit = matrix_.settings().timeLimit;
        header.memoryLimitMb = matrix_.settings().memoryLimitMb;
        header.runCount = matrix_.settings().seeds;
        header.firstSeed = matrix_.settings().seedOffset + 1;

        // Figures and tables first, the report (which links the figures) last; each file is atomic.
        const BenchFigures figures(records);
        figures.write(out.string());
        writeFileAtomically((out / "runs.csv").string(), RunTable(records, matrix_.mostPairs()).csv(), kWriter);

        const std::vector<Scenario> &scenarios = matrix_.scenarios();
        std::vector<std::size_t> all(scenarios.size());
        for (std::size_t k = 0; k < all.size(); ++k)
            all[k] = k;
        // OMPL's log format has no experiment without runs: a bench stopped before any run ended writes none.
        if (!records.empty())
        {
            header.setup = matrix_.setupText(context.command, all);
            const BenchmarkLogWriter combined(header, matrix_.plannerConfigs());
            writeFileAtomically((out / "benchmark.log").string(),
                                combined.experiment("twinmcs-bench", records,
                                                    {{"scenarios INTEGER", std::to_string(scenarios.size())}}),
                                kWriter);
        }
        // One experiment per scenario, one file each (ompl_benchmark_statistics reads one experiment per file).
        const fs::path experiments = out / "experiments";
        fs::create_directories(experiments);
        for (std::size_t k = 0; k < scenarios.size(); ++k)
        {
            const Scenario &s = scenarios[k];
            std::vector<RunRecord> runs;
            for (const RunRecord &record : records)
                if (record.spec().scenario == s.name())
                    runs.push_back(record);
            if (runs.empty())
                continue;
            header.setup = matrix_.setupText(context.command, {k});
            const BenchmarkLogWriter writer(header, matrix_.plannerConfigs());
            writeFileAtomically((experiments / (s.name() + ".log")).string(),
                                writer.experiment(s.name(), runs,
                                                  {{"obstacles INTEGER", std::to_string(s.obstacles().size())},
                                                   {"pairs INTEGER", std::to_string(s.pairs().size())},
                                                   {"dynamic BOOLEAN", s.hasMovingObstacles() ? "1" : "0"}}),
                                kWriter);
        }

        BenchReportContext report;
        report.command = context.command;
        report.host = header.host;
        report.startTime = header.startTime;
        report.jobs = context.jobs;
        report.version = header.twinmcsVersion;
        report.omplVersion = header.omplVersion;
        report.interruptedBy = header.interruptedBy;
        report.plannedRuns = context.plannedRuns;
        for (const BenchFigure &figure : figures.figures())
            report.figures.emplace_back(figure.file, figure.caption);
        writeFileAtomically((out / "report.md").string(), BenchReport(records, report).markdown(), kWriter);
        return figures.figures().size();
    }
}  // namespace twinmcs
