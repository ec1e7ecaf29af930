// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_bench_benchmark_log_writer
#include <boost/test/unit_test.hpp>

#include "../RequiredTools.h"
#include "BenchTestSupport.h"

#include <twinmcs/bench/BenchmarkLogWriter.h>

#include <ompl/util/Exception.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace twinmcs;

namespace
{
    const TestScenario kStatic8{"paper-static-8", 8, false};
    const TestScenario kStatic10{"paper-static-10", 10, false};

    BenchmarkLogHeader testHeader()
    {
        BenchmarkLogHeader header;
        header.omplVersion = "1.5.2";
        header.host = "testhost";
        header.cpuInfo = "Model name: test CPU";
        header.startTime = "2024-01-02 03:04:05";
        header.timeLimit = 5.0;
        header.memoryLimitMb = 4096.0;
        header.runCount = 2;
        header.setup = "two scenarios\nthree planners";
        return header;
    }

    std::vector<PlannerConfig> testConfigs()
    {
        std::vector<PlannerConfig> configs;
        for (const std::string scenario : {"paper-static-8", "paper-static-10"})
        {
            configs.push_back({scenario, "rrtconnect", {{"range", "291.4"}, {"intermediate_states", "0"}}, false});
            configs.push_back({scenario, "twin-mcs", {{"nests", "25"}}, true});
        }
        return configs;
    }

    std::vector<RunRecord> testRuns()
    {
        return {withTimes(makeRecord(kStatic8, "rrtconnect", 1, RunStatus::Exact,
                                     {pairOf("pair1", 100.0, 5, 2, 1.0), pairOf("pair2", 110.0, 6, 3, 2.0)}, 0.25),
                          0.125, 0.1875),
                makeRecord(kStatic8, "rrtconnect", 2, RunStatus::Crash, {}, 0.5),
                makeRecord(kStatic8, "twin-mcs", 1, RunStatus::Approximate,
                           {pairOf("pair1", 300.0, 30, 12, 9.0), pairOf("pair2", 310.0, 31, 11, 8.0)}, 1.5),
                makeRecord(kStatic8, "twin-mcs", 2, RunStatus::Timeout, {}, 5.0),
                makeRecord(kStatic10, "rrtconnect", 1, RunStatus::Exact,
                           {pairOf("pair1", 100.0, 5, 2, 1.0), pairOf("pair2", 110.0, 6, 3, 2.0)}, 0.25)};
    }

    // The runs on paper-static-8.
    std::vector<RunRecord> firstScenarioRuns()
    {
        std::vector<RunRecord> runs = testRuns();
        runs.pop_back();
        return runs;
    }

    std::vector<std::string> lines(const std::string &text)
    {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }

    std::size_t indexOf(const std::vector<std::string> &text, const std::string &line, std::size_t from = 0)
    {
        for (std::size_t i = from; i < text.size(); ++i)
            if (text[i] == line)
                return i;
        BOOST_FAIL("no line '" + line + "'");
        return 0;
    }

    std::size_t countOf(const std::string &line, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t at = line.find(what); at != std::string::npos; at = line.find(what, at + what.size()))
            ++n;
        return n;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_header_follows_ompls_layout)
{
    const BenchmarkLogWriter writer(testHeader(), testConfigs());
    const std::vector<std::string> text =
        lines(writer.experiment("paper-static-8", firstScenarioRuns(), {{"obstacles INTEGER", "8"}}));
    BOOST_TEST_REQUIRE(text.size() > 25u);
    BOOST_TEST(text[0] == "OMPL version 1.5.2");
    BOOST_TEST(text[1] == "Experiment paper-static-8");
    BOOST_TEST(text[2] == "1 experiment properties");
    BOOST_TEST(text[3] == "obstacles INTEGER = 8");
    BOOST_TEST(text[4] == "Running on testhost");
    BOOST_TEST(text[5] == "Starting at 2024-01-02 03:04:05");
    BOOST_TEST(text[6] == "<<<|");
    BOOST_TEST(text[7] == "two scenarios");
    BOOST_TEST(text[8] == "three planners");
    BOOST_TEST(text[9] == "|>>>");
    BOOST_TEST(text[10] == "<<<|");
    BOOST_TEST(text[11] == "Model name: test CPU");
    BOOST_TEST(text[12] == "|>>>");
    BOOST_TEST(text[13] == "1 is the random seed");
    BOOST_TEST(text[14] == "5 seconds per run");
    BOOST_TEST(text[15] == "4096 MB per run");
    BOOST_TEST(text[16] == "2 runs per planner");
    // The wall times of the four runs: 0.45 + 0.7 + 1.7 + 5.2.
    BOOST_TEST(text[17].find(" seconds spent to collect the data") != std::string::npos);
    BOOST_TEST(std::stod(text[17]) == 8.05, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(text[18] == "1 enum type");
    BOOST_TEST(text[19] == "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
                           "Approximate solution|Exact solution|Crash|Unknown status");
    BOOST_TEST(text[20] == "2 planners");
    BOOST_TEST(text[21] == "geometric_rrtconnect");
    BOOST_TEST(text[22] == "2 common properties");
    BOOST_TEST(text[23] == "intermediate_states = 0");
    BOOST_TEST(text[24] == "range = 291.4");
}

BOOST_AUTO_TEST_CASE(each_planner_block_lists_its_properties_and_one_line_per_run)
{
    const BenchmarkLogWriter writer(testHeader(), testConfigs());
    const std::vector<std::string> text = lines(writer.experiment("e", firstScenarioRuns()));
    for (const std::string planner : {"geometric_rrtconnect", "geometric_twin-mcs"})
    {
        const std::size_t block = indexOf(text, planner);
        const std::size_t common = std::stoul(text[block + 1]);
        const std::size_t propertiesAt = block + 2 + common;
        BOOST_TEST_REQUIRE(text[propertiesAt].find(" properties for each run") != std::string::npos);
        const std::size_t count = std::stoul(text[propertiesAt]);
        std::vector<std::string> names(text.begin() + propertiesAt + 1, text.begin() + propertiesAt + 1 + count);
        BOOST_TEST(std::is_sorted(names.begin(), names.end()));
        for (const std::string name :
             {"time REAL", "memory REAL", "status ENUM", "solved BOOLEAN", "approximate solution BOOLEAN",
              "solution length REAL", "correct solution BOOLEAN", "seed INTEGER", "wall time REAL",
              "time to first exact REAL", "final time REAL",
              "pair 1 path length REAL", "pair 1 steps INTEGER", "pair 1 turns INTEGER", "pair 1 deviation REAL",
              "pair 1 performance REAL", "pair 2 performance REAL"})
            BOOST_TEST((std::find(names.begin(), names.end(), name) != names.end()), planner << ": " << name);
        const bool fitness = std::find(names.begin(), names.end(), "fitness evaluations INTEGER") != names.end();
        BOOST_TEST(fitness == (planner == std::string("geometric_twin-mcs")));

        const std::size_t runsAt = propertiesAt + 1 + count;
        BOOST_TEST(text[runsAt] == "2 runs");
        for (std::size_t r = 0; r < 2; ++r)
        {
            const std::string &run = text[runsAt + 1 + r];
            BOOST_TEST(countOf(run, "; ") == count, run);
            BOOST_TEST(run.substr(run.size() - 2) == "; ");
        }
        BOOST_TEST(text[runsAt + 3] == ".");

        const auto cell = [&](std::size_t run, const std::string &name) {
            const std::size_t column = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
            std::string line = text[runsAt + 1 + run];
            for (std::size_t c = 0; c < column; ++c)
                line = line.substr(line.find("; ") + 2);
            return line.substr(0, line.find("; "));
        };
        if (planner == std::string("geometric_rrtconnect"))
        {
            BOOST_TEST(cell(0, "status ENUM") == "6");  // EXACT_SOLUTION
            BOOST_TEST(cell(0, "solved BOOLEAN") == "1");
            BOOST_TEST(cell(0, "approximate solution BOOLEAN") == "0");
            BOOST_TEST(cell(0, "correct solution BOOLEAN") == "1");
            BOOST_TEST(cell(0, "time REAL") == "0.25");
            BOOST_TEST(cell(0, "seed INTEGER") == "1");
            BOOST_TEST(cell(0, "solution length REAL") == "210");
            BOOST_TEST(cell(0, "pair 2 steps INTEGER") == "6");
            BOOST_TEST(cell(0, "pair 1 performance REAL") == "119");
            BOOST_TEST(cell(0, "time to first exact REAL") == "0.125");
            BOOST_TEST(cell(0, "final time REAL") == "0.1875");
            BOOST_TEST(cell(1, "status ENUM") == "7");  // CRASH
            BOOST_TEST(cell(1, "solved BOOLEAN") == "0");
            BOOST_TEST(cell(1, "approximate solution BOOLEAN") == "");
            BOOST_TEST(cell(1, "pair 1 path length REAL") == "");
            BOOST_TEST(cell(1, "time to first exact REAL") == "");
            BOOST_TEST(cell(1, "final time REAL") == "");
        }
        else
        {
            BOOST_TEST(cell(0, "status ENUM") == "5");  // APPROXIMATE_SOLUTION
            BOOST_TEST(cell(0, "approximate solution BOOLEAN") == "1");
            BOOST_TEST(cell(0, "fitness evaluations INTEGER") == "");
            BOOST_TEST(cell(0, "time to first exact REAL") == "");
            BOOST_TEST(cell(0, "final time REAL") == "");
            BOOST_TEST(cell(1, "status ENUM") == "4");  // TIMEOUT
        }
    }
}

BOOST_AUTO_TEST_CASE(several_scenarios_in_one_experiment_name_their_blocks)
{
    const BenchmarkLogWriter writer(testHeader(), testConfigs());
    const std::vector<std::string> text = lines(writer.experiment("all", testRuns()));
    BOOST_TEST(text[indexOf(text, "3 planners")] == "3 planners");
    indexOf(text, "geometric_rrtconnect@paper-static-8");
    indexOf(text, "geometric_twin-mcs@paper-static-8");
    const std::size_t last = indexOf(text, "geometric_rrtconnect@paper-static-10");
    BOOST_TEST(text[indexOf(text, "1 runs", last)] == "1 runs");
}

BOOST_AUTO_TEST_CASE(bad_headers_and_experiments_are_refused)
{
    BenchmarkLogHeader spaced = testHeader();
    spaced.host = "two words";
    BOOST_CHECK_THROW(BenchmarkLogWriter(spaced, testConfigs()), ompl::Exception);
    BenchmarkLogHeader noVersion = testHeader();
    noVersion.omplVersion.clear();
    BOOST_CHECK_THROW(BenchmarkLogWriter(noVersion, testConfigs()), ompl::Exception);
    BenchmarkLogHeader marker = testHeader();
    marker.setup = "fine\n|>>> not fine\n";
    BOOST_CHECK_THROW(BenchmarkLogWriter(marker, testConfigs()), ompl::Exception);
    BenchmarkLogHeader noLimit = testHeader();
    noLimit.timeLimit = 0.0;
    BOOST_CHECK_THROW(BenchmarkLogWriter(noLimit, testConfigs()), ompl::Exception);

    const BenchmarkLogWriter writer(testHeader(), testConfigs());
    BOOST_CHECK_THROW(writer.experiment("two words", testRuns()), ompl::Exception);
    BOOST_CHECK_THROW(writer.experiment("e", {}), ompl::Exception);
    BOOST_CHECK_THROW(writer.experiment("e", testRuns(), {{"no_type", "1"}}), ompl::Exception);
    BOOST_CHECK_THROW(writer.experiment("e", {makeRecord(kStatic8, "prm", 1, RunStatus::Exact, {})}), ompl::Exception);
}

BOOST_AUTO_TEST_CASE(this_machines_header_names_ompl_1_5_2)
{
    const BenchmarkLogHeader header = BenchmarkLogHeader::forThisMachine();
    BOOST_TEST(header.omplVersion == "1.5.2");
    BOOST_TEST(!header.host.empty());
    BOOST_TEST(header.startTime.size() == 19u);
}

BOOST_AUTO_TEST_CASE(ompl_benchmark_statistics_loads_every_run)
{
    const std::string statistics = omplBenchmarkStatistics();
    const TempDir dir("bench-log");
    {
        std::ofstream(dir.file("benchmark.log")) << BenchmarkLogWriter(testHeader(), testConfigs()).experiment("all", testRuns());
    }
    const std::string db = dir.file("out.db");
    const std::string load = statistics + " '" + dir.file("benchmark.log") + "' -d '" + db + "' > '" +
                             dir.file("load.txt") + "' 2>&1";
    BOOST_TEST_REQUIRE(std::system(load.c_str()) == 0);
    const std::string query =
        "python3 -c \"import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); "
        "print(c.execute('select count(*) from runs').fetchone()[0], "
        "c.execute('select count(*) from runs where pair_1_steps is null').fetchone()[0], "
        "c.execute('select count(*) from plannerConfigs').fetchone()[0], "
        "c.execute('select version from experiments').fetchone()[0], "
        "c.execute('select count(*) from runs where time_to_first_exact is not null').fetchone()[0], "
        "c.execute('select sum(final_time) from runs').fetchone()[0])\" '" +
        db + "' > '" + dir.file("query.txt") + "'";
    BOOST_TEST_REQUIRE(std::system(query.c_str()) == 0);
    std::ifstream in(dir.file("query.txt"));
    std::string result;
    std::getline(in, result);
    // 5 runs, of which the crash and the timeout have no pair figures; 3 planner blocks; one run with the times.
    BOOST_TEST(result == "5 2 3 OMPL 1.5.2 1 0.1875");
}

BOOST_AUTO_TEST_CASE(the_twinmcs_version_and_an_interruption_are_experiment_properties)
{
    BenchmarkLogHeader header = testHeader();
    header.twinmcsVersion = "1.2.3";
    header.interruptedBy = SIGINT;
    const BenchmarkLogWriter writer(header, testConfigs());
    const std::vector<std::string> text =
        lines(writer.experiment("e", firstScenarioRuns(), {{"obstacles INTEGER", "8"}}));
    BOOST_TEST(text[0] == "OMPL version 1.5.2");
    BOOST_TEST(text[2] == "3 experiment properties");
    BOOST_TEST(text[3] == "twinmcs_version TEXT = 1.2.3");
    BOOST_TEST(text[4] == "interrupted_by TEXT = SIGINT");
    BOOST_TEST(text[5] == "obstacles INTEGER = 8");
    BOOST_TEST(text[8] == "<<<|");
    BOOST_TEST(text[9].rfind("INCOMPLETE: the bench was interrupted by SIGINT", 0) == 0, text[9]);
    BOOST_TEST(text[9].find("holds the 4 run(s)") != std::string::npos, text[9]);
    BOOST_TEST(text[10] == "two scenarios");

    // The header's properties are its own; a bad version is refused.
    BOOST_CHECK_THROW(writer.experiment("e", testRuns(), {{"twinmcs_version TEXT", "9"}}), ompl::Exception);
    BOOST_CHECK_THROW(writer.experiment("e", testRuns(), {{"interrupted_by TEXT", "SIGHUP"}}), ompl::Exception);
    BenchmarkLogHeader spaced = testHeader();
    spaced.twinmcsVersion = "1.2 beta";
    BOOST_CHECK_THROW(BenchmarkLogWriter(spaced, testConfigs()), ompl::Exception);
    BOOST_TEST(!BenchmarkLogHeader::forThisMachine().twinmcsVersion.empty());
}

BOOST_AUTO_TEST_CASE(ompl_benchmark_statistics_reads_the_twinmcs_version)
{
    const std::string statistics = omplBenchmarkStatistics();
    const TempDir dir("bench-log");
    BenchmarkLogHeader header = testHeader();
    header.twinmcsVersion = "1.2.3";
    header.interruptedBy = SIGTERM;
    {
        const BenchmarkLogWriter writer(header, testConfigs());
        std::ofstream(dir.file("benchmark.log")) << writer.experiment("all", testRuns());
    }
    const std::string db = dir.file("out.db");
    const std::string load = statistics + " '" + dir.file("benchmark.log") + "' -d '" + db + "' > '" +
                             dir.file("load.txt") + "' 2>&1";
    BOOST_TEST_REQUIRE(std::system(load.c_str()) == 0);
    const std::string query = "python3 -c \"import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); "
                              "print(*c.execute('select version, twinmcs_version, interrupted_by, "
                              "substr(setup, 1, 11), (select count(*) from runs) from experiments').fetchone())\" '" +
                              db + "' > '" + dir.file("query.txt") + "'";
    BOOST_TEST_REQUIRE(std::system(query.c_str()) == 0);
    std::ifstream in(dir.file("query.txt"));
    std::string result;
    std::getline(in, result);
    BOOST_TEST(result == "OMPL 1.5.2 1.2.3 SIGTERM INCOMPLETE: 5");
}
