// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_bench_figures
#include <boost/test/unit_test.hpp>

#include "BenchTestSupport.h"

#include <twinmcs/bench/BenchFigures.h>

#include <ompl/util/Exception.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace twinmcs;

namespace
{
    const TestScenario kStatic8{"paper-static-8", 8, false};
    const TestScenario kStatic10{"paper-static-10", 10, false};
    const TestScenario kDynamic8{"paper-dynamic-8", 8, true};
    const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

    std::string slurp(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    std::vector<RunRecord> staticRuns()
    {
        return {makeRecord(kStatic8, "twin-mcs", 1, RunStatus::Exact, {pairOf("pair1", 100, 10, 4, 2), pairOf("pair2", 120, 12, 6, 4)}),
                makeRecord(kStatic8, "twin-mcs", 2, RunStatus::Exact, {pairOf("pair1", 110, 11, 5, 3), pairOf("pair2", 130, 13, 7, 5)}),
                makeRecord(kStatic10, "twin-mcs", 1, RunStatus::Exact, {pairOf("pair1", 140, 14, 8, 6), pairOf("pair2", 150, 15, 9, 7)}),
                makeRecord(kStatic10, "rrtconnect", 1, RunStatus::Timeout, {})};
    }

}  // namespace

BOOST_AUTO_TEST_CASE(static_runs_give_the_odd_figures_with_groups_per_obstacle_count)
{
    const BenchFigures figures(staticRuns());
    std::vector<std::string> files;
    for (const BenchFigure &f : figures.figures())
        files.push_back(f.file);
    BOOST_TEST(files == (std::vector<std::string>{"fig01-path-static.png", "fig03-turns-static.png",
                                                  "fig05-steps-static.png", "fig07-deviation-static.png",
                                                  "fig09-performance-static.png"}),
               boost::test_tools::per_element());
    const BarChart &steps = figures.figures()[2].chart;
    BOOST_TEST(steps.title == "Steps made by robot pairs in static environment");
    BOOST_TEST(steps.groups == (std::vector<std::string>{"8", "10"}), boost::test_tools::per_element());
    BOOST_TEST(steps.series == (std::vector<std::string>{"twin-mcs", "rrtconnect"}), boost::test_tools::per_element());
    // twin-mcs with 8 obstacles: the runs' pair means, 11 and 12.
    BOOST_TEST(steps.samples[0][0] == (std::vector<double>{11.0, 12.0}), boost::test_tools::per_element());
    // rrtconnect: no run with 8 obstacles, no success with 10.
    BOOST_TEST(steps.samples[0][1].empty());
    BOOST_TEST(steps.samples[1][1].empty());
    BOOST_TEST(steps.samples[1][0] == (std::vector<double>{14.5}), boost::test_tools::per_element());
    // The caption says what the bars are.
    BOOST_TEST(figures.figures()[2].caption.find(barChartExplanation()) != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_dynamic_scenario_adds_the_even_figures)
{
    std::vector<RunRecord> runs = staticRuns();
    runs.push_back(makeRecord(kDynamic8, "twin-mcs", 1, RunStatus::Exact, {pairOf("pair1", 100, 10, 4, 2)}));
    const BenchFigures figures(runs);
    BOOST_TEST(figures.figures().size() == 10u);
    BOOST_TEST(figures.figures()[1].file == "fig02-path-dynamic.png");
    BOOST_TEST(figures.figures()[9].file == "fig10-performance-dynamic.png");
    BOOST_TEST(figures.figures()[9].chart.title == "Overall performance in dynamic environment");
}

BOOST_AUTO_TEST_CASE(write_puts_pngs_in_the_directory_and_drops_stale_figures)
{
    const TempDir dir("bench-figures");
    std::ofstream(dir.file("fig02-path-dynamic.png")) << "old";
    std::ofstream(dir.file("notes.png")) << "mine";
    const BenchFigures figures(staticRuns());
    figures.write(dir.path());
    for (const BenchFigure &f : figures.figures())
        BOOST_TEST(slurp(dir.file(f.file)).substr(0, 8) == kPngSignature, f.file);
    BOOST_TEST(!std::filesystem::exists(dir.file("fig02-path-dynamic.png")));
    BOOST_TEST(std::filesystem::exists(dir.file("notes.png")));
}
