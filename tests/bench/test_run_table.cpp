// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_bench_run_table
#include <boost/test/unit_test.hpp>

#include "BenchTestSupport.h"

#include <twinmcs/bench/RunTable.h>

#include <ompl/util/Exception.h>

#include <limits>
#include <sstream>
#include <string>

using namespace twinmcs;

namespace
{
    const TestScenario kStatic8{"paper-static-8", 8, false};

    std::vector<std::string> lines(const std::string &text)
    {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }

    // Splits a CSV line without quoted commas.
    std::vector<std::string> cells(const std::string &line)
    {
        std::vector<std::string> out;
        std::string cell;
        for (const char c : line)
        {
            if (c == ',')
            {
                out.push_back(cell);
                cell.clear();
            }
            else
                cell += c;
        }
        out.push_back(cell);
        return out;
    }

    std::size_t columnOf(const std::vector<std::string> &header, const std::string &name)
    {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name)
                return i;
        BOOST_FAIL("no column " + name);
        return 0;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(columns_hold_the_required_fields_and_one_group_per_pair)
{
    const RunTable table({makeRecord(kStatic8, "twin-mcs", 1, RunStatus::Exact,
                                     {pairOf("pair1", 100.0, 10, 4, 5.0), pairOf("pair2", 120.0, 12, 6, 7.5)})});
    BOOST_TEST(table.pairColumnGroups() == 2u);
    const std::vector<std::string> header = table.columns();
    for (const std::string name :
         {"scenario", "planner", "seed", "status", "validated", "planning_time", "wall_time", "time_limit",
          "fitness_evaluations", "first_exact_time", "final_time", "pair1_name", "pair1_path_length", "pair1_steps",
          "pair1_turns", "pair1_deviation", "pair1_performance", "pair2_path_length", "pair2_performance", "message",
          "log"})
        columnOf(header, name);
    BOOST_TEST(header.front() == "scenario");
}

BOOST_AUTO_TEST_CASE(the_time_columns_follow_fitness_evaluations_before_the_pair_columns)
{
    const RunTable table({makeRecord(kStatic8, "twin-mcs", 1, RunStatus::Exact, {pairOf("pair1", 100.0, 10, 4, 5.0)})});
    const std::vector<std::string> header = table.columns();
    // The run-level columns of earlier versions keep their order; the two times come after them.
    const std::vector<std::string> runLevel = {
        "scenario", "scenario_file", "obstacles", "dynamic", "planner", "seed", "status", "validated",
        "planning_time", "wall_time", "time_limit", "exit_code", "signal", "killed", "memory_mb",
        "fitness_evaluations", "first_exact_time", "final_time", "pair1_name"};
    BOOST_TEST_REQUIRE(header.size() > runLevel.size());
    BOOST_TEST(std::vector<std::string>(header.begin(), header.begin() + runLevel.size()) == runLevel,
               boost::test_tools::per_element());
    BOOST_TEST(header[header.size() - 2] == "message");
    BOOST_TEST(header.back() == "log");
}

BOOST_AUTO_TEST_CASE(rows_follow_the_records_with_empty_cells_where_there_is_no_value)
{
    std::vector<RunRecord> records = {
        makeRecord(kStatic8, "twin-mcs", 1, RunStatus::Exact,
                   {pairOf("pair1", 100.5, 10, 4, 5.0), pairOf("pair2", 120.0, 12, 6, -1.25)}, 0.125),
        makeRecord(kStatic8, "rrtconnect", 2, RunStatus::Timeout, {}, 5.0),
        withTimes(makeRecord(kStatic8, "rrtstar", 3, RunStatus::Exact, {pairOf("pair1", 90.0, 3, 1, 0.5)}, 0.75),
                  0.0625, 0.5)};
    const std::vector<std::string> text = lines(RunTable(records).csv());
    BOOST_TEST_REQUIRE(text.size() == 4u);
    const std::vector<std::string> header = cells(text[0]);
    const std::vector<std::string> exact = cells(text[1]), timeout = cells(text[2]), timed = cells(text[3]);
    BOOST_TEST_REQUIRE(exact.size() == header.size());
    BOOST_TEST_REQUIRE(timeout.size() == header.size());
    BOOST_TEST_REQUIRE(timed.size() == header.size());

    BOOST_TEST(exact[columnOf(header, "scenario")] == "paper-static-8");
    BOOST_TEST(exact[columnOf(header, "obstacles")] == "8");
    BOOST_TEST(exact[columnOf(header, "dynamic")] == "no");
    BOOST_TEST(exact[columnOf(header, "planner")] == "twin-mcs");
    BOOST_TEST(exact[columnOf(header, "seed")] == "1");
    BOOST_TEST(exact[columnOf(header, "status")] == "exact");
    BOOST_TEST(exact[columnOf(header, "validated")] == "yes");
    BOOST_TEST(exact[columnOf(header, "planning_time")] == "0.125");
    BOOST_TEST(exact[columnOf(header, "wall_time")] == "0.325");
    BOOST_TEST(exact[columnOf(header, "time_limit")] == "5");
    BOOST_TEST(exact[columnOf(header, "exit_code")] == "0");
    BOOST_TEST(exact[columnOf(header, "killed")] == "no");
    BOOST_TEST(exact[columnOf(header, "pair1_name")] == "pair1");
    BOOST_TEST(exact[columnOf(header, "pair1_path_length")] == "100.5");
    BOOST_TEST(exact[columnOf(header, "pair1_steps")] == "10");
    BOOST_TEST(exact[columnOf(header, "pair1_turns")] == "4");
    BOOST_TEST(exact[columnOf(header, "pair1_performance")] == "138.5");  // 3 * 10 + 2 * 4 + 100.5
    BOOST_TEST(exact[columnOf(header, "pair2_deviation")] == "-1.25");
    BOOST_TEST(exact[columnOf(header, "fitness_evaluations")] == "");
    // An exact run whose plan did not report the times has empty time cells.
    BOOST_TEST(exact[columnOf(header, "first_exact_time")] == "");
    BOOST_TEST(exact[columnOf(header, "final_time")] == "");

    BOOST_TEST(timeout[columnOf(header, "status")] == "timeout");
    BOOST_TEST(timeout[columnOf(header, "validated")] == "");
    BOOST_TEST(timeout[columnOf(header, "exit_code")] == "3");
    BOOST_TEST(timeout[columnOf(header, "pair1_path_length")] == "");
    BOOST_TEST(timeout[columnOf(header, "pair2_performance")] == "");
    BOOST_TEST(timeout[columnOf(header, "first_exact_time")] == "");
    BOOST_TEST(timeout[columnOf(header, "final_time")] == "");

    BOOST_TEST(timed[columnOf(header, "planner")] == "rrtstar");
    BOOST_TEST(timed[columnOf(header, "planning_time")] == "0.75");
    BOOST_TEST(timed[columnOf(header, "first_exact_time")] == "0.0625");
    BOOST_TEST(timed[columnOf(header, "final_time")] == "0.5");
    BOOST_TEST(timed[columnOf(header, "fitness_evaluations")] == "");
    BOOST_TEST(timed[columnOf(header, "pair1_path_length")] == "90");
    // The record with one pair leaves the second pair's group empty.
    BOOST_TEST(timed[columnOf(header, "pair2_name")] == "");
}

BOOST_AUTO_TEST_CASE(text_cells_with_commas_or_quotes_are_quoted)
{
    RunSpec spec;
    spec.scenario = "s";
    spec.scenarioFile = "dir,with/comma.yaml";
    spec.planner = "rrt";
    RunOutcome out;
    out.status = RunStatus::Crash;
    out.message = "exit status 1: \"boom\", twice";
    const std::string csv = RunTable({RunRecord(spec, out)}).csv();
    BOOST_TEST(csv.find("\"dir,with/comma.yaml\"") != std::string::npos);
    BOOST_TEST(csv.find("\"exit status 1: \"\"boom\"\", twice\"") != std::string::npos);
    BOOST_TEST(csv.find(",crash,") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(run_records_refuse_inconsistent_values)
{
    RunSpec spec;
    spec.scenario = "s";
    spec.planner = "rrt";
    RunOutcome out;
    out.status = RunStatus::Exact;
    BOOST_CHECK_NO_THROW(RunRecord(spec, out));
    BOOST_TEST(RunRecord(spec, out).id() == "s__rrt__seed1");

    RunSpec badName = spec;
    badName.scenario = "a b";
    BOOST_CHECK_THROW(RunRecord(badName, out), ompl::Exception);
    RunSpec noSeed = spec;
    noSeed.seed = 0;
    BOOST_CHECK_THROW(RunRecord(noSeed, out), ompl::Exception);
    RunSpec badLimit = spec;
    badLimit.timeLimit = -1.0;
    BOOST_CHECK_THROW(RunRecord(badLimit, out), ompl::Exception);

    RunOutcome negative = out;
    negative.planningTime = -0.1;
    BOOST_CHECK_THROW(RunRecord(spec, negative), ompl::Exception);
    RunOutcome validatedTimeout = out;
    validatedTimeout.status = RunStatus::Timeout;
    validatedTimeout.validated = true;
    BOOST_CHECK_THROW(RunRecord(spec, validatedTimeout), ompl::Exception);
    RunOutcome badPair = out;
    badPair.pairs = {pairOf("pair1", -3.0, 1, 0, 0.0)};
    BOOST_CHECK_THROW(RunRecord(spec, badPair), ompl::Exception);

    RunOutcome timed = out;
    timed.firstExactTime = 0.0;
    timed.finalTime = 0.25;
    BOOST_CHECK_NO_THROW(RunRecord(spec, timed));
    RunOutcome negativeFirst = timed;
    negativeFirst.firstExactTime = -0.01;
    BOOST_CHECK_THROW(RunRecord(spec, negativeFirst), ompl::Exception);
    RunOutcome infiniteFinal = timed;
    infiniteFinal.finalTime = std::numeric_limits<double>::infinity();
    BOOST_CHECK_THROW(RunRecord(spec, infiniteFinal), ompl::Exception);
    RunOutcome timedTimeout = timed;
    timedTimeout.status = RunStatus::Timeout;
    BOOST_CHECK_EXCEPTION(RunRecord(spec, timedTimeout), ompl::Exception, [](const ompl::Exception &e) {
        return std::string(e.what()).find("no exact path to time") != std::string::npos;
    });
    RunOutcome finalOnlyApproximate = out;
    finalOnlyApproximate.status = RunStatus::Approximate;
    finalOnlyApproximate.finalTime = 1.0;
    BOOST_CHECK_THROW(RunRecord(spec, finalOnlyApproximate), ompl::Exception);
}

BOOST_AUTO_TEST_CASE(success_needs_an_exact_plan_the_validator_accepts)
{
    BOOST_TEST(makeRecord(kStatic8, "cs", 1, RunStatus::Exact, {}).succeeded());
    BOOST_TEST(!makeRecord(kStatic8, "cs", 1, RunStatus::Approximate, {}).succeeded());
    RunSpec spec;
    spec.scenario = "s";
    spec.planner = "cs";
    RunOutcome refused;
    refused.status = RunStatus::Exact;
    refused.validated = false;
    BOOST_TEST(!RunRecord(spec, refused).succeeded());
    BOOST_TEST(std::string(toString(RunStatus::InvalidStart)) == "invalid_start");
    BOOST_TEST(std::string(toString(RunStatus::Crash)) == "crash");
    BOOST_TEST(std::string(toString(runStatusOf(PlanStatus::Error))) == "error");
}
