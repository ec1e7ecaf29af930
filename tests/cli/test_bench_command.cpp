// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE bench_command
#include <boost/test/unit_test.hpp>

#include "../RequiredTools.h"
#include "../TestScratch.h"
#include "../TestText.h"
#include "CliRunner.h"

#include <boost/filesystem.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace twinmcs;
namespace fs = boost::filesystem;

namespace
{
    using twinmcs::test::Scratch;

    const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);
    const std::string kScenarios = "--scenarios scenarios/paper-static-8.yaml scenarios/paper-static-10.yaml";

    // The CSV without the columns that depend on timing or on where the bench wrote.
    std::string withoutMeasurements(const std::string &csv)
    {
        const std::vector<std::string> rows = splitText(csv, '\n');
        const std::vector<std::string> header = splitText(rows.front(), ',');
        std::string out;
        for (const std::string &row : rows)
        {
            const std::vector<std::string> cells = splitText(row + ",", ',');
            for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i)
                if (header[i] != "planning_time" && header[i] != "wall_time" && header[i] != "memory_mb" &&
                    header[i] != "first_exact_time" && header[i] != "final_time" && header[i] != "log")
                    out += cells[i] + ",";
            out += "\n";
        }
        return out;
    }

    // Every file and folder under `directory`, relative to it, sorted.
    std::vector<std::string> treeOf(const std::string &directory)
    {
        std::vector<std::string> files;
        for (fs::recursive_directory_iterator it(directory), end; it != end; ++it)
            files.push_back(fs::relative(it->path(), directory).string());
        std::sort(files.begin(), files.end());
        return files;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(two_planners_two_seeds_two_scenarios)
{
    const CliRunner cli;
    const Scratch scratch("bench");
    const std::string out = scratch.file("out");
    const std::string args = "bench " + kScenarios + " --planners rrtconnect,twin-mcs --seeds 2 --time-limit 60 --out ";
    BOOST_TEST_REQUIRE(cli.run(args + "'" + out + "' --jobs 2", scratch.file("bench.txt")) == 0,
                       CliRunner::slurp(scratch.file("bench.txt")));
    // The progress bar off a terminal: one line per run here, the last complete.
    BOOST_TEST(CliRunner::slurp(scratch.file("bench.txt")).find("8/8 runs") != std::string::npos);

    // runs.csv: a header and the 8 runs in (scenario, planner, seed) order.
    const std::vector<std::string> rows = splitText(CliRunner::slurp(out + "/runs.csv"), '\n');
    BOOST_TEST_REQUIRE(rows.size() == 9u);
    const std::vector<std::string> header = splitText(rows[0], ',');
    const auto column = [&](const std::string &name) {
        const auto it = std::find(header.begin(), header.end(), name);
        BOOST_TEST_REQUIRE((it != header.end()), "no column " << name);
        return static_cast<std::size_t>(it - header.begin());
    };
    for (const std::string name : {"scenario", "planner", "seed", "status", "planning_time", "validated", "wall_time",
                                   "time_limit", "first_exact_time", "final_time", "pair1_path_length", "pair1_steps",
                                   "pair1_turns", "pair1_deviation", "pair1_performance", "pair2_path_length",
                                   "pair2_performance"})
        column(name);
    const std::vector<std::string> expected = {"paper-static-8,rrtconnect,1",  "paper-static-8,rrtconnect,2",
                                               "paper-static-8,twin-mcs,1",    "paper-static-8,twin-mcs,2",
                                               "paper-static-10,rrtconnect,1", "paper-static-10,rrtconnect,2",
                                               "paper-static-10,twin-mcs,1",   "paper-static-10,twin-mcs,2"};
    for (std::size_t r = 0; r < expected.size(); ++r)
    {
        const std::vector<std::string> cells = splitText(rows[r + 1], ',');
        BOOST_TEST(cells[column("scenario")] + "," + cells[column("planner")] + "," + cells[column("seed")] ==
                   expected[r]);
        BOOST_TEST(cells[column("status")] == "exact", rows[r + 1]);
        BOOST_TEST(cells[column("validated")] == "yes", rows[r + 1]);
        BOOST_TEST(cells[column("time_limit")] == "60");
        BOOST_TEST(!cells[column("pair2_steps")].empty());
        // Exact plans carry the times of their first exact and final paths, in that order, within planning.
        BOOST_TEST_REQUIRE(!cells[column("first_exact_time")].empty(), rows[r + 1]);
        BOOST_TEST_REQUIRE(!cells[column("final_time")].empty(), rows[r + 1]);
        const double firstExact = std::stod(cells[column("first_exact_time")]);
        const double finalTime = std::stod(cells[column("final_time")]);
        BOOST_TEST(firstExact >= 0.0, rows[r + 1]);
        BOOST_TEST(finalTime >= firstExact, rows[r + 1]);
        BOOST_TEST(finalTime <= std::stod(cells[column("planning_time")]), rows[r + 1]);
    }

    // report.md with the paper's tables, and the figures.
    const std::string report = CliRunner::slurp(out + "/report.md");
    BOOST_TEST(report.find("## Table 1: Number of turns") != std::string::npos);
    BOOST_TEST(report.find("## Table 2: Number of steps") != std::string::npos);
    BOOST_TEST(report.find("| ICFA (icfa) | not run (paper 9)") != std::string::npos);
    BOOST_TEST(report.find("| planning time (s) | first exact plan (s) | pair |") != std::string::npos);
    for (const std::string figure : {"fig01-path-static.png", "fig03-turns-static.png", "fig05-steps-static.png",
                                     "fig07-deviation-static.png", "fig09-performance-static.png"})
    {
        BOOST_TEST(CliRunner::slurp(out + "/" + figure).substr(0, 8) == kPngSignature, figure);
        BOOST_TEST(report.find("](" + figure + ")") != std::string::npos, figure);
    }
    BOOST_TEST(!fs::exists(out + "/fig02-path-dynamic.png"));
    // Every child's log is kept.
    BOOST_TEST(fs::exists(out + "/logs/paper-static-10__twin-mcs__seed2.log"));

    // benchmark.log: OMPL's format, which ompl_benchmark_statistics loads with every run.
    const std::string log = CliRunner::slurp(out + "/benchmark.log");
    BOOST_TEST(log.rfind("OMPL version 1.5.2\nExperiment twinmcs-bench\n", 0) == 0);
    const std::string statistics = omplBenchmarkStatistics();
    const std::string count =
        "python3 -c \"import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); print("
        "c.execute('select count(*) from runs').fetchone()[0], "
        "c.execute('select count(*) from experiments').fetchone()[0], "
        "c.execute('select count(*) from runs where solved = 1 and correct_solution = 1').fetchone()[0], "
        "c.execute('select count(*) from runs where final_time >= time_to_first_exact').fetchone()[0])\" ";
    const std::string db = scratch.file("bench.db");
    firstOutputLine(statistics + " '" + out + "/benchmark.log' -d '" + db + "'", scratch.file("load.txt"));
    BOOST_TEST(firstOutputLine(count + "'" + db + "'", scratch.file("count.txt")) == "8 1 8 8");
    // The per-scenario logs load together into one experiment per scenario.
    const std::string perScenario = scratch.file("experiments.db");
    firstOutputLine(statistics + " '" + out + "/experiments/paper-static-8.log' '" + out +
                        "/experiments/paper-static-10.log' -d '" + perScenario + "'",
                    scratch.file("load2.txt"));
    BOOST_TEST(firstOutputLine(count + "'" + perScenario + "'", scratch.file("count2.txt")) == "8 2 8 8");

    // The same bench with one job gives the same runs in the same order.
    const std::string serial = scratch.file("serial");
    BOOST_TEST_REQUIRE(cli.run(args + "'" + serial + "' --jobs 1") == 0);
    BOOST_TEST(withoutMeasurements(CliRunner::slurp(serial + "/runs.csv")) ==
               withoutMeasurements(CliRunner::slurp(out + "/runs.csv")));
}

BOOST_AUTO_TEST_CASE(bad_input_exits_2_and_writes_nothing)
{
    const CliRunner cli;
    const Scratch scratch("bench-bad");
    const std::string out = scratch.file("never");
    const std::string tail = " --out '" + out + "'";
    const std::vector<std::string> bad = {
        kScenarios + " --planners rrtconnect,nosuchplanner" + tail,
        "--scenarios scenarios/no-such-file.yaml --planners rrtconnect" + tail,
        "--scenarios tests/data/bad/bad-pair-name.yaml --planners rrtconnect" + tail,
        kScenarios + " --planners rrtconnect --seeds 0" + tail,
        kScenarios + " --planners rrtconnect --time-limit -1" + tail,
        kScenarios + " --planners rrtconnect --jobs 0" + tail,
        kScenarios + " --planners rrtconnect --param nosuchparameter=1" + tail,
        kScenarios + " --planners rrtconnect",
        "--planners rrtconnect" + tail};
    for (const std::string &args : bad)
    {
        const std::string message = scratch.file("message.txt");
        BOOST_TEST(cli.run("bench " + args, message) == 2, args);
        const std::string text = CliRunner::slurp(message);
        BOOST_TEST(text.rfind("twinmcs bench: ", 0) == 0, text);
        BOOST_TEST(std::count(text.begin(), text.end(), '\n') == 1, text);
        BOOST_TEST(!fs::exists(out), args);
    }
}

BOOST_AUTO_TEST_CASE(a_non_empty_out_is_refused_unless_forced_and_force_removes_only_the_benchs_files)
{
    const CliRunner cli;
    const Scratch scratch("bench-force");
    const std::string out = scratch.file("out"), message = scratch.file("message.txt");
    const std::string bench = "bench --scenarios scenarios/open.yaml --planners rrtconnect --time-limit 10 --out '" +
                              out + "'";
    BOOST_TEST_REQUIRE(cli.run(bench + " --seeds 2", message) == 0, CliRunner::slurp(message));
    std::ofstream(out + "/notes.md") << "mine";
    std::ofstream(out + "/logs/keep.txt") << "mine too";
    const std::vector<std::string> before = treeOf(out);
    BOOST_TEST_REQUIRE(std::count(before.begin(), before.end(), "plans/open__rrtconnect__seed2.json") == 1);

    // Refused, before any run: one line naming DIR and --force, exit 2, nothing changed.
    BOOST_TEST(cli.run(bench + " --seeds 1", message) == 2);
    const std::string refusal = CliRunner::slurp(message);
    BOOST_TEST(refusal == "twinmcs bench: --out '" + out +
                              "' is not empty; use --force to remove the files of an earlier bench from it first "
                              "(nothing else is removed)\n");
    BOOST_TEST(treeOf(out) == before, boost::test_tools::per_element());

    // Forced: the earlier bench's files go (no stale seed 2), the others stay. 15: the 13 of section 3 for two
    // runs, bench.json and journal.csv.
    BOOST_TEST_REQUIRE(cli.run(bench + " --seeds 1 --force", message) == 0, CliRunner::slurp(message));
    BOOST_TEST(CliRunner::slurp(message).find("--force: removed 15 file(s) of an earlier bench") != std::string::npos,
               CliRunner::slurp(message));
    BOOST_TEST(CliRunner::slurp(message).find("2 other entries left alone (nothing is removed that the bench does "
                                              "not write)") != std::string::npos,
               CliRunner::slurp(message));
    BOOST_TEST(CliRunner::slurp(out + "/notes.md") == "mine");
    BOOST_TEST(CliRunner::slurp(out + "/logs/keep.txt") == "mine too");
    BOOST_TEST(namesIn(out + "/plans") == std::vector<std::string>{"open__rrtconnect__seed1.json"},
               boost::test_tools::per_element());
    BOOST_TEST(namesIn(out + "/logs") == (std::vector<std::string>{"keep.txt", "open__rrtconnect__seed1.log"}),
               boost::test_tools::per_element());
    BOOST_TEST(splitText(CliRunner::slurp(out + "/runs.csv"), '\n').size() == 2u);
    // An empty folder is fine without --force.
    fs::create_directories(scratch.file("empty"));
    BOOST_TEST(cli.run("bench --scenarios scenarios/open.yaml --planners rrtconnect --seeds 1 --out '" +
                       scratch.file("empty") + "'") == 0);
}

BOOST_AUTO_TEST_CASE(planner_lists_are_trimmed_and_resolved_to_the_registered_names)
{
    const CliRunner cli;
    const Scratch scratch("bench-planners");
    const std::string message = scratch.file("message.txt");
    const std::string head = "bench --scenarios scenarios/open.yaml --time-limit 10 ";
    const std::string out = scratch.file("out");
    BOOST_TEST_REQUIRE(cli.run(head + "--seeds 1 --planners ' RRTConnect, CS ' --out '" + out + "'", message) == 0,
                       CliRunner::slurp(message));
    const std::vector<std::string> rows = splitText(CliRunner::slurp(out + "/runs.csv"), '\n');
    BOOST_TEST_REQUIRE(rows.size() == 3u);
    BOOST_TEST(splitText(rows[1], ',')[4] == "rrtconnect");
    BOOST_TEST(splitText(rows[2], ',')[4] == "cs");
    BOOST_TEST(fs::exists(out + "/plans/open__rrtconnect__seed1.json"));
    BOOST_TEST(CliRunner::slurp(out + "/report.md").find("| rrtconnect |") != std::string::npos);
    // Unquoted, "rrtconnect, cs" is two words; they read as one list.
    const std::string unquoted = scratch.file("unquoted");
    BOOST_TEST(cli.run(head + "--seeds 1 --planners rrtconnect, cs --out '" + unquoted + "'", message) == 0,
               CliRunner::slurp(message));
    BOOST_TEST(splitText(CliRunner::slurp(unquoted + "/runs.csv"), '\n').size() == 3u);

    // Refused with one line and nothing written.
    const std::string never = scratch.file("never");
    const std::vector<std::pair<std::string, std::string>> refused = {
        {"--planners rrtconnect,RRTConnect", "--planners names 'rrtconnect' twice (as 'rrtconnect' and 'RRTConnect')"},
        {"--planners 'cs, cs'", "--planners names 'cs' twice"},
        {"--planners rrtconnect,nosuchplanner", "unknown planner 'nosuchplanner'; known planners: "},
        {"--planners 'rrtconnect,,cs'", "--planners has an empty name in 'rrtconnect,,cs'"},
        {"--planners rrtconnect --seeds -3", "--seeds must be 1 to 1000000, got '-3'"},
        {"--planners rrtconnect --jobs -2", "--jobs must be 1 to 1024, got '-2'"},
        {"--planners rrtconnect --param ' RRTConnect:nosuchkey=1'", "nosuchkey"},
        {"--planners rrtconnect --param rrt:range=5", "names planner 'rrt', which is not in --planners"}};
    for (const auto &[args, expected] : refused)
    {
        BOOST_TEST(cli.run(head + args + " --out '" + never + "'", message) == 2, args);
        const std::string text = CliRunner::slurp(message);
        BOOST_TEST(text.rfind("twinmcs bench: ", 0) == 0, text);
        BOOST_TEST(text.find(expected) != std::string::npos, args << ": " << text);
        BOOST_TEST(std::count(text.begin(), text.end(), '\n') == 1, text);
        BOOST_TEST(!fs::exists(never), args);
    }
}

BOOST_AUTO_TEST_CASE(help_shows_the_whole_usage)
{
    const CliRunner cli;
    const Scratch scratch("bench-help");
    BOOST_TEST_REQUIRE(cli.run("bench --help", scratch.file("help.txt")) == 0);
    const std::string help = CliRunner::slurp(scratch.file("help.txt"));
    BOOST_TEST(help.rfind("Usage: twinmcs bench --scenarios FILE... --planners NAME,NAME...", 0) == 0, help);
    for (const std::string option : {"--scenarios", "--planners", "--seeds", "--time-limit", "--jobs", "--out",
                                     "--force", "--param", "--iterations", "--memory-limit", "--kill-after", "--help"})
        BOOST_TEST(help.find(option) != std::string::npos, option);
    BOOST_TEST(help.find("130 after SIGINT, 143 after SIGTERM") != std::string::npos);
}
