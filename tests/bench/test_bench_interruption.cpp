// SPDX-License-Identifier: BSD-3-Clause
// `twinmcs bench` stopped by SIGINT or SIGTERM: the real tool ($TWINMCS_CLI) with RRT*, which plans for its whole
// time limit, signalled while some runs are going.
#define BOOST_TEST_MODULE test_bench_interruption
#include <boost/test/unit_test.hpp>

#include "../RequiredTools.h"
#include "../TestText.h"
#include "BenchTestSupport.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace twinmcs;
namespace fs = std::filesystem;

namespace
{
    /**
     * `twinmcs ARGS` started as a child process of the test, its output to `log`, so that it can be signalled: in
     * a process group of its own, as a shell with job control starts a command, so that signalling the group is
     * what a terminal's Ctrl-C does.
     */
    class RunningCli
    {
    public:
        RunningCli(const std::vector<std::string> &args, const std::string &log)
        {
            const char *cli = std::getenv("TWINMCS_CLI");
            BOOST_TEST_REQUIRE(cli != nullptr, "TWINMCS_CLI is not set; run the test through ctest");
            std::vector<std::string> words = {cli};
            words.insert(words.end(), args.begin(), args.end());
            std::vector<char *> argv;
            for (std::string &word : words)
                argv.push_back(word.data());
            argv.push_back(nullptr);
            pid_ = ::fork();
            BOOST_TEST_REQUIRE(pid_ >= 0);
            if (pid_ > 0)
                ::setpgid(pid_, pid_);
            if (pid_ == 0)
            {
                ::setpgid(0, 0);
                ::signal(SIGINT, SIG_DFL);
                ::signal(SIGTERM, SIG_DFL);
                sigset_t none;
                sigemptyset(&none);
                ::sigprocmask(SIG_SETMASK, &none, nullptr);
                const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
                ::dup2(fd, STDOUT_FILENO);
                ::dup2(fd, STDERR_FILENO);
                ::execv(argv[0], argv.data());
                ::_exit(127);
            }
        }
        ~RunningCli()
        {
            if (pid_ > 0 && !exited_)
            {
                ::kill(pid_, SIGKILL);
                exitStatus();
            }
        }
        RunningCli(const RunningCli &) = delete;
        RunningCli &operator=(const RunningCli &) = delete;

        pid_t pid() const { return pid_; }

        /** Waits for the process to end: its exit status, or -1 if a signal ended it. */
        int exitStatus()
        {
            int status = 0;
            while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR)
                continue;
            exited_ = true;
            return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        }

    private:
        pid_t pid_{-1};
        bool exited_{false};
    };

    // One field of /proc/PID/stat after the command name: 0 state, 1 parent, 2 process group; "" if no process.
    std::string statField(int pid, int field)
    {
        const std::string stat = slurpFile("/proc/" + std::to_string(pid) + "/stat");
        const auto end = stat.rfind(')');
        if (end == std::string::npos)
            return "";
        std::istringstream in(stat.substr(end + 1));
        std::string value;
        for (int k = 0; k <= field && in >> value; ++k)
            continue;
        return value;
    }

    std::vector<int> processes()
    {
        std::vector<int> pids;
        for (const fs::directory_entry &entry : fs::directory_iterator("/proc"))
        {
            const std::string name = entry.path().filename().string();
            if (name.find_first_not_of("0123456789") == std::string::npos)
                pids.push_back(std::stoi(name));
        }
        return pids;
    }

    // The running `twinmcs plan` children of `parent`.
    std::set<int> planChildrenOf(int parent)
    {
        std::set<int> children;
        for (const int pid : processes())
            if (statField(pid, 1) == std::to_string(parent) &&
                slurpFile("/proc/" + std::to_string(pid) + "/cmdline").find(std::string("\0plan\0", 6)) !=
                    std::string::npos)
                children.insert(pid);
        return children;
    }

    // The processes of process group `group` that are alive (not zombies).
    std::vector<int> livingMembers(int group)
    {
        std::vector<int> members;
        for (const int pid : processes())
        {
            const std::string state = statField(pid, 0);
            if (statField(pid, 2) == std::to_string(group) && !state.empty() && state != "Z" && state != "X")
                members.push_back(pid);
        }
        return members;
    }

    // Polls `done` (and `meanwhile`) every 20 ms until it holds; false after `backstop` s.
    bool pollUntil(const std::function<bool()> &done, double backstop, const std::function<void()> &meanwhile = {})
    {
        const auto giveUp = std::chrono::steady_clock::now() + std::chrono::duration<double>(backstop);
        for (;;)
        {
            if (meanwhile)
                meanwhile();
            if (done())
                return true;
            if (std::chrono::steady_clock::now() > giveUp)
                return false;
            ::usleep(20'000);
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(sigint_stops_the_children_and_keeps_the_finished_runs)
{
    const TempDir scratch("bench-sigint");
    const std::string out = scratch.file("out"), log = scratch.file("bench.txt");
    // RRT* plans for its whole time limit: two runs at a time, each 3 s, so that SIGINT comes while some run.
    RunningCli bench({"bench", "--scenarios", "scenarios/open.yaml", "--planners", "rrtstar", "--seeds", "4",
                      "--time-limit", "3", "--jobs", "2", "--out", out},
                     log);
    std::set<int> children, grouped;
    const auto lookForChildren = [&] {
        for (const int child : planChildrenOf(bench.pid()))
            if (children.insert(child).second && statField(child, 2) == std::to_string(child))
                grouped.insert(child);
    };
    // Until a run is recorded (its plan is there and the progress line counts it), with a generous backstop.
    const bool finished = pollUntil(
        [&] {
            const std::vector<std::string> plans = namesIn(out + "/plans");
            return std::any_of(plans.begin(), plans.end(), [](const std::string &p) { return p.front() != '.'; }) &&
                   slurpFile(log).find("1/4 runs") != std::string::npos;
        },
        600.0, lookForChildren);
    BOOST_TEST_REQUIRE(finished, slurpFile(log));
    // Ctrl-C: SIGINT to the bench's process group; the children, in groups of their own, are the bench's to stop.
    BOOST_TEST_REQUIRE(::kill(-bench.pid(), SIGINT) == 0);
    BOOST_TEST_REQUIRE(bench.exitStatus() == 130, slurpFile(log));

    // Each child ran in a process group of its own, and none lives on, nor anything in its group.
    BOOST_TEST(children.size() >= 2u);
    BOOST_TEST(grouped == children, boost::test_tools::per_element());
    for (const int child : children)
    {
        BOOST_TEST(pollUntil([&] { return livingMembers(child).empty(); }, 60.0), "child " << child);
        BOOST_TEST(::kill(child, 0) == -1, "child " << child);
    }

    // runs.csv: its columns, and exactly the finished runs (at least one, fewer than all), each with its log and plan.
    const std::vector<std::string> rows = splitText(slurpFile(out + "/runs.csv"), '\n');
    BOOST_TEST_REQUIRE(rows.size() >= 2u);
    BOOST_TEST_REQUIRE(rows.size() < 5u);
    const std::size_t runs = rows.size() - 1;
    BOOST_TEST(rows[0].rfind("scenario,scenario_file,obstacles,dynamic,planner,seed,status,", 0) == 0);
    BOOST_TEST(rows[0].find(",pair1_path_length,") != std::string::npos);
    std::vector<std::string> plans, logs;
    for (std::size_t r = 1; r < rows.size(); ++r)
    {
        // Finished on its own, not ended by the signal.
        BOOST_TEST(splitText(rows[r], ',')[6] == "exact", rows[r]);
        const std::string seed = splitText(rows[r], ',')[5];
        plans.push_back("open__rrtstar__seed" + seed + ".json");
        logs.push_back("open__rrtstar__seed" + seed + ".log");
    }
    std::sort(plans.begin(), plans.end());
    std::sort(logs.begin(), logs.end());
    BOOST_TEST(namesIn(out + "/plans") == plans, boost::test_tools::per_element());
    BOOST_TEST(namesIn(out + "/logs") == logs, boost::test_tools::per_element());
    // No partial file anywhere: no temporary file of an atomic write.
    for (const fs::directory_entry &entry : fs::recursive_directory_iterator(out))
        BOOST_TEST(entry.path().filename().string().front() != '.', entry.path());

    // report.md says at its top that the bench is incomplete.
    const std::string report = slurpFile(out + "/report.md");
    BOOST_TEST(report.rfind("# twinmcs bench report\n\n**Incomplete: this bench was interrupted by SIGINT.** " +
                                std::to_string(runs) + " of 4 runs finished",
                            0) == 0,
               report.substr(0, 300));
    BOOST_TEST(slurpFile(log).find("interrupted by SIGINT: " + std::to_string(runs) + " of 4 runs finished") !=
               std::string::npos);

    // benchmark.log holds the finished runs, marked, and loads.
    const std::string benchmarkLog = slurpFile(out + "/benchmark.log");
    BOOST_TEST(benchmarkLog.find("\ninterrupted_by TEXT = SIGINT\n") != std::string::npos);
    BOOST_TEST(benchmarkLog.find("\nINCOMPLETE: the bench was interrupted by SIGINT") != std::string::npos);
    const std::string statistics = omplBenchmarkStatistics();
    const std::string db = scratch.file("bench.db");
    firstOutputLine(statistics + " '" + out + "/benchmark.log' -d '" + db + "'", scratch.file("load.txt"));
    BOOST_TEST(firstOutputLine("python3 -c \"import sqlite3, sys; print(sqlite3.connect(sys.argv[1]).execute("
                               "'select count(*) from runs').fetchone()[0])\" '" + db + "'",
                               scratch.file("count.txt")) == std::to_string(runs));
}

BOOST_AUTO_TEST_CASE(sigterm_before_any_run_finishes_writes_an_empty_incomplete_bench)
{
    const TempDir scratch("bench-sigterm");
    const std::string out = scratch.file("out"), log = scratch.file("bench.txt");
    RunningCli bench({"bench", "--scenarios", "scenarios/open.yaml", "--planners", "rrtstar", "--seeds", "3",
                      "--time-limit", "60", "--jobs", "2", "--out", out},
                     log);
    std::set<int> children;
    BOOST_TEST_REQUIRE(pollUntil([&] {
        const std::set<int> now = planChildrenOf(bench.pid());
        children.insert(now.begin(), now.end());
        return children.size() >= 2u;
    }, 600.0));
    BOOST_TEST_REQUIRE(::kill(bench.pid(), SIGTERM) == 0);
    BOOST_TEST_REQUIRE(bench.exitStatus() == 143, slurpFile(log));
    for (const int child : children)
        BOOST_TEST(pollUntil([&] { return livingMembers(child).empty(); }, 60.0), "child " << child);

    // The header alone, with the per-pair columns of the scenario; no benchmark log of no runs; no log or plan.
    const std::vector<std::string> rows = splitText(slurpFile(out + "/runs.csv"), '\n');
    BOOST_TEST_REQUIRE(rows.size() == 1u);
    BOOST_TEST(rows[0].find(",pair1_performance,message,log") != std::string::npos, rows[0]);
    BOOST_TEST(slurpFile(out + "/report.md").find("interrupted by SIGTERM.** 0 of 3 runs finished") !=
               std::string::npos);
    BOOST_TEST(!fs::exists(out + "/benchmark.log"));
    BOOST_TEST(namesIn(out + "/logs").empty());
    BOOST_TEST(namesIn(out + "/plans").empty());
    BOOST_TEST(namesIn(out + "/experiments").empty());
}
