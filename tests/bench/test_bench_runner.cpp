// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_bench_runner
#include <boost/test/unit_test.hpp>

#include "BenchTestSupport.h"

#include <twinmcs/bench/BenchRunner.h>
#include <twinmcs/io/ScenarioLoader.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

using namespace twinmcs;
namespace fs = std::filesystem;

namespace
{
    // A stand-in for `twinmcs plan`: it behaves as its --planner says. "waiter" writes a timeout plan after
    // (4 - seed) / 10 s and exits 3, "liar" writes it but exits 0, "stranger" writes one for seed 99,
    // "usage" exits 2, "failer" exits 1, "segfault" is ended by SIGSEGV, "sleeper" sleeps for a minute (its pid
    // appended to DIR/sleeper.pids), "writer" writes its plan and a temporary plan file and then sleeps,
    // "stubborn" ignores SIGTERM and waits for a child that sleeps (its pid in DIR/stubborn.pid);
    // "timer" writes a plan of the straight path to the goal whose metrics carry first_exact_time and
    // final_time 0.25: exact with 0.125 (seed 1), exact with -1 (seed 2), approximate with 0.125 (seed 3).
    const char *const kFakePlanner = R"sh(#!/bin/sh
planner=""; seed=""; out=""; scenario="$2"
while [ $# -gt 0 ]; do
  case "$1" in
    --planner) planner="$2"; shift ;;
    --seed) seed="$2"; shift ;;
    --out) out="$2"; shift ;;
  esac
  shift
done
echo "args for $planner seed $seed on $scenario" >&2
plan() { printf '{"format":"twinmcs-plan/1","scenario":"open","planner":"%s","seed":%s,"status":"timeout","planning_time":0.25,"message":"no path","pairs":[],"metrics":{}}\n' "$planner" "$1" > "$out"; }
timed() { printf '{"format":"twinmcs-plan/1","scenario":"open","planner":"%s","seed":%s,"status":"%s","planning_time":0.5,"pairs":[{"name":"pair1","waypoints":[[0,40,60,60,60],[30,480,330,500,330]]}],"metrics":{"pair1":{"path_length":516,"steps":1,"turns":0,"first_exact_time":%s,"final_time":0.25}}}\n' "$planner" "$seed" "$1" "$2" > "$out"; }
case "$planner" in
  timer)
    case "$seed" in
      1) timed exact 0.125; exit 0 ;;
      2) timed exact -1; exit 0 ;;
      *) timed approximate 0.125; exit 3 ;;
    esac ;;
  waiter) sleep "0.$((4 - seed))"; plan "$seed"; exit 3 ;;
  liar) plan "$seed"; exit 0 ;;
  stranger) plan 99; exit 3 ;;
  usage) echo "twinmcs plan: bad option" >&2; exit 2 ;;
  failer) echo "twinmcs plan: boom" >&2; exit 1 ;;
  segfault) kill -SEGV $$ ;;
  sleeper) echo $$ >> "$(dirname "$out")/../sleeper.pids"; exec sleep 60 ;;
  writer) printf '{' > "$(dirname "$out")/.$(basename "$out").tmp.$$.0"; plan "$seed"; exec sleep 60 ;;
  stubborn) trap '' TERM; sleep 60 & echo $$ > "$(dirname "$out")/../stubborn.pid"; wait; exit 3 ;;
esac
exit 1
)sh";

    std::string fakePlanner(const TempDir &dir)
    {
        const std::string path = dir.file("fake-twinmcs");
        std::ofstream(path) << kFakePlanner;
        fs::permissions(path, fs::perms::owner_all);
        return path;
    }

    RunSpec specOf(const std::string &planner, std::uint64_t seed, double timeLimit = 5.0)
    {
        RunSpec spec;
        spec.scenario = "open";
        spec.scenarioFile = "scenarios/open.yaml";
        spec.planner = planner;
        spec.seed = seed;
        spec.timeLimit = timeLimit;
        return spec;
    }

    std::string statusOf(const RunRecord &record)
    {
        return toString(record.outcome().status);
    }

    std::string slurp(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    // The processes of process group `group` that are not zombies (from /proc/PID/stat: state, ppid, pgrp).
    std::vector<int> livingMembers(int group)
    {
        std::vector<int> members;
        for (const fs::directory_entry &entry : fs::directory_iterator("/proc"))
        {
            const std::string stat = slurp(entry.path().string() + "/stat");
            const auto end = stat.rfind(')');
            if (end == std::string::npos)
                continue;
            std::istringstream fields(stat.substr(end + 1));
            char state = 0;
            int parent = 0, pgrp = 0;
            fields >> state >> parent >> pgrp;
            if (fields && pgrp == group && state != 'Z' && state != 'X')
                members.push_back(std::stoi(entry.path().filename().string()));
        }
        return members;
    }

    // True once no process of `group` is alive; gives up after a minute (a backstop, not a timing bound).
    bool groupEnds(int group)
    {
        const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (!livingMembers(group).empty())
        {
            if (std::chrono::steady_clock::now() > giveUp)
                return false;
            ::usleep(10'000);
        }
        return true;
    }

    std::vector<std::string> filesIn(const std::string &directory)
    {
        std::vector<std::string> names;
        for (const fs::directory_entry &entry : fs::directory_iterator(directory))
            names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(records_come_back_in_spec_order_whatever_the_finishing_order)
{
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.executable = fakePlanner(dir);
    options.directory = dir.file("out");
    options.jobs = 3;
    std::ostringstream progress;
    options.progress = &progress;
    const BenchRunner runner({loadScenario("scenarios/open.yaml")}, options);
    // Seed 1 finishes last, seed 3 first.
    const std::vector<RunRecord> records = runner.run({specOf("waiter", 1), specOf("waiter", 2), specOf("waiter", 3)});
    BOOST_TEST_REQUIRE(records.size() == 3u);
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
    {
        const RunRecord &r = records[seed - 1];
        BOOST_TEST(r.spec().seed == seed);
        BOOST_TEST(statusOf(r) == "timeout");
        BOOST_TEST(r.outcome().planningTime == 0.25);
        BOOST_TEST(r.outcome().message == "no path");
        BOOST_TEST(*r.outcome().exitCode == 3);
        BOOST_TEST(!r.outcome().validated.has_value());
        BOOST_TEST(r.outcome().memoryMb.has_value());
        BOOST_TEST(r.outcome().wallTime >= 0.1 * static_cast<double>(4 - seed) - 0.01);
        // The child's standard error is kept, and its plan file.
        BOOST_TEST(slurp(r.outcome().logFile).find("args for waiter seed " + std::to_string(seed) +
                                                   " on scenarios/open.yaml") != std::string::npos);
        BOOST_TEST(fs::exists(dir.file("out/plans/open__waiter__seed" + std::to_string(seed) + ".json")));
    }
    // Off a terminal: one line per 5 % (here per run), the last one complete.
    const std::string lines = progress.str();
    BOOST_TEST(lines.find("1/3 runs, 1 failed") != std::string::npos, lines);
    BOOST_TEST(lines.find("3/3 runs, 3 failed") != std::string::npos, lines);
    BOOST_TEST(lines.find('\r') == std::string::npos);
}

BOOST_AUTO_TEST_CASE(exits_without_a_matching_plan_are_errors_or_crashes)
{
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.executable = fakePlanner(dir);
    options.directory = dir.path();
    options.jobs = 2;
    const BenchRunner runner({loadScenario("scenarios/open.yaml")}, options);
    const std::vector<RunRecord> r = runner.run(
        {specOf("usage", 1), specOf("failer", 1), specOf("segfault", 1), specOf("liar", 1), specOf("stranger", 1)});
    BOOST_TEST_REQUIRE(r.size() == 5u);
    BOOST_TEST(statusOf(r[0]) == "error");
    BOOST_TEST(r[0].outcome().message.find("exit status 2") != std::string::npos, r[0].outcome().message);
    BOOST_TEST(r[0].outcome().message.find("bad option") != std::string::npos, r[0].outcome().message);
    BOOST_TEST(statusOf(r[1]) == "crash");
    BOOST_TEST(r[1].outcome().message.find("boom") != std::string::npos, r[1].outcome().message);
    BOOST_TEST(statusOf(r[2]) == "crash");
    BOOST_TEST(*r[2].outcome().signal == SIGSEGV);
    BOOST_TEST(!r[2].outcome().exitCode.has_value());
    BOOST_TEST(statusOf(r[3]) == "crash");
    BOOST_TEST(r[3].outcome().message.find("does not match plan status timeout") != std::string::npos);
    BOOST_TEST(statusOf(r[4]) == "crash");
    BOOST_TEST(r[4].outcome().message.find("seed 99") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_times_of_exact_plans_are_read_from_their_metrics)
{
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.executable = fakePlanner(dir);
    options.directory = dir.path();
    const BenchRunner runner({loadScenario("scenarios/open.yaml")}, options);
    const std::vector<RunRecord> r = runner.run({specOf("timer", 1), specOf("timer", 2), specOf("timer", 3)});
    BOOST_TEST_REQUIRE(r.size() == 3u);
    BOOST_TEST_REQUIRE(statusOf(r[0]) == "exact", r[0].outcome().message);
    BOOST_TEST(r[0].outcome().planningTime == 0.5);
    BOOST_TEST_REQUIRE(r[0].outcome().firstExactTime.has_value());
    BOOST_TEST(*r[0].outcome().firstExactTime == 0.125);
    BOOST_TEST_REQUIRE(r[0].outcome().finalTime.has_value());
    BOOST_TEST(*r[0].outcome().finalTime == 0.25);
    // A negative time is not a time: left out, the other one kept.
    BOOST_TEST_REQUIRE(statusOf(r[1]) == "exact", r[1].outcome().message);
    BOOST_TEST(!r[1].outcome().firstExactTime.has_value());
    BOOST_TEST(r[1].outcome().finalTime.value_or(-1.0) == 0.25);
    // An approximate plan has no exact path to time.
    BOOST_TEST_REQUIRE(statusOf(r[2]) == "approximate", r[2].outcome().message);
    BOOST_TEST(!r[2].outcome().firstExactTime.has_value());
    BOOST_TEST(!r[2].outcome().finalTime.has_value());
}

BOOST_AUTO_TEST_CASE(a_child_past_its_deadline_is_killed_and_counted_as_a_timeout)
{
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.executable = fakePlanner(dir);
    options.directory = dir.path();
    options.killAfter = 0.5;
    const BenchRunner runner({loadScenario("scenarios/open.yaml")}, options);
    const auto started = std::chrono::steady_clock::now();
    const std::vector<RunRecord> r = runner.run({specOf("sleeper", 1, 0.25)});
    BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() < 10.0);
    BOOST_TEST(statusOf(r[0]) == "timeout");
    BOOST_TEST(r[0].outcome().killed);
    BOOST_TEST(*r[0].outcome().signal == SIGKILL);
    BOOST_TEST(r[0].outcome().wallTime >= 0.5);
    BOOST_TEST(r[0].outcome().planningTime == r[0].outcome().wallTime);
}

BOOST_AUTO_TEST_CASE(the_real_planner_gives_validated_plans_with_pair_metrics)
{
    const char *cli = std::getenv("TWINMCS_CLI");
    BOOST_TEST_REQUIRE(cli != nullptr, "TWINMCS_CLI is not set; run the test through ctest");
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.executable = cli;
    options.directory = dir.path();
    options.memoryLimitMb = 4096.0;
    const BenchRunner runner({loadScenario("scenarios/open.yaml")}, options);
    RunSpec spec = specOf("rrtconnect", 7);
    spec.params = {{"range", "50"}};
    const std::vector<RunRecord> r = runner.run({spec});
    BOOST_TEST_REQUIRE(statusOf(r[0]) == "exact", r[0].outcome().message);
    BOOST_TEST(*r[0].outcome().validated);
    BOOST_TEST(r[0].succeeded());
    BOOST_TEST_REQUIRE(r[0].outcome().pairs.size() == 1u);
    const PairRunMetrics &pair = r[0].outcome().pairs[0];
    BOOST_TEST(pair.pathLength > 0.0);
    BOOST_TEST(pair.steps >= 1u);
    BOOST_TEST(pair.performance == 3.0 * pair.steps + 2.0 * pair.turns + pair.pathLength,
               boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r[0].outcome().planningTime <= r[0].outcome().wallTime);
    // The exact plan reports when its first exact path came and when its final one did, within planning.
    BOOST_TEST_REQUIRE(r[0].outcome().firstExactTime.has_value());
    BOOST_TEST_REQUIRE(r[0].outcome().finalTime.has_value());
    BOOST_TEST(*r[0].outcome().firstExactTime >= 0.0);
    BOOST_TEST(*r[0].outcome().finalTime >= *r[0].outcome().firstExactTime);
    BOOST_TEST(*r[0].outcome().finalTime <= r[0].outcome().planningTime);
}

BOOST_AUTO_TEST_CASE(bad_options_and_unknown_scenarios_are_refused)
{
    BenchRunnerOptions noJobs;
    noJobs.jobs = 0;
    BOOST_CHECK_THROW(BenchRunner({}, noJobs), ompl::Exception);
    BenchRunnerOptions negative;
    negative.killAfter = -1.0;
    BOOST_CHECK_THROW(BenchRunner({}, negative), ompl::Exception);
    const Scenario open = loadScenario("scenarios/open.yaml");
    BOOST_CHECK_THROW(BenchRunner({open, open}, BenchRunnerOptions{}), ompl::Exception);
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.directory = dir.path();
    const BenchRunner runner({open}, options);
    RunSpec unknown = specOf("rrt", 1);
    unknown.scenario = "elsewhere";
    BOOST_CHECK_THROW(runner.run({unknown}), ompl::Exception);
    BOOST_CHECK_THROW(runner.run({specOf("rrt", 1), specOf("rrt", 1)}), ompl::Exception);
}

BOOST_AUTO_TEST_CASE(a_stop_keeps_the_finished_runs_and_ends_every_child)
{
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.executable = fakePlanner(dir);
    options.directory = dir.path();
    options.jobs = 3;
    std::ostringstream progress;
    options.progress = &progress;
    // Asked to stop once the waiter has been recorded (the third job then starts sleeper 2) and the writer has
    // written its files: the writer and two sleepers are running, sleeper 3 has not started.
    options.stopRequested = [&] {
        const bool waiterDone = fs::exists(dir.file("logs/open__sleeper__seed2.log"));
        return waiterDone && fs::exists(dir.file("plans/open__writer__seed1.json")) ? SIGINT : 0;
    };
    const BenchRunner runner({loadScenario("scenarios/open.yaml")}, options);
    const std::vector<RunRecord> r = runner.run(
        {specOf("writer", 1), specOf("waiter", 3), specOf("sleeper", 1), specOf("sleeper", 2), specOf("sleeper", 3)});
    BOOST_TEST_REQUIRE(r.size() == 1u);
    BOOST_TEST(r[0].id() == "open__waiter__seed3");
    BOOST_TEST(statusOf(r[0]) == "timeout");
    // Only the finished run's files are kept: no log, plan or temporary plan of the stopped runs.
    BOOST_TEST(filesIn(dir.file("logs")) == std::vector<std::string>{"open__waiter__seed3.log"},
               boost::test_tools::per_element());
    BOOST_TEST(filesIn(dir.file("plans")) == std::vector<std::string>{"open__waiter__seed3.json"},
               boost::test_tools::per_element());
    // Both sleepers were started, and neither lives on.
    std::istringstream pids(slurp(dir.file("sleeper.pids")));
    std::vector<int> sleepers;
    for (int pid = 0; pids >> pid;)
        sleepers.push_back(pid);
    BOOST_TEST(sleepers.size() == 2u);
    for (const int pid : sleepers)
    {
        BOOST_TEST(groupEnds(pid), pid);
        int status = 0;
        BOOST_TEST(::waitpid(pid, &status, WNOHANG) == -1);  // reaped by the runner already
    }
    BOOST_TEST(progress.str().find("stopping after 1/5 runs: 3 running run(s) stopped, 1 not started") !=
                   std::string::npos,
               progress.str());
}

BOOST_AUTO_TEST_CASE(a_child_that_ignores_sigterm_is_killed_after_the_grace_period)
{
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.executable = fakePlanner(dir);
    options.directory = dir.path();
    options.stopGrace = 0.25;
    options.stopRequested = [&] { return slurp(dir.file("stubborn.pid")).empty() ? 0 : SIGTERM; };
    const BenchRunner runner({loadScenario("scenarios/open.yaml")}, options);
    const std::vector<RunRecord> r = runner.run({specOf("stubborn", 1)});
    BOOST_TEST(r.empty());
    const int pid = std::stoi(slurp(dir.file("stubborn.pid")));
    // The shell and its sleeping child, in the shell's process group, are both gone.
    BOOST_TEST(groupEnds(pid));
    BOOST_TEST(filesIn(dir.file("logs")).empty());
    BOOST_TEST(filesIn(dir.file("plans")).empty());
}

BOOST_AUTO_TEST_CASE(a_stop_before_the_first_run_starts_none)
{
    const TempDir dir("bench-runner");
    BenchRunnerOptions options;
    options.executable = fakePlanner(dir);
    options.directory = dir.path();
    options.stopRequested = [] { return SIGINT; };
    const BenchRunner runner({loadScenario("scenarios/open.yaml")}, options);
    BOOST_TEST(runner.run({specOf("sleeper", 1), specOf("sleeper", 2)}).empty());
    BOOST_TEST(!fs::exists(dir.file("sleeper.pids")));
    BenchRunnerOptions negative;
    negative.stopGrace = -1.0;
    BOOST_CHECK_THROW(BenchRunner({}, negative), ompl::Exception);
}
