// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include <twinmcs/bench/BenchManifest.h>
#include <twinmcs/bench/BenchSession.h>
#include <twinmcs/bench/BenchShard.h>
#include <twinmcs/bench/SignalInterruption.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/model/NumberText.h>
#include <twinmcs/planners/PlannerRegistry.h>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace twinmcs
{
    namespace po = boost::program_options;
    namespace fs = std::filesystem;

    namespace
    {
        using Params = std::vector<std::pair<std::string, std::string>>;

        /** The checked command line of `twinmcs bench`. */
        struct BenchArguments
        {
            std::vector<std::string> scenarioFiles;
            std::vector<std::string> planners;
            unsigned long seeds{10};
            double timeLimit{10.0};
            unsigned jobs{1};
            std::string out;
            std::map<std::string, Params> params;  // per planner, in command-line order
            unsigned long iterations{0};
            double memoryLimitMb{4096.0};
            double killAfter{0.0};
            bool force{false};
            BenchShard shard;
            unsigned long seedOffset{0};
            bool resume{false};
        };

        // The most seeds and parallel jobs a bench takes.
        constexpr long long kMostSeeds = 1'000'000;
        constexpr long long kMostJobs = 1024;
        constexpr long long kMostSeedOffset = 1'000'000'000'000;

        const char *const kUsage =
            "Usage: twinmcs bench --scenarios FILE... --planners NAME,NAME... [--seeds N] [--time-limit S] [--jobs J]\n"
            "                     [--param [PLANNER:]KEY=VALUE]... [--iterations N] [--memory-limit MB]\n"
            "                     [--kill-after S] [--shard K/N] [--seed-offset S] [--resume | --force] --out DIR\n"
            "\n"
            "Runs every planner on every scenario with seeds 1..N, each run a child process 'twinmcs plan', at most J\n"
            "at once, and writes in DIR: runs.csv, report.md, benchmark.log and experiments/<scenario>.log (OMPL's\n"
            "benchmark log), the figures figNN-*.png, and each run's logs/<run>.log and plans/<run>.json.\n"
            "DIR must be new or empty; --force first removes those files of an earlier bench from it, and nothing\n"
            "else. SIGINT or SIGTERM stops the running runs (SIGTERM, then SIGKILL after 3 s) and writes the files\n"
            "for the runs that finished, marked incomplete.\n"
            "--shard K/N runs only part K of N of the run matrix (the parts are disjoint, the same for the same\n"
            "matrix, and balanced by expected cost); 'twinmcs bench-merge' joins the parts' folders into the whole\n"
            "bench's. --seed-offset S runs seeds S+1..S+N. --resume makes the runs of DIR that an earlier bench of the\n"
            "same matrix, shard and binary did not finish (DIR/journal.csv lists the finished ones), and refuses\n"
            "a DIR of another matrix or binary.\n"
            "\n"
            "Exit status: 0 when every run was made (failed runs are data), 2 for bad input (nothing is written),\n"
            "1 if the bench cannot write its files, 130 after SIGINT, 143 after SIGTERM.\n";

        // --planners: each value a comma-separated list (several values join as one list, so that an unquoted
        // "a, b" reads as "a,b"); names trimmed, in either case, resolved to their registered spelling.
        std::vector<std::string> splitPlanners(const std::vector<std::string> &lists)
        {
            std::string joined;
            for (const std::string &list : lists)
            {
                const bool separated = joined.empty() || joined.back() == ',' || (!list.empty() && list.front() == ',');
                joined += (separated ? "" : ",") + list;
            }
            if (joined.find_first_not_of(" \t") == std::string::npos)
                throw po::error("--planners needs at least one planner name");
            std::vector<std::string> names, given;
            for (std::size_t from = 0, comma = 0; comma != std::string::npos; from = comma + 1)
            {
                comma = joined.find(',', from);
                const std::string piece = joined.substr(from, comma == std::string::npos ? comma : comma - from);
                const auto first = piece.find_first_not_of(" \t");
                if (first == std::string::npos)
                    throw po::error("--planners has an empty name in '" + joined + "'");
                const std::string name = piece.substr(first, piece.find_last_not_of(" \t") - first + 1);
                const std::string &registered = PlannerRegistry::builtIn().find(name).name;
                const auto twice = std::find(names.begin(), names.end(), registered);
                if (twice != names.end())
                {
                    const std::string &before = given[static_cast<std::size_t>(twice - names.begin())];
                    throw po::error("--planners names '" + registered + "' twice" +
                                    (before == name ? std::string() : " (as '" + before + "' and '" + name + "')"));
                }
                names.push_back(registered);
                given.push_back(name);
            }
            return names;
        }

        // --param [PLANNER:]KEY=VALUE: for PLANNER only, or for every planner of the bench.
        std::map<std::string, Params> splitParams(const std::vector<std::string> &given,
                                                  const std::vector<std::string> &planners)
        {
            std::map<std::string, Params> params;
            for (const std::string &p : given)
            {
                const auto eq = p.find('=');
                if (eq == std::string::npos || eq == 0)
                    throw po::error("--param needs [PLANNER:]KEY=VALUE, got '" + p + "'");
                std::string key = p.substr(0, eq);
                const std::string value = p.substr(eq + 1);
                std::vector<std::string> targets = planners;
                if (const auto colon = key.find(':'); colon != std::string::npos)
                {
                    const std::string planner = key.substr(0, colon);
                    key = key.substr(colon + 1);
                    // Spelled as --planners may spell it: trimmed, in either case.
                    const std::string registered = PlannerRegistry::builtIn().contains(planner)
                                                       ? PlannerRegistry::builtIn().find(planner).name
                                                       : planner;
                    if (std::find(planners.begin(), planners.end(), registered) == planners.end())
                        throw po::error("--param '" + p + "' names planner '" + planner + "', which is not in --planners");
                    targets = {registered};
                }
                if (key.empty())
                    throw po::error("--param needs [PLANNER:]KEY=VALUE, got '" + p + "'");
                for (const std::string &planner : targets)
                    params[planner].emplace_back(key, value);
            }
            return params;
        }

        BenchArguments parse(const std::vector<std::string> &args, bool &help)
        {
            BenchArguments a;
            std::vector<std::string> planners, params;
            long long seeds = 10, jobs = 1, iterations = 0, seedOffset = 0;
            std::string shard = "1/1";
            po::options_description options("Options");
            options.add_options()("help,h", "show this help")(
                "scenarios", po::value(&a.scenarioFiles)->multitoken()->required(), "scenario files")(
                "planners", po::value(&planners)->multitoken()->composing()->required(),
                "comma-separated planner names, in either case (see 'twinmcs planners')")(
                "seeds", po::value(&seeds)->default_value(10), "seeds 1..N per planner and scenario")(
                "time-limit", po::value(&a.timeLimit)->default_value(10.0), "time limit of each run, s")(
                "jobs", po::value(&jobs)->default_value(1), "runs at once (child processes, 1 to 1024)")(
                "out", po::value(&a.out)->required(), "output directory: new, empty, or with --force")(
                "force", po::bool_switch(&a.force),
                "first remove from a non-empty --out the files an earlier bench wrote there (nothing else)")(
                "param", po::value(&params)->composing(),
                "[PLANNER:]KEY=VALUE: a declared planner parameter for PLANNER, or for every planner (repeatable)")(
                "iterations", po::value(&iterations)->default_value(0),
                "also stop each run after N planner iterations (0: no such bound), as 'twinmcs plan --iterations'")(
                "memory-limit", po::value(&a.memoryLimitMb)->default_value(4096.0),
                "address-space limit of each run, MB (0: none)")(
                "kill-after", po::value(&a.killAfter)->default_value(0.0),
                "kill a run still going after S s (0: 2 x time limit + 30 s)")(
                "shard", po::value(&shard)->default_value("1/1"),
                "run part K of N of the run matrix (disjoint, deterministic, balanced by expected cost)")(
                "seed-offset", po::value(&seedOffset)->default_value(0), "seeds S+1..S+N instead of 1..N")(
                "resume", po::bool_switch(&a.resume),
                "make only the runs of --out that an earlier bench of the same matrix, shard and binary did not finish");
            po::variables_map vm;
            const po::positional_options_description noPositional;
            po::store(po::command_line_parser(args).options(options).positional(noPositional).run(), vm);
            if (vm.count("help"))
            {
                std::cout << kUsage << "\n" << options << "\n";
                help = true;
                return a;
            }
            po::notify(vm);
            if (seeds < 1 || seeds > kMostSeeds)
                throw po::error("--seeds must be 1 to " + std::to_string(kMostSeeds) + ", got '" +
                                std::to_string(seeds) + "'");
            if (jobs < 1 || jobs > kMostJobs)
                throw po::error("--jobs must be 1 to " + std::to_string(kMostJobs) + ", got '" + std::to_string(jobs) +
                                "'");
            if (iterations < 0)
                throw po::error("--iterations must be >= 0, got '" + std::to_string(iterations) + "'");
            if (!std::isfinite(a.timeLimit) || a.timeLimit <= 0.0)
                throw po::error("--time-limit must be positive, got '" + formatNumber(a.timeLimit) + "'");
            if (!std::isfinite(a.memoryLimitMb) || a.memoryLimitMb < 0.0)
                throw po::error("--memory-limit must be >= 0, got '" + formatNumber(a.memoryLimitMb) + "'");
            if (!std::isfinite(a.killAfter) || a.killAfter < 0.0 || (a.killAfter > 0.0 && a.killAfter < a.timeLimit))
                throw po::error("--kill-after must be 0 or at least the time limit, got '" + formatNumber(a.killAfter) +
                                "'");
            if (seedOffset < 0 || seedOffset > kMostSeedOffset)
                throw po::error("--seed-offset must be 0 to " + std::to_string(kMostSeedOffset) + ", got '" +
                                std::to_string(seedOffset) + "'");
            try
            {
                a.shard = BenchShard::parse(shard);
            }
            catch (const std::exception &)
            {
                throw po::error("--shard must be K/N with 1 <= K <= N (e.g. 2/4), got '" + shard + "'");
            }
            if (a.resume && a.force)
                throw po::error("--resume keeps the runs of --out and --force removes them: give one of them");
            a.seedOffset = static_cast<unsigned long>(seedOffset);
            if (a.out.empty())
                throw po::error("--out needs a directory");
            if (fs::exists(a.out) && !fs::is_directory(a.out))
                throw po::error("--out '" + a.out + "' exists and is not a directory");
            a.seeds = static_cast<unsigned long>(seeds);
            a.jobs = static_cast<unsigned>(jobs);
            a.iterations = static_cast<unsigned long>(iterations);
            a.planners = splitPlanners(planners);
            a.params = splitParams(params, a.planners);
            return a;
        }

        std::string joinedNames(const std::vector<std::string> &names)
        {
            std::string text;
            for (const std::string &name : names)
                text += (text.empty() ? "" : ", ") + name;
            return text;
        }
    }  // namespace

    int runBenchCommand(const std::vector<std::string> &args)
    {
        BenchArguments a;
        std::optional<BenchSession> session;
        BenchManifest manifest;
        std::vector<RunRecord> finished;
        try
        {
            bool help = false;
            a = parse(args, help);
            if (help)
                return kExitOk;
            std::vector<Scenario> scenarios;
            for (const std::string &file : a.scenarioFiles)
            {
                scenarios.push_back(loadScenario(file));
                for (std::size_t k = 0; k + 1 < scenarios.size(); ++k)
                    if (scenarios[k].name() == scenarios.back().name())
                        throw po::error("scenarios " + a.scenarioFiles[k] + " and " + file + " are both named '" +
                                        scenarios.back().name() + "'");
            }
            // Reading some planners' parameters makes OMPL warn (BIT*'s deprecated ones); not the place for that.
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            BenchMatrixSettings settings;
            settings.planners = a.planners;
            settings.params = a.params;
            settings.seeds = a.seeds;
            settings.seedOffset = a.seedOffset;
            settings.timeLimit = a.timeLimit;
            settings.iterations = a.iterations;
            settings.memoryLimitMb = a.memoryLimitMb;
            settings.killAfter = a.killAfter;
            session.emplace(BenchMatrix(a.scenarioFiles, std::move(scenarios), std::move(settings)), a.out);
            manifest = BenchManifest::describe(session->matrix(), a.shard);
            manifest.args = args;
            manifest.jobs = a.jobs;
            // Last, so that a bad command line is reported first: an earlier bench's files would mix into this one's.
            if (a.resume)
                finished = session->finishedRuns(manifest);
            else if (!a.force && !session->folder().empty())
                throw po::error("--out '" + a.out +
                                "' is not empty; use --force to remove the files of an earlier bench from it first "
                                "(nothing else is removed)");
        }
        catch (const po::error &e)
        {
            std::cerr << "twinmcs bench: " << e.what() << "\n";
            return kExitUsage;
        }
        catch (const std::exception &e)
        {
            // An unreadable scenario, an unknown planner or parameter, or a value a planner refuses.
            std::cerr << "twinmcs bench: " << e.what() << "\n";
            return kExitUsage;
        }

        // From here on SIGINT and SIGTERM stop the runs, and the files are written for those that finished.
        const SignalInterruption interruption;
        if (a.force)
        {
            try
            {
                const BenchOutputFolder &folder = session->folder();
                const std::size_t removed = folder.removeOwned();
                const std::size_t kept = folder.foreignEntries().size();
                std::cerr << "twinmcs bench: --force: removed " << removed << " file(s) of an earlier bench from '"
                          << a.out << "'; " << kept << " other entr" << (kept == 1 ? "y" : "ies")
                          << " left alone (nothing is removed that the bench does not write)\n";
            }
            catch (const std::exception &e)
            {
                std::cerr << "twinmcs bench: --force: " << e.what() << "\n";
                return kExitUsage;
            }
        }

        const std::string command = BenchManifest::commandOf(args);
        const std::vector<RunSpec> specs = a.shard.select(session->matrix().specs());
        std::set<std::string> done;
        for (const RunRecord &record : finished)
            done.insert(record.id());
        std::vector<RunSpec> todo;
        for (const RunSpec &spec : specs)
            if (!done.count(runId(spec)))
                todo.push_back(spec);
        if (a.resume)
            std::cerr << "twinmcs bench: --resume: " << finished.size() << " of the " << specs.size() << " runs in '"
                      << a.out << "' are finished; making the other " << todo.size() << "\n";

        try
        {
            session->begin(manifest, finished);
            BenchSessionContext context;
            context.command = command;
            context.jobs = a.jobs;
            context.header = BenchmarkLogHeader::forThisMachine();
            context.plannedRuns = specs.size();

            BenchRunnerOptions options;
            options.jobs = a.jobs;
            options.progress = &std::cerr;
            options.progressIsTerminal = ::isatty(STDERR_FILENO) != 0;
            options.stopRequested = [&interruption] { return interruption.signal(); };
            const std::vector<RunRecord> made = session->run(todo, options);
            // The finished runs and the new ones, in matrix order.
            std::map<std::string, const RunRecord *> byId;
            for (const RunRecord &record : finished)
                byId[record.id()] = &record;
            for (const RunRecord &record : made)
                byId[record.id()] = &record;
            std::vector<RunRecord> records;
            for (const RunSpec &spec : specs)
                if (const auto it = byId.find(runId(spec)); it != byId.end())
                    records.push_back(*it->second);
            // Interrupted: stopped before every run finished (a signal after the last one changes only the exit).
            const int interruptedBy = records.size() < specs.size() ? interruption.signal() : 0;
            context.header.interruptedBy = interruptedBy;
            const std::size_t figures = session->write(records, context);

            const auto successes =
                std::count_if(records.begin(), records.end(), [](const RunRecord &r) { return r.succeeded(); });
            if (interruptedBy != 0)
                std::cerr << "twinmcs bench: interrupted by " << signalName(interruptedBy) << ": "
                          << records.size() << " of " << specs.size() << " runs finished, " << successes
                          << " succeeded; wrote " << a.out << "/{runs.csv,report.md"
                          << (records.empty() ? "" : ",benchmark.log") << "} for those, marked incomplete\n";
            else
                std::cerr << "twinmcs bench: " << successes << " of " << records.size() << " runs succeeded ("
                          << joinedNames(a.planners) << "); wrote " << a.out
                          << "/{benchmark.log,runs.csv,report.md}, " << figures
                          << " figure(s), experiments/, logs/ and plans/\n";
        }
        catch (const std::exception &e)
        {
            std::cerr << "twinmcs bench: " << e.what() << "\n";
            return kExitFailure;
        }
        return interruption.interrupted() ? exitStatusForSignal(interruption.signal()) : kExitOk;
    }
}  // namespace twinmcs
