// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchRunner.h>

#include <twinmcs/bench/RunClassifier.h>
#include <twinmcs/io/PlanJson.h>
#include <twinmcs/validity/PlanValidator.h>

#include "BenchProgress.h"
#include "ChildProcess.h"
#include "TextFormat.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <set>

#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

namespace twinmcs
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        // How often running children are polled, and the default kill deadline: 2 * limit + 30 s.
        constexpr long kPollNanoseconds = 20'000'000;
        constexpr double kDeadlineFactor = 2.0;
        constexpr double kDeadlineSlack = 30.0;
        // The longest excerpt of a child's log quoted in a message.
        constexpr std::size_t kMaxQuotedLog = 300;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        std::string selfExecutable()
        {
            char buffer[PATH_MAX];
            const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
            return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string("/proc/self/exe");
        }

        std::vector<std::string> childArguments(const std::string &executable, const RunSpec &spec,
                                                const std::string &planPath)
        {
            std::vector<std::string> args = {executable,   "plan",       spec.scenarioFile,
                                             "--planner",  spec.planner, "--seed",
                                             std::to_string(spec.seed), "--time-limit", formatShortest(spec.timeLimit),
                                             "--out",      planPath};
            for (const auto &[key, value] : spec.params)
            {
                args.push_back("--param");
                args.push_back(key + "=" + value);
            }
            if (spec.iterations > 0)
            {
                args.push_back("--iterations");
                args.push_back(std::to_string(spec.iterations));
            }
            return args;
        }

        // The last non-empty line of a child's log, shortened.
        std::string lastLogLine(const std::string &path)
        {
            std::ifstream in(path);
            std::string line, last;
            while (std::getline(in, line))
                if (line.find_first_not_of(" \t\r") != std::string::npos)
                    last = line;
            if (last.size() > kMaxQuotedLog)
                last = last.substr(0, kMaxQuotedLog) + "...";
            return last;
        }

        struct Child
        {
            std::size_t index;
            pid_t pid;
            Clock::time_point started;
            double deadline;
            bool killed{false};
        };
    }  // namespace

    BenchRunner::BenchRunner(const std::vector<Scenario> &scenarios, BenchRunnerOptions options)
      : options_(std::move(options))
    {
        if (options_.jobs == 0)
            throw ompl::Exception("BenchRunner", "jobs must be at least 1");
        if (!std::isfinite(options_.killAfter) || options_.killAfter < 0.0)
            throw ompl::Exception("BenchRunner", "killAfter must be finite and >= 0, got " +
                                                     std::to_string(options_.killAfter));
        if (!std::isfinite(options_.memoryLimitMb) || options_.memoryLimitMb < 0.0)
            throw ompl::Exception("BenchRunner", "memoryLimitMb must be finite and >= 0, got " +
                                                     std::to_string(options_.memoryLimitMb));
        if (!std::isfinite(options_.stopGrace) || options_.stopGrace < 0.0)
            throw ompl::Exception("BenchRunner", "stopGrace must be finite and >= 0, got " +
                                                     std::to_string(options_.stopGrace));
        if (options_.executable.empty())
            options_.executable = selfExecutable();
        for (const Scenario &scenario : scenarios)
        {
            for (const auto &validator : validators_)
                if (validator->scenario().name() == scenario.name())
                    throw ompl::Exception("BenchRunner", "two scenarios are named '" + scenario.name() + "'");
            validators_.push_back(std::make_unique<PlanValidator>(scenario));
        }
    }

    BenchRunner::~BenchRunner() = default;

    const PlanValidator &BenchRunner::validatorOf(const std::string &scenario) const
    {
        for (const auto &validator : validators_)
            if (validator->scenario().name() == scenario)
                return *validator;
        throw ompl::Exception("BenchRunner", "no scenario named '" + scenario + "' was given");
    }

    std::vector<RunRecord> BenchRunner::run(const std::vector<RunSpec> &specs) const
    {
        std::set<std::string> ids;
        for (const RunSpec &spec : specs)
        {
            validatorOf(spec.scenario);
            if (!ids.insert(runId(spec)).second)
                throw ompl::Exception("BenchRunner", "run " + runId(spec) + " is given twice");
        }
        const std::filesystem::path root = options_.directory.empty() ? "." : options_.directory;
        const std::filesystem::path logs = root / "logs", plans = root / "plans";
        std::error_code error;
        std::filesystem::create_directories(logs, error);
        if (!error)
            std::filesystem::create_directories(plans, error);
        if (error)
            throw ompl::Exception("BenchRunner", "cannot create " + (root / "logs").string() + " or " +
                                                     plans.string() + ": " + error.message());

        std::vector<std::optional<RunRecord>> records(specs.size());
        std::vector<Child> running;
        std::size_t next = 0;
        BenchProgress progress(options_.progress, options_.progressIsTerminal, specs.size());
        const auto planPathOf = [&](const RunSpec &spec) { return (plans / (runId(spec) + ".json")).string(); };
        const auto logPathOf = [&](const RunSpec &spec) { return (logs / (runId(spec) + ".log")).string(); };

        const auto finish = [&](const Child &child, int status, const rusage &usage) {
            const RunSpec &spec = specs[child.index];
            ChildExit exit;
            exit.wallTime = secondsSince(child.started);
            exit.killed = child.killed;
            exit.memoryMb = static_cast<double>(usage.ru_maxrss) / 1024.0;
            exit.logFile = logPathOf(spec);
            if (WIFEXITED(status))
                exit.exitCode = WEXITSTATUS(status);
            else if (WIFSIGNALED(status))
                exit.signal = WTERMSIG(status);
            exit.lastLogLine = lastLogLine(exit.logFile);
            if (std::filesystem::exists(planPathOf(spec)))
            {
                exit.planFile = planPathOf(spec);
                try
                {
                    exit.plan = readPlanFile(exit.planFile);
                }
                catch (const std::exception &e)
                {
                    exit.planError = e.what();
                }
            }
            records[child.index].emplace(spec, RunClassifier(validatorOf(spec.scenario)).classify(spec, exit));
            progress.finished(records[child.index]->succeeded());
            if (options_.finished)
                options_.finished(*records[child.index]);
        };

        // The temporary file of a plan that a killed child was writing (writeFileAtomically's
        // ".<name>.tmp.<pid>.<n>"), and with `all` also its log and plan: the files of a run that did not finish.
        const auto removeFilesOf = [&](const Child &child, bool all) {
            const RunSpec &spec = specs[child.index];
            if (all)
            {
                std::filesystem::remove(logPathOf(spec), error);
                std::filesystem::remove(planPathOf(spec), error);
            }
            const std::string temporary = "." + runId(spec) + ".json.tmp." + std::to_string(child.pid) + ".";
            for (std::filesystem::directory_iterator it(plans, error), end; !error && it != end; it.increment(error))
                if (it->path().filename().string().rfind(temporary, 0) == 0)
                    std::filesystem::remove(it->path(), error);
        };
        const auto record = [&](const Child &child, int status, const rusage &usage) {
            finish(child, status, usage);
            if (child.killed)
                removeFilesOf(child, false);
        };
        const auto stopRequested = [&] { return options_.stopRequested && options_.stopRequested() != 0; };

        try
        {
            while ((next < specs.size() || !running.empty()) && !stopRequested())
            {
                while (running.size() < options_.jobs && next < specs.size())
                {
                    const RunSpec &spec = specs[next];
                    const std::string planPath = planPathOf(spec);
                    std::filesystem::remove(planPath, error);
                    const double deadline = options_.killAfter > 0.0 ? options_.killAfter
                                                                     : kDeadlineFactor * spec.timeLimit + kDeadlineSlack;
                    const pid_t pid = spawnChild(childArguments(options_.executable, spec, planPath), logPathOf(spec),
                                                 options_.memoryLimitMb);
                    running.push_back({next, pid, Clock::now(), deadline});
                    ++next;
                }
                bool reaped = false;
                for (auto it = running.begin(); it != running.end();)
                {
                    int status = 0;
                    rusage usage{};
                    const pid_t done = ::wait4(it->pid, &status, WNOHANG, &usage);
                    if (done == it->pid)
                    {
                        const Child child = *it;
                        it = running.erase(it);
                        record(child, status, usage);
                        reaped = true;
                        continue;
                    }
                    if (!it->killed && secondsSince(it->started) > it->deadline)
                    {
                        signalChild(it->pid, SIGKILL);
                        it->killed = true;
                    }
                    ++it;
                }
                if (!reaped)
                {
                    const timespec pause{0, kPollNanoseconds};
                    ::nanosleep(&pause, nullptr);
                    progress.tick();
                }
            }
            if (!running.empty() || next < specs.size())
            {
                // Stopped: the children that have exited already are finished runs; the others are stopped.
                for (auto it = running.begin(); it != running.end();)
                {
                    int status = 0;
                    rusage usage{};
                    if (::wait4(it->pid, &status, WNOHANG, &usage) != it->pid)
                    {
                        ++it;
                        continue;
                    }
                    const Child child = *it;
                    it = running.erase(it);
                    record(child, status, usage);
                }
                progress.stopping(running.size(), specs.size() - next);
                std::vector<pid_t> pids;
                for (const Child &child : running)
                    pids.push_back(child.pid);
                stopChildren(pids, options_.stopGrace);
                const std::vector<Child> stopped = std::move(running);
                running.clear();
                for (const Child &child : stopped)
                    removeFilesOf(child, true);
            }
        }
        catch (...)
        {
            std::vector<pid_t> pids;
            for (const Child &child : running)
                pids.push_back(child.pid);
            stopChildren(pids, 0.0);
            throw;
        }

        std::vector<RunRecord> result;
        result.reserve(records.size());
        for (std::optional<RunRecord> &record : records)
            if (record)
                result.push_back(std::move(*record));
        return result;
    }
}  // namespace twinmcs
