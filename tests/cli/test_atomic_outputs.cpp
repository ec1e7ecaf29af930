// SPDX-License-Identifier: BSD-3-Clause
// An interrupted command leaves either the old output file or none, never a truncated one. A fault injected
// between writing the temporary file and renaming it (TWINMCS_FAULT_BEFORE_RENAME, twinmcs/files/AtomicFile.h)
// kills the process there: the old plan file is intact, no new one appears, the complete new content is in the
// temporary file, and a bench so killed has no report; a plan command killed while planning leaves the old plan.
#define BOOST_TEST_MODULE atomic_outputs
#include <boost/test/unit_test.hpp>

#include "CliRunner.h"

#include <boost/filesystem.hpp>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

using namespace twinmcs;
namespace fs = boost::filesystem;

namespace
{
    fs::path scratch(const std::string &name)
    {
        const fs::path dir = fs::temp_directory_path() / "twinmcs-atomic-outputs" / name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    /**
     * Starts `twinmcs ARGS` in its own process group, lets it run for `seconds`, then kills the whole group
     * with SIGKILL. @return false if it could not be started.
     */
    bool startAndKill(const std::string &args, double seconds, const fs::path &work)
    {
        const char *cli = std::getenv("TWINMCS_CLI");
        const std::string pidFile = (work / "pid").string();
        const std::string command = "setsid '" + std::string(cli) + "' " + args + " > /dev/null 2>&1 & echo $! > '" +
                                    pidFile + "'";
        if (std::system(command.c_str()) != 0)
            return false;
        std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
        const pid_t pid = static_cast<pid_t>(std::stol(CliRunner::slurp(pidFile)));
        ::kill(-pid, SIGKILL);
        // Let the killed processes go.
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        return true;
    }
}  // namespace

namespace
{
    /** Sets TWINMCS_FAULT_BEFORE_RENAME (see twinmcs/files/AtomicFile.h) while it exists. */
    struct FaultBeforeRename
    {
        explicit FaultBeforeRename(const std::string &fileName)
        {
            ::setenv("TWINMCS_FAULT_BEFORE_RENAME", fileName.c_str(), 1);
        }
        ~FaultBeforeRename() { ::unsetenv("TWINMCS_FAULT_BEFORE_RENAME"); }
        FaultBeforeRename(const FaultBeforeRename &) = delete;
        FaultBeforeRename &operator=(const FaultBeforeRename &) = delete;
    };

    /** The temporary files the atomic writer left for `name` in `dir` (".NAME.tmp.*"). */
    std::vector<fs::path> temporaries(const fs::path &dir, const std::string &name)
    {
        std::vector<fs::path> found;
        for (const auto &entry : fs::directory_iterator(dir))
            if (entry.path().filename().string().rfind("." + name + ".tmp.", 0) == 0)
                found.push_back(entry.path());
        return found;
    }

    /** The exit status of a shell command killed by SIGKILL. */
    constexpr int kKilled = 128 + SIGKILL;
}  // namespace

BOOST_AUTO_TEST_CASE(a_plan_killed_between_writing_and_renaming_leaves_the_old_plan_whole)
{
    const CliRunner cli;
    const fs::path work = scratch("fault-plan");
    const std::string plan = (work / "plan.json").string();
    BOOST_TEST_REQUIRE(cli.run("plan scenarios/open.yaml --planner rrtconnect --seed 1 --out " + plan) == 0);
    const std::string old = CliRunner::slurp(plan);
    {
        const FaultBeforeRename fault("plan.json");
        BOOST_TEST_REQUIRE(cli.run("plan scenarios/paper-static-10.yaml --planner rrtconnect --seed 2 --out " + plan) ==
                           kKilled);
    }
    BOOST_TEST((CliRunner::slurp(plan) == old));
    // The new plan was complete in its temporary file when the process died: the writer writes aside, then renames.
    const auto left = temporaries(work, "plan.json");
    BOOST_TEST_REQUIRE(left.size() == 1u);
    BOOST_TEST(cli.run("validate scenarios/paper-static-10.yaml " + left.front().string()) == 0);
    // Without an old file, none appears.
    const std::string fresh = (work / "fresh.json").string();
    {
        const FaultBeforeRename fault("fresh.json");
        BOOST_TEST_REQUIRE(cli.run("plan scenarios/open.yaml --planner rrtconnect --out " + fresh) == kKilled);
    }
    BOOST_TEST(!fs::exists(fresh));
}

BOOST_AUTO_TEST_CASE(a_bench_killed_between_writing_and_renaming_its_report_leaves_no_report)
{
    const CliRunner cli;
    const fs::path work = scratch("fault-bench");
    const fs::path out = work / "out";
    {
        const FaultBeforeRename fault("report.md");
        BOOST_TEST_REQUIRE(cli.run("bench --scenarios scenarios/open.yaml --planners rrtconnect --seeds 2 "
                                   "--time-limit 5 --out " + out.string()) == kKilled);
    }
    BOOST_TEST(!fs::exists(out / "report.md"));
    const auto left = temporaries(out, "report.md");
    BOOST_TEST_REQUIRE(left.size() == 1u);
    BOOST_TEST(CliRunner::slurp(left.front().string()).find("rrtconnect") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_killed_plan_leaves_the_old_plan_or_none)
{
    const CliRunner cli;
    const fs::path work = scratch("plan");
    const std::string plan = (work / "plan.json").string();
    BOOST_TEST_REQUIRE(cli.run("plan scenarios/open.yaml --planner rrtconnect --seed 1 --out " + plan) == 0);
    const std::string old = CliRunner::slurp(plan);
    BOOST_TEST_REQUIRE(!old.empty());
    // RRT* with a long time limit is still planning when it is killed.
    BOOST_TEST_REQUIRE(startAndKill("plan scenarios/concave-trap.yaml --planner rrtstar --time-limit 30 --out " + plan, 1.0,
                                    work));
    BOOST_TEST((CliRunner::slurp(plan) == old));
    // Without an old file, none appears.
    const std::string fresh = (work / "fresh.json").string();
    BOOST_TEST_REQUIRE(startAndKill("plan scenarios/concave-trap.yaml --planner rrtstar --time-limit 30 --out " + fresh,
                                    1.0, work));
    BOOST_TEST(!fs::exists(fresh));
}
