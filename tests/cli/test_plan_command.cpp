// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE plan_command
#include <boost/test/unit_test.hpp>

#include "CliRunner.h"

#include <twinmcs/io/PlanJson.h>

#include <boost/filesystem.hpp>

#include <regex>
#include <string>
#include <vector>

using namespace twinmcs;

namespace
{
    const std::vector<std::string> kPaperScenarios = {"scenarios/paper-static-8.yaml", "scenarios/paper-static-10.yaml",
                                                      "scenarios/paper-static-12.yaml", "scenarios/paper-static-15.yaml"};

    std::string scratch(const std::string &name)
    {
        const auto dir = boost::filesystem::temp_directory_path() / "twinmcs-cli-tests";
        boost::filesystem::create_directories(dir);
        return (dir / name).string();
    }

    // The plan text without its measured times (planning_time and the metrics first_exact_time and final_time),
    // the only fields allowed to differ.
    std::string withoutTiming(const std::string &text)
    {
        return std::regex_replace(text, std::regex("\"(planning_time|first_exact_time|final_time)\":\\s*[-0-9.eE+]+"),
                                  "");
    }
}  // namespace

BOOST_AUTO_TEST_CASE(same_seed_gives_same_plan)
{
    const CliRunner cli;
    for (const std::string planner : {"rrtconnect", "rrt", "rrtstar"})
    {
        const std::string a = scratch("det-a-" + planner + ".json"), b = scratch("det-b-" + planner + ".json");
        const std::string args = "plan scenarios/paper-static-10.yaml --planner " + planner +
                                 " --seed 42 --time-limit 20 --iterations 1500 --out ";
        BOOST_TEST_REQUIRE(cli.run(args + a) == 0, planner);
        BOOST_TEST_REQUIRE(cli.run(args + b) == 0, planner);
        BOOST_TEST(withoutTiming(CliRunner::slurp(a)) == withoutTiming(CliRunner::slurp(b)), planner);
        // A different seed gives a different plan.
        const std::string c = scratch("det-c-" + planner + ".json");
        BOOST_TEST_REQUIRE(cli.run("plan scenarios/paper-static-10.yaml --planner " + planner +
                                   " --seed 43 --time-limit 20 --iterations 1500 --out " + c) == 0);
        BOOST_TEST(withoutTiming(CliRunner::slurp(a)) != withoutTiming(CliRunner::slurp(c)), planner);
    }
}

BOOST_AUTO_TEST_CASE(invalid_start_gives_exit_4)
{
    const CliRunner cli;
    const std::string out = scratch("invalid-start.json");
    BOOST_TEST(cli.run("plan tests/data/invalid-start.yaml --planner rrtconnect --time-limit 2 --out " + out) == 4);
    const Plan plan = readPlanFile(out);
    BOOST_TEST(std::string(toString(plan.status)) == "invalid_start");
    BOOST_TEST(!plan.message.empty());
}

BOOST_AUTO_TEST_CASE(invalid_goal_gives_exit_4)
{
    const CliRunner cli;
    const std::string out = scratch("invalid-goal.json");
    BOOST_TEST(cli.run("plan tests/data/invalid-goal.yaml --planner rrtconnect --time-limit 2 --out " + out) == 4);
    BOOST_TEST(std::string(toString(readPlanFile(out).status)) == "invalid_goal");
}

BOOST_AUTO_TEST_CASE(malformed_input_gives_exit_2_and_no_plan_file)
{
    const CliRunner cli;
    const std::string bad = scratch("malformed.yaml");
    {
        std::ofstream(bad) << "name: broken\nworld: {bounds: [0, 0, 10]}\n";
    }
    const std::string out = scratch("malformed-plan.json");
    boost::filesystem::remove(out);
    const std::string log = scratch("malformed.log");
    BOOST_TEST(cli.run("plan " + bad + " --planner rrtconnect --out " + out, log) == 2);
    BOOST_TEST(!boost::filesystem::exists(out));
    BOOST_TEST(CliRunner::slurp(log).find("malformed.yaml") != std::string::npos);
    // A bad command line: unknown planner, unknown parameter, missing --planner.
    BOOST_TEST(cli.run("plan scenarios/open.yaml --planner nosuchplanner --out " + out, log) == 2);
    BOOST_TEST(CliRunner::slurp(log).find("nosuchplanner") != std::string::npos);
    BOOST_TEST(cli.run("plan scenarios/open.yaml --planner rrtconnect --param nosuchparam=1 --out " + out, log) == 2);
    BOOST_TEST(CliRunner::slurp(log).find("nosuchparam") != std::string::npos);
    BOOST_TEST(cli.run("plan scenarios/open.yaml --out " + out, log) == 2);
    BOOST_TEST(!boost::filesystem::exists(out));
}

BOOST_AUTO_TEST_CASE(declared_parameters_are_settable)
{
    const CliRunner cli;
    const std::string out = scratch("param.json");
    BOOST_TEST(cli.run("plan scenarios/open.yaml --planner rrtconnect --param range=15 --out " + out) == 0);
    const std::string log = scratch("param.log");
    BOOST_TEST(cli.run("plan scenarios/open.yaml --planner rrtconnect --param range=notanumber --out " + out, log) == 2);
}

BOOST_AUTO_TEST_CASE(planners_lists_names_and_parameters)
{
    const CliRunner cli;
    const std::string log = scratch("planners.log");
    BOOST_TEST_REQUIRE(cli.run("planners", log) == 0);
    const std::string text = CliRunner::slurp(log);
    for (const std::string name : {"rrt ", "rrtconnect ", "prm ", "rrtstar ", "prmstar ", "bitstar "})
        BOOST_TEST(("\n" + text).find("\n" + name) != std::string::npos, name);
    BOOST_TEST(text.find("range") != std::string::npos);
}
