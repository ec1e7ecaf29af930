// SPDX-License-Identifier: BSD-3-Clause
// Sharded, resumed and merged benches (docs/cluster.md, FORMATS.md section 4) through the built tool.
#define BOOST_TEST_MODULE bench_sweeps
#include <boost/test/unit_test.hpp>

#include "../RequiredTools.h"
#include "../TestScratch.h"
#include "../TestText.h"
#include "CliRunner.h"

#include <boost/filesystem.hpp>

#include <algorithm>
#include <fstream>
#include <set>
#include <string>
#include <vector>

using namespace twinmcs;
namespace fs = boost::filesystem;

namespace
{
    using twinmcs::test::Scratch;

    // 2 scenarios x 2 planners x 2 seeds (4, 5): plans that do not depend on the clock (found well within 60 s).
    const std::string kMatrix = "--scenarios scenarios/open.yaml scenarios/paper-static-8.yaml --planners "
                                "rrtconnect,twin-mcs --seeds 2 --seed-offset 3 --time-limit 60";

    // The run ids of a runs.csv, in its order.
    std::vector<std::string> runsOf(const std::string &folder)
    {
        std::vector<std::string> ids;
        const std::vector<std::string> rows = splitText(CliRunner::slurp(folder + "/runs.csv"), '\n');
        for (std::size_t r = 1; r < rows.size(); ++r)
        {
            const std::vector<std::string> cells = splitText(rows[r], ',');
            ids.push_back(cells[0] + "__" + cells[4] + "__seed" + cells[5]);
        }
        return ids;
    }

    std::vector<std::string> treeOf(const std::string &directory)
    {
        std::vector<std::string> files;
        for (fs::recursive_directory_iterator it(directory), end; it != end; ++it)
            files.push_back(fs::relative(it->path(), directory).string() + " " +
                            (fs::is_regular_file(it->path()) ? CliRunner::slurp(it->path().string()) : ""));
        std::sort(files.begin(), files.end());
        return files;
    }

    int compareBench(const std::string &a, const std::string &b, const std::string &log)
    {
        const int status =
            std::system(("/usr/bin/python3 scripts/compare-bench.py '" + a + "' '" + b + "' > '" + log + "' 2>&1").c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(three_shards_are_the_matrix_and_their_merge_is_the_unsharded_bench)
{
    const CliRunner cli;
    const Scratch scratch("sweep");
    const std::string whole = scratch.file("whole"), log = scratch.file("log.txt");
    BOOST_TEST_REQUIRE(cli.run("bench " + kMatrix + " --out '" + whole + "'", log) == 0, CliRunner::slurp(log));
    const std::vector<std::string> all = runsOf(whole);
    BOOST_TEST_REQUIRE(all.size() == 8u);
    BOOST_TEST(all.front() == "open__rrtconnect__seed4");
    BOOST_TEST(all.back() == "paper-static-8__twin-mcs__seed5");

    std::vector<std::string> shards, seen;
    for (int k = 1; k <= 3; ++k)
    {
        shards.push_back(scratch.file("shard-" + std::to_string(k)));
        BOOST_TEST_REQUIRE(cli.run("bench " + kMatrix + " --shard " + std::to_string(k) + "/3 --out '" + shards.back() +
                                       "'",
                                   log) == 0,
                           CliRunner::slurp(log));
        const std::vector<std::string> mine = runsOf(shards.back());
        BOOST_TEST(!mine.empty());
        // In matrix order.
        for (std::size_t i = 1; i < mine.size(); ++i)
            BOOST_TEST((std::find(all.begin(), all.end(), mine[i - 1]) < std::find(all.begin(), all.end(), mine[i])));
        seen.insert(seen.end(), mine.begin(), mine.end());
    }
    // Disjoint, and together the matrix.
    BOOST_TEST(std::set<std::string>(seen.begin(), seen.end()).size() == seen.size());
    std::sort(seen.begin(), seen.end());
    std::vector<std::string> sorted = all;
    std::sort(sorted.begin(), sorted.end());
    BOOST_TEST(seen == sorted, boost::test_tools::per_element());
    // The same shard again is the same runs.
    BOOST_TEST_REQUIRE(cli.run("bench " + kMatrix + " --shard 2/3 --out '" + scratch.file("again") + "'", log) == 0);
    BOOST_TEST(runsOf(scratch.file("again")) == runsOf(shards[1]), boost::test_tools::per_element());

    const std::string merged = scratch.file("merged");
    BOOST_TEST_REQUIRE(cli.run("bench-merge '" + shards[0] + "' '" + shards[1] + "' '" + shards[2] + "' --out '" +
                                   merged + "'",
                               log) == 0,
                       CliRunner::slurp(log));
    BOOST_TEST(runsOf(merged) == all, boost::test_tools::per_element());
    BOOST_TEST(compareBench(merged, whole, log) == 0, CliRunner::slurp(log));
    // The command shown is the unsharded bench's into the merged folder.
    BOOST_TEST(CliRunner::slurp(merged + "/report.md").find("Command: `twinmcs bench " + kMatrix + " --out " + merged +
                                                            "`") != std::string::npos);
    BOOST_TEST(CliRunner::slurp(merged + "/benchmark.log").find("\n4 is the random seed\n") != std::string::npos);
    for (const std::string &id : all)
    {
        BOOST_TEST(fs::exists(merged + "/plans/" + id + ".json"), id);
        BOOST_TEST(fs::exists(merged + "/logs/" + id + ".log"), id);
    }
    // ompl_benchmark_statistics loads every run of the merged log and of the per-scenario logs.
    const std::string count = "python3 -c \"import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); "
                              "print(c.execute('select count(*) from runs').fetchone()[0])\" ";
    const std::string db = scratch.file("merged.db"), perScenario = scratch.file("experiments.db");
    firstOutputLine(omplBenchmarkStatistics() + " '" + merged + "/benchmark.log' -d '" + db + "'", scratch.file("l1"));
    BOOST_TEST(firstOutputLine(count + "'" + db + "'", scratch.file("c1")) == "8");
    firstOutputLine(omplBenchmarkStatistics() + " '" + merged + "/experiments/open.log' '" + merged +
                        "/experiments/paper-static-8.log' -d '" + perScenario + "'",
                    scratch.file("l2"));
    BOOST_TEST(firstOutputLine(count + "'" + perScenario + "'", scratch.file("c2")) == "8");
}

BOOST_AUTO_TEST_CASE(a_resumed_bench_makes_only_the_runs_its_journal_lacks)
{
    const CliRunner cli;
    const Scratch scratch("resume");
    const std::string out = scratch.file("out"), log = scratch.file("log.txt");
    const std::string bench = "bench --scenarios scenarios/open.yaml --planners rrtconnect --seeds 4 --time-limit 60 "
                              "--out '" + out + "'";
    BOOST_TEST_REQUIRE(cli.run(bench, log) == 0, CliRunner::slurp(log));
    const std::string before = CliRunner::slurp(out + "/runs.csv");
    // As if the bench had been killed outright after two runs, in the middle of writing the third's row.
    const std::vector<std::string> rows = splitText(CliRunner::slurp(out + "/journal.csv"), '\n');
    BOOST_TEST_REQUIRE(rows.size() >= 5u);
    std::ofstream(out + "/journal.csv") << rows[0] << "\n" << rows[1] << "\n" << rows[2] << "\n" << rows[3].substr(0, 20);
    fs::remove(out + "/runs.csv");
    fs::remove(out + "/plans/open__rrtconnect__seed3.json");
    const std::string kept = CliRunner::slurp(out + "/plans/open__rrtconnect__seed1.json");
    std::ofstream(out + "/plans/open__rrtconnect__seed1.json", std::ios::app) << " ";

    BOOST_TEST_REQUIRE(cli.run(bench + " --resume", log) == 0, CliRunner::slurp(log));
    BOOST_TEST(CliRunner::slurp(log).find("--resume: 2 of the 4 runs in '" + out + "' are finished; making the other 2") !=
                   std::string::npos,
               CliRunner::slurp(log));
    // The finished runs were not made again (the changed plan stays), the others were.
    BOOST_TEST(CliRunner::slurp(out + "/plans/open__rrtconnect__seed1.json") == kept + " ");
    BOOST_TEST(fs::exists(out + "/plans/open__rrtconnect__seed3.json"));
    BOOST_TEST(runsOf(out) == (std::vector<std::string>{"open__rrtconnect__seed1", "open__rrtconnect__seed2",
                                                        "open__rrtconnect__seed3", "open__rrtconnect__seed4"}),
               boost::test_tools::per_element());
    BOOST_TEST(splitText(CliRunner::slurp(out + "/journal.csv"), '\n').size() == 5u);
    // The kept runs' rows are the earlier bench's, to the byte.
    const std::vector<std::string> now = splitText(CliRunner::slurp(out + "/runs.csv"), '\n');
    const std::vector<std::string> earlier = splitText(before, '\n');
    BOOST_TEST(now[1] == earlier[1]);
    BOOST_TEST(now[2] == earlier[2]);
    // Resuming a finished bench makes nothing.
    BOOST_TEST_REQUIRE(cli.run(bench + " --resume", log) == 0, CliRunner::slurp(log));
    BOOST_TEST(CliRunner::slurp(log).find("4 of the 4 runs") != std::string::npos, CliRunner::slurp(log));
}

BOOST_AUTO_TEST_CASE(resume_refuses_another_matrix_shard_or_a_folder_without_manifest)
{
    const CliRunner cli;
    const Scratch scratch("resume-refused");
    const std::string out = scratch.file("out"), log = scratch.file("log.txt");
    const std::string bench = "bench --scenarios scenarios/open.yaml --planners rrtconnect --out '" + out + "'";
    BOOST_TEST_REQUIRE(cli.run(bench + " --seeds 2 --time-limit 60", log) == 0, CliRunner::slurp(log));
    const std::vector<std::string> tree = treeOf(out);
    const std::vector<std::pair<std::string, std::string>> refused = {
        {" --seeds 2 --time-limit 30 --resume", "its run matrix differs (time_limit is 30 here and 60 there"},
        {" --seeds 3 --time-limit 60 --resume", "its run matrix differs (seeds is 3 here and 2 there"},
        {" --seeds 2 --time-limit 60 --shard 1/2 --resume", "it holds shard 1/1, not 1/2"},
        {" --seeds 2 --time-limit 60 --resume --force", "--resume keeps the runs of --out and --force removes them"}};
    for (const auto &[args, message] : refused)
    {
        BOOST_TEST(cli.run(bench + args, log) == 2, args);
        const std::string text = CliRunner::slurp(log);
        BOOST_TEST(text.find(message) != std::string::npos, text);
        BOOST_TEST(std::count(text.begin(), text.end(), '\n') == 1, text);
        BOOST_TEST(treeOf(out) == tree, args);
    }
    fs::remove(out + "/bench.json");
    BOOST_TEST(cli.run(bench + " --seeds 2 --time-limit 60 --resume", log) == 2);
    BOOST_TEST(CliRunner::slurp(log).find("holds files of a bench but no bench.json") != std::string::npos,
               CliRunner::slurp(log));
    // A new folder is simply started.
    BOOST_TEST(cli.run(bench.substr(0, bench.find("--out")) + "--seeds 2 --time-limit 60 --resume --out '" +
                           scratch.file("new") + "'",
                       log) == 0,
               CliRunner::slurp(log));
}

BOOST_AUTO_TEST_CASE(overlapping_missing_or_inconsistent_shards_are_refused_naming_the_run)
{
    const CliRunner cli;
    const Scratch scratch("merge-refused");
    const std::string log = scratch.file("log.txt"), merged = scratch.file("merged");
    const std::string matrix = "bench --scenarios scenarios/open.yaml --planners rrtconnect --seeds 3 --time-limit 60";
    const auto shard = [&](const std::string &k, const std::string &name, const std::string &extra) {
        const std::string dir = scratch.file(name);
        BOOST_TEST_REQUIRE(cli.run(matrix + extra + " --shard " + k + "/2 --out '" + dir + "'", log) == 0,
                           CliRunner::slurp(log));
        return "'" + dir + "'";
    };
    const std::string one = shard("1", "one", ""), two = shard("2", "two", ""),
                      other = shard("2", "other", " --kill-after 90");
    const std::vector<std::pair<std::string, std::string>> refused = {
        {one + " " + one, "run open__rrtconnect__seed1 is in both"},
        {one, "run open__rrtconnect__seed2 of the matrix is in none of the shards (no shard folder given holds shard 2/2)"},
        {one + " " + other, "are of different run matrices: kill_after is 0 in '" + scratch.file("one") + "' and 90 in '" +
                                     scratch.file("other") + "'"},
        {one + " " + scratch.file("nothing"), "has no bench.json: it is not the folder of a bench"}};
    for (const auto &[args, message] : refused)
    {
        BOOST_TEST(cli.run("bench-merge " + args + " --out '" + merged + "'", log) == 2, args);
        const std::string text = CliRunner::slurp(log);
        BOOST_TEST(text.find(message) != std::string::npos, text);
        BOOST_TEST(std::count(text.begin(), text.end(), '\n') == 1, text);
        BOOST_TEST(!fs::exists(merged), args);
    }
    BOOST_TEST(cli.run("bench-merge " + two + " " + one + " --out '" + merged + "'", log) == 0, CliRunner::slurp(log));
    BOOST_TEST(runsOf(merged) == (std::vector<std::string>{"open__rrtconnect__seed1", "open__rrtconnect__seed2",
                                                           "open__rrtconnect__seed3"}),
               boost::test_tools::per_element());
}
