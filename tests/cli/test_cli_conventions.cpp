// SPDX-License-Identifier: BSD-3-Clause
// The conventions every command of the tool follows (FORMATS.md section 3): --help and --version, one parser's
// messages, '-' for standard input and output, FIFOs, seeds and counts that cannot wrap round, output paths
// checked before any work, and validate's word on plans that do not reach the goal.
#define BOOST_TEST_MODULE cli_conventions
#include <boost/test/unit_test.hpp>

#include "CliRunner.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/model/Version.h>
#include <twinmcs/planners/PlannerRegistry.h>

#include <boost/filesystem.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace twinmcs;
namespace fs = boost::filesystem;

namespace
{
    /** What a command printed and how it ended. */
    struct Outcome
    {
        int status{-1};
        std::string out;
        std::string err;
    };

    std::string scratch(const std::string &name)
    {
        // One directory per process: the script file is rewritten by every shell() call, and two runs of this
        // test at once (two build trees on one machine) must not run each other's scripts.
        const fs::path dir = fs::temp_directory_path() / ("twinmcs-cli-conventions-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        return (dir / name).string();
    }

    /**
     * Runs `script` with bash, where "twinmcs" stands for the tool under test ($TWINMCS_CLI), so that a test
     * can pipe, redirect and use <(...); standard output and standard error are kept apart.
     */
    Outcome shell(const std::string &script)
    {
        const CliRunner checked;  // throws if $TWINMCS_CLI is not set
        (void)checked;
        const std::string file = scratch("script.sh"), out = scratch("script.out"), err = scratch("script.err");
        std::ofstream(file) << "set -o pipefail\ntwinmcs() { \"$TWINMCS_CLI\" \"$@\"; }\n" << script << "\n";
        const int status = std::system(("bash '" + file + "' > '" + out + "' 2> '" + err + "'").c_str());
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, CliRunner::slurp(out), CliRunner::slurp(err)};
    }

    // The options ("--name") that a usage text shows.
    std::set<std::string> optionsIn(const std::string &usage)
    {
        std::set<std::string> options;
        const std::regex option("--[a-z][a-z-]*");
        for (auto it = std::sregex_iterator(usage.begin(), usage.end(), option); it != std::sregex_iterator(); ++it)
            options.insert(it->str());
        return options;
    }

    // A plan of scenarios/open.yaml written by the tool (made once).
    std::string openPlan()
    {
        const std::string plan = scratch("open.json");
        static bool made = false;
        if (!made)
        {
            const Outcome o = shell("twinmcs plan scenarios/open.yaml --planner rrtconnect --out '" + plan + "'");
            BOOST_TEST_REQUIRE(o.status == 0, o.err);
            made = true;
        }
        return plan;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(version_is_printed)
{
    const Outcome o = shell("twinmcs --version");
    BOOST_TEST(o.status == 0);
    BOOST_TEST(o.out == "twinmcs " + version() + "\n");
    BOOST_TEST(o.out == "twinmcs 0.1.0\n");
    BOOST_TEST(o.err.empty());
}

BOOST_AUTO_TEST_CASE(every_command_has_a_full_help_and_the_tool_lists_every_option)
{
    const Outcome top = shell("twinmcs --help");
    BOOST_TEST_REQUIRE(top.status == 0);
    BOOST_TEST(top.err.empty());
    const std::set<std::string> listed = optionsIn(top.out);
    for (const std::string command :
         {"plan", "validate", "planners", "render", "bench", "bench-merge", "import-map", "generate"})
    {
        BOOST_TEST_CONTEXT(command)
        {
            const Outcome help = shell("twinmcs " + command + " --help");
            BOOST_TEST(help.status == 0);
            BOOST_TEST(help.err.empty());
            BOOST_TEST(help.out.find("twinmcs " + command) != std::string::npos, help.out);
            BOOST_TEST(help.out.find("--help") != std::string::npos, help.out);
            BOOST_TEST(shell("twinmcs " + command + " -h").out == help.out);
            // The tool's own usage shows every option of every command.
            for (const std::string &option : optionsIn(help.out))
                BOOST_TEST(listed.count(option) == 1u, "twinmcs --help lacks " << command << " " << option);
        }
    }
    // Operands are explained too.
    BOOST_TEST(shell("twinmcs validate --help").out.find("PLAN.json") != std::string::npos);
    BOOST_TEST(shell("twinmcs render --help").out.find("--format") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_command_lines_get_one_message_and_exit_2)
{
    const std::vector<std::pair<std::string, std::string>> cases{
        {"planners extra", "twinmcs planners: unexpected argument 'extra' (see --help)\n"},
        {"planners --all", "twinmcs planners: unrecognised option '--all'\n"},
        {"validate scenarios/open.yaml", "twinmcs validate: missing PLAN.json (see --help)\n"},
        {"validate scenarios/open.yaml a.json b.json", "twinmcs validate: unexpected argument 'b.json' (see --help)\n"},
        {"validate - -",
         "twinmcs validate: standard input can be read only once: SCENARIO and PLAN.json are both '-'\n"},
        {"render - --plan - --out x.png",
         "twinmcs render: standard input can be read only once: SCENARIO and --plan are both '-'\n"},
        {"plan --planner rrtconnect", "twinmcs plan: missing SCENARIO (see --help)\n"},
        {"--bogus", "twinmcs: unrecognised option '--bogus'\n"}};
    for (const auto &[args, message] : cases)
    {
        BOOST_TEST_CONTEXT(args)
        {
            const Outcome o = shell("twinmcs " + args + " < /dev/null");
            BOOST_TEST(o.status == 2);
            BOOST_TEST(o.err.substr(0, o.err.find("usage:")) == message);
            BOOST_TEST(o.out.empty());
        }
    }
}

BOOST_AUTO_TEST_CASE(seeds_and_counts_do_not_wrap_round)
{
    const std::string out = scratch("seed.json");
    fs::remove(out);
    for (const std::string seed : {"-1", "9223372036854775808", "1.5", "x", "+"})
    {
        BOOST_TEST_CONTEXT(seed)
        {
            const Outcome o = shell("twinmcs plan scenarios/open.yaml --planner rrtconnect --seed=" + seed +
                                    " --out '" + out + "'");
            BOOST_TEST(o.status == 2);
            BOOST_TEST(o.err == "twinmcs plan: --seed must be an integer from 0 to 9223372036854775807, got '" + seed +
                                    "'\n");
            BOOST_TEST(!fs::exists(out));
        }
    }
    // Also given as a separate word, as in the issue.
    BOOST_TEST(shell("twinmcs plan scenarios/open.yaml --planner rrtconnect --seed -1").err ==
               "twinmcs plan: --seed must be an integer from 0 to 9223372036854775807, got '-1'\n");
    BOOST_TEST(shell("twinmcs plan scenarios/open.yaml --planner rrtconnect --iterations -1").err ==
               "twinmcs plan: --iterations must be an integer from 0 to 9223372036854775807, got '-1'\n");
    // The largest seed is a seed, and is written as given.
    const Outcome largest =
        shell("twinmcs plan scenarios/open.yaml --planner rrtconnect --seed 9223372036854775807 --out '" + out + "'");
    BOOST_TEST_REQUIRE(largest.status == 0, largest.err);
    BOOST_TEST(readPlanFile(out).seed == 9223372036854775807u);
}

BOOST_AUTO_TEST_CASE(output_paths_are_checked_before_any_work)
{
    const std::string dir = scratch("outputs");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string missing = dir + "/nodir/p.json";
    // An unknown planner is not even looked up: the output path is refused first.
    Outcome o = shell("twinmcs plan scenarios/open.yaml --planner nosuchplanner --out '" + missing + "'");
    BOOST_TEST(o.status == 2);
    BOOST_TEST(o.err == "twinmcs plan: --out '" + missing + "': the directory '" + dir + "/nodir' does not exist\n");
    o = shell("twinmcs plan scenarios/open.yaml --planner rrtconnect --out '" + dir + "'");
    BOOST_TEST(o.status == 2);
    BOOST_TEST(o.err == "twinmcs plan: --out '" + dir + "' is a directory; give a file name\n");
    std::ofstream(dir + "/file") << "x";
    o = shell("twinmcs plan scenarios/open.yaml --planner rrtconnect --out '" + dir + "/file/p.json'");
    BOOST_TEST(o.status == 2);
    BOOST_TEST(o.err == "twinmcs plan: --out '" + dir + "/file/p.json': '" + dir + "/file' is not a directory\n");
    // The same for render, before the scenario is read.
    o = shell("twinmcs render scenarios/does-not-exist.yaml --out '" + dir + "/nodir/p.png'");
    BOOST_TEST(o.status == 2);
    BOOST_TEST(o.err == "twinmcs render: --out '" + dir + "/nodir/p.png': the directory '" + dir +
                            "/nodir' does not exist\n");
    o = shell("twinmcs render scenarios/open.yaml --frames 2 --plan '" + openPlan() + "' --out '" + dir +
              "/nodir/f.png'");
    BOOST_TEST(o.status == 2);
    BOOST_TEST(o.err.find("the directory '" + dir + "/nodir' does not exist") != std::string::npos, o.err);
    BOOST_TEST(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

BOOST_AUTO_TEST_CASE(standard_input_and_output)
{
    // plan reads the scenario from standard input and writes the plan to standard output; validate reads it.
    Outcome o = shell("twinmcs plan - --planner rrtconnect --out - < scenarios/open.yaml | "
                      "twinmcs validate scenarios/open.yaml -");
    BOOST_TEST(o.status == 0, o.err);
    BOOST_TEST(o.out == "<stdin>: valid\n");
    o = shell("twinmcs validate - '" + openPlan() + "' < scenarios/open.yaml");
    BOOST_TEST(o.status == 0, o.err);
    BOOST_TEST(o.out == openPlan() + ": valid\n");

    // Messages about standard input name it, with the key path.
    o = shell("printf 'name: x\\nworld: {bounds: [0, 0, 10]}\\n' | twinmcs plan - --planner rrtconnect");
    BOOST_TEST(o.status == 2);
    BOOST_TEST(o.err.rfind("twinmcs plan: <stdin>: world.bounds: ", 0) == 0u, o.err);
    BOOST_TEST(o.out.empty());
    o = shell("sed 's/\"seed\": 1/\"seed\": -1/' '" + openPlan() + "' | twinmcs validate scenarios/open.yaml -");
    BOOST_TEST(o.status == 2);
    BOOST_TEST(o.err == "twinmcs validate: <stdin>: seed: must be a non-negative integer, got -1\n");
    o = shell("twinmcs render scenarios/open.yaml --plan - --out - --format svg < /dev/null");
    BOOST_TEST(o.status == 2);
    BOOST_TEST(o.err.rfind("twinmcs render: <stdin>: not valid JSON: ", 0) == 0u, o.err);
}

BOOST_AUTO_TEST_CASE(validate_reads_fifos)
{
    const Outcome o = shell("twinmcs validate scenarios/open.yaml <(cat '" + openPlan() + "')");
    BOOST_TEST(o.status == 0, o.err);
    BOOST_TEST(std::regex_match(o.out, std::regex("/dev/fd/[0-9]+: valid\n")), o.out);
}

BOOST_AUTO_TEST_CASE(render_writes_to_standard_output_in_the_format_given)
{
    Outcome o = shell("twinmcs render scenarios/open.yaml --plan '" + openPlan() + "' --out - --format png");
    BOOST_TEST(o.status == 0, o.err);
    BOOST_TEST(o.out.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
    o = shell("twinmcs render - --out - --format svg < scenarios/open.yaml");
    BOOST_TEST(o.status == 0, o.err);
    BOOST_TEST(o.out.find("<svg") != std::string::npos);
    o = shell("twinmcs render scenarios/open.yaml --plan '" + openPlan() + "' --animate --out - --format svg");
    BOOST_TEST(o.status == 0, o.err);
    BOOST_TEST(o.out.find("<animateTransform") != std::string::npos);

    const std::string png = scratch("format.png");
    fs::remove(png);
    const std::vector<std::pair<std::string, std::string>> refused{
        {"--out -", "--out - writes to standard output: give --format png or --format svg"},
        {"--out - --format jpg", "--format must be png or svg, got 'jpg'"},
        {"--out '" + png + "' --format svg", "--format svg does not match --out '" + png + "'"},
        {"--plan '" + openPlan() + "' --frames 3 --out - --format png",
         "--frames writes one file per frame: --out must be DIR/prefix.png, not -"},
        {"--plan '" + openPlan() + "' --animate --out - --format png",
         "--animate writes an SVG file: --format must be svg, got png"}};
    for (const auto &[args, message] : refused)
    {
        BOOST_TEST_CONTEXT(args)
        {
            o = shell("twinmcs render scenarios/open.yaml " + args);
            BOOST_TEST(o.status == 2);
            BOOST_TEST(o.err == "twinmcs render: " + message + "\n");
            BOOST_TEST(o.out.empty());
        }
    }
    BOOST_TEST(!fs::exists(png));
    // With a matching ending, --format is accepted.
    BOOST_TEST(shell("twinmcs render scenarios/open.yaml --out '" + png + "' --format png").status == 0);
    BOOST_TEST(CliRunner::slurp(png).substr(0, 4) == "\x89PNG");
}

BOOST_AUTO_TEST_CASE(validate_says_when_a_valid_plan_does_not_reach_the_goal)
{
    const Scenario scenario = loadScenario("scenarios/open.yaml");
    const PairSpec &spec = scenario.pairs().front();
    const double miss = std::max((spec.start().i - spec.goal().i).norm(), (spec.start().j - spec.goal().j).norm());
    char distance[32];
    std::snprintf(distance, sizeof distance, "%.1f", miss);

    // The pair stays at its start: a valid plan, approximate.
    Plan plan = readPlanFile(openPlan());
    plan.status = PlanStatus::Approximate;
    plan.pairs.front().waypoints.resize(1);
    const std::string stays = scratch("stays.json");
    writePlanFile(plan, stays);
    Outcome o = shell("twinmcs validate scenarios/open.yaml '" + stays + "'");
    BOOST_TEST(o.status == 0, o.out << o.err);
    BOOST_TEST(o.out == stays + ": valid, but does not reach the goal: pair pair1 ends " + distance +
                            " px from its goal (goal_tolerance 2 px)\n");
    BOOST_TEST(o.err.empty());

    // No path at all.
    plan.status = PlanStatus::Timeout;
    plan.message = "no path within 10 s";
    plan.pairs.clear();
    plan.metrics.clear();
    const std::string none = scratch("timeout.json");
    writePlanFile(plan, none);
    o = shell("twinmcs validate scenarios/open.yaml '" + none + "'");
    BOOST_TEST(o.status == 0);
    BOOST_TEST(o.out == none + ": valid, but does not reach the goal: its status is timeout (no path within 10 s)\n");

    // An exact plan that reaches the goal is simply valid.
    o = shell("twinmcs validate scenarios/open.yaml '" + openPlan() + "'");
    BOOST_TEST(o.out == openPlan() + ": valid\n");
}

BOOST_AUTO_TEST_CASE(plans_carry_the_version_and_older_plans_still_validate)
{
    const std::string text = CliRunner::slurp(openPlan());
    BOOST_TEST(text.find("\"twinmcs_version\": \"" + version() + "\"") != std::string::npos, text);
    BOOST_TEST(readPlanFile(openPlan()).version == version());
    // A plan written before the key existed.
    const std::string golden = "tests/data/golden/paper-static-10.rrtconnect.seed7.json";
    BOOST_TEST(CliRunner::slurp(golden).find("twinmcs_version") == std::string::npos);
    const Outcome o = shell("twinmcs validate scenarios/paper-static-10.yaml " + golden);
    BOOST_TEST(o.status == 0, o.err);
    BOOST_TEST(o.out == golden + ": valid\n");
}

BOOST_AUTO_TEST_CASE(planner_names_in_any_case_and_the_listing_in_canonical_names)
{
    const std::string out = scratch("camel.json");
    const Outcome o = shell("twinmcs plan scenarios/open.yaml --planner RRTConnect --out '" + out + "'");
    BOOST_TEST_REQUIRE(o.status == 0, o.err);
    BOOST_TEST(readPlanFile(out).planner == "rrtconnect");

    const Outcome listing = shell("twinmcs planners");
    BOOST_TEST_REQUIRE(listing.status == 0);
    std::vector<std::string> names;
    std::istringstream lines(listing.out);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty() && line[0] != ' ')
            names.push_back(line.substr(0, line.find(' ')));
    std::vector<std::string> registered;
    for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
        registered.push_back(info.name);
    BOOST_TEST(names == registered, boost::test_tools::per_element());
    for (const std::string &name : names)
        BOOST_TEST(name == PlannerRegistry::builtIn().find(name).name);
}
