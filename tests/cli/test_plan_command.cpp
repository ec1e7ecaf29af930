// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE plan_command
#include <boost/test/unit_test.hpp>

#include "CliRunner.h"

#include <twinmcs/io/PlanJson.h>

#include <boost/filesystem.hpp>

#include <algorithm>
#include <cmath>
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

namespace
{
    // The longest move of any pair's stick centre from one waypoint to the next in a plan file, px.
    double longestStride(const std::string &file)
    {
        double longest = 0.0;
        for (const PlanPair &pair : readPlanFile(file).pairs)
            for (std::size_t k = 1; k < pair.waypoints.size(); ++k)
            {
                const auto &a = pair.waypoints[k - 1], &b = pair.waypoints[k];
                longest = std::max(longest, 0.5 * std::hypot(b[1] + b[3] - a[1] - a[3], b[2] + b[4] - a[2] - a[4]));
            }
        return longest;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(declared_parameters_are_settable)
{
    // RRT-Connect's range bounds every motion of its trees in the state space's distance, which is at least the
    // stick centre's travel: with range 15 and no simplification no centre moves more than 15 px from one
    // waypoint to the next, while the default range (a fifth of the space's extent) takes longer strides.
    const CliRunner cli;
    const std::string ranged = scratch("param-range.json"), plain = scratch("param-default.json");
    boost::filesystem::remove(ranged);
    boost::filesystem::remove(plain);
    const std::string args = "plan scenarios/open.yaml --planner rrtconnect --no-simplify --seed 3 --out ";
    BOOST_TEST_REQUIRE(cli.run(args + ranged + " --param range=15") == 0);
    BOOST_TEST_REQUIRE(cli.run(args + plain) == 0);
    BOOST_TEST(longestStride(ranged) <= 15.0 + 1e-9);
    BOOST_TEST(longestStride(plain) > 15.0);
    // A value the parameter refuses: exit 2, one message naming it, and no plan file.
    const std::string out = scratch("param-refused.json"), log = scratch("param.log");
    boost::filesystem::remove(out);
    BOOST_TEST(cli.run("plan scenarios/open.yaml --planner rrtconnect --param range=notanumber --out " + out, log) == 2);
    BOOST_TEST(CliRunner::slurp(log) == "twinmcs plan: planner 'rrtconnect' refused range=notanumber: Failed converting "
                                        "string to real number (suggested range 0.:1.:10000.)\n");
    BOOST_TEST(!boost::filesystem::exists(out));
}

BOOST_AUTO_TEST_CASE(same_seed_gives_same_plan_among_moving_obstacles)
{
    // Space-time planning is deterministic too: the step-wise planner on a world with moving obstacles, twice
    // with one seed (an evaluation budget ends the anytime stage; the time limit is a backstop), gives the same
    // plan; another seed another one.
    const CliRunner cli;
    const std::string args = "plan scenarios/paper-dynamic-8.yaml --planner twin-mcs --time-limit 600 --iterations 200000 ";
    std::string plans[3];
    for (int run = 0; run < 3; ++run)
    {
        const std::string out = scratch("dynamic-" + std::to_string(run) + ".json");
        boost::filesystem::remove(out);
        const int code = cli.run(args + "--seed " + (run < 2 ? "5" : "6") + " --out " + out);
        BOOST_TEST_REQUIRE((code == 0 || code == 3), "exit " << code);
        plans[run] = withoutTiming(CliRunner::slurp(out));
        BOOST_TEST_REQUIRE(!readPlanFile(out).pairs.empty());
    }
    BOOST_TEST(plans[0] == plans[1]);
    BOOST_TEST(plans[0] != plans[2]);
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
