// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_bench_report
#include <boost/test/unit_test.hpp>

#include "BenchTestSupport.h"

#include <twinmcs/bench/BenchReport.h>
#include <twinmcs/bench/BenchStatistics.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <sstream>
#include <string>
#include <vector>

using namespace twinmcs;

namespace
{
    const TestScenario kStatic8{"paper-static-8", 8, false};
    const TestScenario kStatic10{"paper-static-10", 10, false};
    const TestScenario kDynamic8{"paper-dynamic-8", 8, true};

    // twin-mcs on paper-static-8, seeds 1-3: pair1 turns 6, 8, 13, path 100, 110, 120, steps 10, 10, 13;
    // pair2 turns 10, 12, 14; planning time 0.5, 0.7, 0.9 s; first exact plan after 0.25, 0.375, 0.5 s.
    // rrtconnect: one exact run (without the times) and one timeout. cs on the dynamic scenario: two timeouts.
    std::vector<RunRecord> handMadeRuns()
    {
        return {withTimes(makeRecord(kStatic8, "twin-mcs", 1, RunStatus::Exact,
                                     {pairOf("pair1", 100.0, 10, 6, 2.0), pairOf("pair2", 200.0, 20, 10, 4.0)}, 0.5),
                          0.25, 0.5),
                withTimes(makeRecord(kStatic8, "twin-mcs", 2, RunStatus::Exact,
                                     {pairOf("pair1", 110.0, 10, 8, 4.0), pairOf("pair2", 210.0, 20, 12, 4.0)}, 0.7),
                          0.375, 0.7),
                withTimes(makeRecord(kStatic8, "twin-mcs", 3, RunStatus::Exact,
                                     {pairOf("pair1", 120.0, 13, 13, 6.0), pairOf("pair2", 220.0, 26, 14, 4.0)}, 0.9),
                          0.5, 0.9),
                makeRecord(kStatic8, "rrtconnect", 1, RunStatus::Exact,
                           {pairOf("pair1", 90.0, 4, 2, 1.0), pairOf("pair2", 95.0, 5, 3, 1.5)}, 0.1),
                makeRecord(kStatic8, "rrtconnect", 2, RunStatus::Timeout, {}, 5.25),
                makeRecord(kDynamic8, "cs", 1, RunStatus::Timeout, {}, 5.0),
                makeRecord(kDynamic8, "cs", 2, RunStatus::Timeout, {}, 5.0)};
    }

    // The Markdown table row that starts with "| <first> |" (after `heading`).
    std::string rowOf(const std::string &text, const std::string &heading, const std::string &first)
    {
        const std::size_t from = text.find(heading);
        BOOST_REQUIRE(from != std::string::npos);
        const std::size_t at = text.find("\n| " + first + " |", from);
        BOOST_REQUIRE_MESSAGE(at != std::string::npos, "no row " + first + " after " + heading);
        return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
    }

    // The cells of a Markdown table row, trimmed.
    std::vector<std::string> cellsOf(const std::string &row)
    {
        std::vector<std::string> cells;
        std::size_t from = row.find('|');
        BOOST_REQUIRE(from != std::string::npos);
        for (std::size_t to = row.find('|', from + 1); to != std::string::npos; from = to, to = row.find('|', from + 1))
        {
            std::string cell = row.substr(from + 1, to - from - 1);
            cell.erase(0, cell.find_first_not_of(' '));
            cell.erase(cell.find_last_not_of(' ') + 1);
            cells.push_back(cell);
        }
        return cells;
    }

    // The rows of the first Markdown table after `heading`, its header row first and without the separator row.
    std::vector<std::string> tableAfter(const std::string &text, const std::string &heading)
    {
        const std::size_t from = text.find(heading);
        BOOST_REQUIRE(from != std::string::npos);
        std::size_t at = text.find("\n|", from);
        BOOST_REQUIRE(at != std::string::npos);
        std::vector<std::string> rows;
        for (++at; at < text.size() && text[at] == '|'; at = text.find('\n', at) + 1)
        {
            const std::string row = text.substr(at, text.find('\n', at) - at);
            if (row.rfind("|---", 0) != 0)
                rows.push_back(row);
        }
        return rows;
    }

    std::size_t indexOf(const std::vector<std::string> &cells, const std::string &name)
    {
        const auto it = std::find(cells.begin(), cells.end(), name);
        BOOST_REQUIRE_MESSAGE(it != cells.end(), "no column " + name);
        return static_cast<std::size_t>(it - cells.begin());
    }
}  // namespace

BOOST_AUTO_TEST_CASE(sample_statistics_match_a_hand_computation)
{
    // Mean 5; squared deviations sum to 32; sample variance 32 / 7.
    const SampleStatistics s = SampleStatistics::of({2, 4, 4, 4, 5, 5, 7, 9});
    BOOST_TEST(s.count == 8u);
    BOOST_TEST(s.mean == 5.0);
    BOOST_TEST(s.stddev == std::sqrt(32.0 / 7.0), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(SampleStatistics::of({3.5}).stddev == 0.0);
    BOOST_TEST(SampleStatistics::of({}).count == 0u);
}

BOOST_AUTO_TEST_CASE(per_scenario_rows_give_mean_and_sample_standard_deviation)
{
    const std::string text = BenchReport(handMadeRuns(), {}).markdown();
    const std::string twin = rowOf(text, "### paper-static-8", "twin-mcs");
    // Success 3/3; planning time 0.7 +- 0.2; pair1 path 110 +- 10, turns 9 +- sqrt(13) = 3.61, steps 11 +- sqrt(3).
    BOOST_TEST(twin.find("3/3 (100 %)") != std::string::npos, twin);
    BOOST_TEST(twin.find("0.700 ± 0.200") != std::string::npos, twin);
    BOOST_TEST(twin.find("| pair1 | 110.0 ± 10.0 | 9.00 ± 3.61 | 11.00 ± 1.73 | 4.0 ± 2.0 |") != std::string::npos,
               twin);
    // Eq. 16 per run: 142, 156, 185 -> mean 161, sample sd sqrt((361 + 25 + 576) / 2) = 21.93.
    BOOST_TEST(twin.find("| 161.0 ± 21.9 |") != std::string::npos, twin);

    const std::string rrt = rowOf(text, "### paper-static-8", "rrtconnect");
    BOOST_TEST(rrt.find("1 exact, 1 timeout") != std::string::npos, rrt);
    BOOST_TEST(rrt.find("1/2 (50 %)") != std::string::npos, rrt);
    // One successful run: its value alone.
    BOOST_TEST(rrt.find("| pair1 | 90.0 | 2.00 | 4.00 | 1.0 | 106.0 |") != std::string::npos, rrt);

    const std::string cs = rowOf(text, "### paper-dynamic-8", "cs");
    BOOST_TEST(cs.find("0/2 (0 %)") != std::string::npos, cs);
    BOOST_TEST(cs.find("| – | – |") != std::string::npos, cs);
    BOOST_TEST(text.find("### paper-dynamic-8: 8 obstacles, dynamic") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_first_exact_plan_column_follows_planning_time_on_every_row)
{
    const std::string text = BenchReport(handMadeRuns(), {}).markdown();
    BOOST_TEST(text.find("the plan file's first_exact_time") != std::string::npos);
    const std::vector<std::string> rows = tableAfter(text, "### paper-static-8");
    // Header, then two rows (one per pair) for each of twin-mcs and rrtconnect.
    BOOST_TEST_REQUIRE(rows.size() == 5u);
    const std::vector<std::string> header = cellsOf(rows[0]);
    const std::size_t first = indexOf(header, "first exact plan (s)");
    BOOST_TEST(first == indexOf(header, "planning time (s)") + 1);
    BOOST_TEST(indexOf(header, "pair") == first + 1);
    for (const std::string &row : rows)
        BOOST_TEST(cellsOf(row).size() == header.size(), row);
    // The separator row has as many columns too.
    const std::size_t separator = text.find("|---", text.find("### paper-static-8"));
    const std::string dashes = text.substr(separator, text.find('\n', separator) - separator);
    BOOST_TEST(cellsOf(dashes).size() == header.size(), dashes);

    const std::vector<std::string> twin = cellsOf(rows[1]), twinPair2 = cellsOf(rows[2]);
    BOOST_TEST(twin[0] == "twin-mcs");
    // 0.25, 0.375, 0.5: mean 0.375, sample sd 0.125.
    BOOST_TEST(twin[first] == "0.375 ± 0.125");
    // The continuation row of pair2 leaves every run-level cell empty.
    for (std::size_t c = 0; c <= first; ++c)
        BOOST_TEST(twinPair2[c] == "", "column " << header[c]);
    BOOST_TEST(twinPair2[first + 1] == "pair2");
    // rrtconnect's successful run reports no time: no value.
    const std::vector<std::string> rrt = cellsOf(rows[3]);
    BOOST_TEST(rrt[0] == "rrtconnect");
    BOOST_TEST(rrt[first] == "–");
    BOOST_TEST(rrt[first + 1] == "pair1");
}

BOOST_AUTO_TEST_CASE(the_first_exact_plan_is_over_the_successful_runs_only)
{
    RunRecord refused = withTimes(makeRecord(kStatic8, "rrt", 2, RunStatus::Exact, {pairOf("pair1", 90, 4, 2, 1)}, 3.0),
                                  2.0, 3.0);
    RunOutcome out = refused.outcome();
    out.validated = false;
    const std::vector<RunRecord> runs = {
        withTimes(makeRecord(kStatic8, "rrt", 1, RunStatus::Exact, {pairOf("pair1", 90, 4, 2, 1)}, 1.0), 0.5, 1.0),
        RunRecord(refused.spec(), out)};
    const std::vector<std::string> rows = tableAfter(BenchReport(runs, {}).markdown(), "### paper-static-8");
    BOOST_TEST_REQUIRE(rows.size() == 2u);
    const std::size_t first = indexOf(cellsOf(rows[0]), "first exact plan (s)");
    // The run the validator refused does not count: seed 1's value alone.
    BOOST_TEST(cellsOf(rows[1])[first] == "0.500");
}

BOOST_AUTO_TEST_CASE(paper_tables_put_our_means_next_to_the_published_values)
{
    const std::string text = BenchReport(handMadeRuns(), {}).markdown();
    BOOST_TEST(text.find("## Table 1: Number of turns") != std::string::npos);
    BOOST_TEST(text.find("## Table 2: Number of steps") != std::string::npos);

    // Turns: MCS static pair 1 mean 9, pair 2 mean 12; no dynamic run of twin-mcs.
    BOOST_TEST(rowOf(text, "## Table 1", "MCS (twin-mcs)") ==
               "| MCS (twin-mcs) | 9.0 (paper 7) | 12.0 (paper 11) | not run (paper 9) | not run (paper 12) |");
    // Planners that are not in the bench are rows of "not run".
    BOOST_TEST(rowOf(text, "## Table 1", "ICFA (icfa)") ==
               "| ICFA (icfa) | not run (paper 9) | not run (paper 13) | not run (paper 13) | not run (paper 17) |");
    BOOST_TEST(rowOf(text, "## Table 1", "ABCO (abco)").find("not run (paper 25)") != std::string::npos);
    // cs ran only on the dynamic scenario, without success.
    BOOST_TEST(rowOf(text, "## Table 1", "CS (cs)") ==
               "| CS (cs) | not run (paper 12) | not run (paper 16) | no success (paper 15) | no success (paper 20) |");
    // Steps: MCS static pair 1 mean 11, pair 2 mean 22.
    BOOST_TEST(rowOf(text, "## Table 2", "MCS (twin-mcs)") ==
               "| MCS (twin-mcs) | 11.0 (paper 17) | 22.0 (paper 30) | not run (paper 21) | not run (paper 29) |");
    BOOST_TEST(rowOf(text, "## Table 2", "SDA (sda)").find("not run (paper 39)") != std::string::npos);
    // A planner outside the paper gets its own row.
    BOOST_TEST(rowOf(text, "## Table 2", "rrtconnect (not in the paper)") ==
               "| rrtconnect (not in the paper) | 4.0 | 5.0 | not run | not run |");
}

BOOST_AUTO_TEST_CASE(static_and_dynamic_columns_pool_their_scenarios)
{
    const std::vector<RunRecord> runs = {
        makeRecord(kStatic8, "twin-mcs", 1, RunStatus::Exact, {pairOf("pair1", 100, 10, 6, 0), pairOf("pair2", 100, 20, 9, 0)}),
        makeRecord(kStatic10, "twin-mcs", 1, RunStatus::Exact, {pairOf("pair1", 100, 12, 8, 0), pairOf("pair2", 100, 20, 9, 0)}),
        makeRecord(kDynamic8, "twin-mcs", 1, RunStatus::Exact, {pairOf("pair1", 100, 30, 3, 0), pairOf("pair2", 100, 40, 4, 0)})};
    const std::string text = BenchReport(runs, {}).markdown();
    BOOST_TEST(rowOf(text, "## Table 1", "MCS (twin-mcs)") ==
               "| MCS (twin-mcs) | 7.0 (paper 7) | 9.0 (paper 11) | 3.0 (paper 9) | 4.0 (paper 12) |");
    BOOST_TEST(rowOf(text, "## Table 2", "MCS (twin-mcs)") ==
               "| MCS (twin-mcs) | 11.0 (paper 17) | 20.0 (paper 30) | 30.0 (paper 21) | 40.0 (paper 29) |");
}

BOOST_AUTO_TEST_CASE(worst_time_limit_overrun_per_planner)
{
    // rrtconnect's timeout planned for 5.25 s against a 5 s limit and its wall time was 5.45 s.
    const std::string text = BenchReport(handMadeRuns(), {}).markdown();
    BOOST_TEST(rowOf(text, "## Time-limit overruns", "rrtconnect") ==
               "| rrtconnect | +0.250 | +0.450 | paper-static-8__rrtconnect__seed2 | 0 |");
    BOOST_TEST(rowOf(text, "## Time-limit overruns", "twin-mcs") ==
               "| twin-mcs | -4.100 | -3.900 | paper-static-8__twin-mcs__seed3 | 0 |");
}

BOOST_AUTO_TEST_CASE(context_and_figures_are_reported)
{
    BenchReportContext context;
    context.command = "twinmcs bench --scenarios a.yaml";
    context.host = "hostA";
    context.startTime = "2024-01-02 03:04:05";
    context.jobs = 3;
    context.figures = {{"fig01-path-static.png", "Fig. 1 layout"}};
    const std::string text = BenchReport(handMadeRuns(), context).markdown();
    BOOST_TEST(text.find("Started 2024-01-02 03:04:05 on `hostA`") != std::string::npos);
    BOOST_TEST(text.find("3 parallel job(s)") != std::string::npos);
    BOOST_TEST(text.find("`twinmcs bench --scenarios a.yaml`") != std::string::npos);
    BOOST_TEST(text.find("![Fig. 1 layout](fig01-path-static.png)") != std::string::npos);
    BOOST_TEST(text.find("7 runs: 2 scenario(s) × 3 planner(s) × 3 seed(s), time limit 5 s") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(an_empty_bench_still_has_the_tables)
{
    const std::string text = BenchReport({}, {}).markdown();
    BOOST_TEST(text.find("## Table 1") != std::string::npos);
    BOOST_TEST(rowOf(text, "## Table 2", "MCS (twin-mcs)").find("not run (paper 17)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(an_interrupted_bench_says_so_at_the_top)
{
    BenchReportContext context;
    context.host = "hostA";
    context.startTime = "2024-01-02 03:04:05";
    context.version = "1.2.3";
    context.omplVersion = "1.5.2";
    context.interruptedBy = SIGINT;
    context.plannedRuns = 12;
    const std::string text = BenchReport(handMadeRuns(), context).markdown();
    const std::string top = "# twinmcs bench report\n\n**Incomplete: this bench was interrupted by SIGINT.** 7 of 12 "
                            "runs finished; the report, runs.csv and benchmark.log hold those only.";
    BOOST_TEST(text.rfind(top, 0) == 0, text.substr(0, 300));
    BOOST_TEST(text.find("The 5 other run(s) were stopped while running or never started") != std::string::npos);
    BOOST_TEST(text.find("Started 2024-01-02 03:04:05 on `hostA`. twinmcs 1.2.3, OMPL 1.5.2. 7 runs:") !=
               std::string::npos);
    // A bench that ran to the end says nothing of the kind; nor does one with no runs at all.
    context.interruptedBy = 0;
    BOOST_TEST(BenchReport(handMadeRuns(), context).markdown().find("Incomplete") == std::string::npos);
    context.interruptedBy = SIGTERM;
    BOOST_TEST(BenchReport({}, context).markdown().find("interrupted by SIGTERM.** 0 of 12 runs finished") !=
               std::string::npos);
}
