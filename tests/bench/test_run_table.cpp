// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_bench_run_table
#include <boost/test/unit_test.hpp>

#include "BenchTestSupport.h"

#include <twinmcs/bench/RunTable.h>
#include <twinmcs/io/PlanJson.h>
#include <twinmcs/model/PairTrajectory.h>

#include <ompl/util/Exception.h>

#include <cmath>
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
    // The record's value as it is (the fixture's pairOf() made it); Eq. 16 itself is checked on real plans below.
    BOOST_TEST(exact[columnOf(header, "pair1_performance")] == "138.5");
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

namespace
{
    /**
     * The paper's Eq. 16, per = 3 steps + 2 turns + 1 path, of one pair's waypoints, computed here from the
     * definitions (docs/formats.md section 2, the paper's section 4) without the metrics code: steps are the
     * waypoint segments, turns the changes of the stick centre's direction of travel by more than 5 degrees
     * between consecutive segments along which it moves, and path the mean of the two robot centres' travelled
     * distances, measured on 4000 points per segment of the plan's interpolation.
     */
    double equation16(const std::vector<Waypoint> &waypoints)
    {
        const PairTrajectory trajectory(waypoints);
        const std::size_t steps = waypoints.size() - 1;
        std::size_t turns = 0;
        bool moving = false;
        double lastDirection = 0.0;
        double path = 0.0;
        for (std::size_t k = 0; k + 1 < waypoints.size(); ++k)
        {
            const auto &a = waypoints[k], &b = waypoints[k + 1];
            const double dx = 0.5 * (b[1] + b[3] - a[1] - a[3]), dy = 0.5 * (b[2] + b[4] - a[2] - a[4]);
            if (std::hypot(dx, dy) >= 1e-9)
            {
                const double direction = std::atan2(dy, dx);
                if (moving && std::abs(std::remainder(direction - lastDirection, 2.0 * M_PI)) > 5.0 * M_PI / 180.0)
                    ++turns;
                moving = true;
                lastDirection = direction;
            }
            constexpr int kSamples = 4000;
            PairPose previous = trajectory.poseAt(a[0]);
            for (int s = 1; s <= kSamples; ++s)
            {
                const PairPose now = trajectory.poseAt(a[0] + (b[0] - a[0]) * s / kSamples);
                path += 0.5 * ((now.robotI() - previous.robotI()).norm() + (now.robotJ() - previous.robotJ()).norm());
                previous = now;
            }
        }
        return 3.0 * static_cast<double>(steps) + 2.0 * static_cast<double>(turns) + path;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_performance_column_is_eq_16_of_the_plans_waypoints)
{
    // Real plans (the committed golden ones): their pairs' figures go into the table as a bench run reads them
    // from the plan file, and the table's performance cells must be Eq. 16 computed from the waypoints here.
    int pairs = 0;
    for (const std::string file : {"tests/data/golden/paper-static-10.twin-mcs.seed7.json",
                                   "tests/data/golden/paper-static-10.rrtconnect.seed7.json"})
    {
        const Plan plan = readPlanFile(file);
        std::vector<PairRunMetrics> figures;
        for (const PlanPair &pair : plan.pairs)
        {
            const auto &m = plan.metrics.at(pair.name);
            figures.push_back({pair.name, m.at("path_length"), static_cast<std::size_t>(m.at("steps")),
                               static_cast<std::size_t>(m.at("turns")), m.at("deviation"), m.at("performance")});
        }
        const std::vector<std::string> text =
            lines(RunTable({makeRecord({"paper-static-10", 10, false}, plan.planner, 7, RunStatus::Exact, figures)}).csv());
        BOOST_TEST_REQUIRE(text.size() == 2u);
        const std::vector<std::string> header = cells(text[0]), row = cells(text[1]);
        for (std::size_t k = 0; k < plan.pairs.size(); ++k)
        {
            const std::string column = "pair" + std::to_string(k + 1) + "_performance";
            const double expected = equation16(plan.pairs[k].waypoints);
            BOOST_TEST_CONTEXT(file << " " << plan.pairs[k].name)
            {
                BOOST_TEST(std::stod(row[columnOf(header, column)]) == expected, boost::test_tools::tolerance(1e-6));
            }
            ++pairs;
        }
    }
    BOOST_TEST(pairs == 4);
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
