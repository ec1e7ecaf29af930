// SPDX-License-Identifier: BSD-3-Clause
// `twinmcs render SCENARIO --plan PLAN --out view.html`: the page opens in headless Chromium (Debian's chromium;
// the test fails where it is missing, tests/RequiredTools.h), and the robot centres and obstacle displacements it
// drew at a few times, shown directly or reached by playing, are the plan's (PairTrajectory::poseAt) and the
// scenario's (ObstacleMotion::displacementAt). The page needs no network.
#define BOOST_TEST_MODULE viewer
#include <boost/test/unit_test.hpp>

#include "../RequiredTools.h"
#include "CliRunner.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/model/PairTrajectory.h>

#include <boost/filesystem.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>
#include <unistd.h>

using namespace twinmcs;
namespace fs = boost::filesystem;

namespace
{
    const std::string kPlan = "tests/data/golden/paper-static-10.twin-mcs.seed7.json";

    std::string scratch(const std::string &name)
    {
        const fs::path dir = fs::temp_directory_path() / ("twinmcs-viewer-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        return (dir / name).string();
    }

    /** The #state JSON of `page` opened with `query` in headless Chromium, after `budgetMs` of virtual time. */
    nlohmann::json pageState(const std::string &page, const std::string &query, int budgetMs)
    {
        const std::string dom = scratch("dom.html");
        const std::string command = "'" + chromiumBrowser() +
                                    "' --headless --no-sandbox --disable-gpu --no-first-run --disable-extensions --user-data-dir='" +
                                    scratch("profile") + "' "
                                    "--virtual-time-budget=" + std::to_string(budgetMs) + " --dump-dom 'file://" +
                                    fs::absolute(page).string() + "?" + query + "' > '" + dom + "' 2> '" + dom +
                                    ".log'";
        BOOST_TEST_REQUIRE(std::system(command.c_str()) == 0, CliRunner::slurp(dom + ".log"));
        const std::string text = CliRunner::slurp(dom);
        const std::string open = "<pre id=\"state\">";
        const std::size_t from = text.find(open);
        BOOST_TEST_REQUIRE(from != std::string::npos, "no #state in the page: " << text.substr(0, 400));
        const std::size_t to = text.find("</pre>", from);
        return nlohmann::json::parse(text.substr(from + open.size(), to - from - open.size()));
    }

    /** Checks that the page drew every pair of `plan` and every obstacle of `scenario` where they are at `t`. */
    void checkDrawnAt(const nlohmann::json &state, const Scenario &scenario, const Plan &plan, double t)
    {
        BOOST_TEST(state.at("t").get<double>() == t, boost::test_tools::tolerance(1e-9));
        const auto &pairs = state.at("pairs");
        BOOST_TEST_REQUIRE(pairs.size() == plan.pairs.size());
        for (std::size_t k = 0; k < plan.pairs.size(); ++k)
        {
            BOOST_TEST(pairs[k].at("name").get<std::string>() == plan.pairs[k].name);
            const PairPose pose = PairTrajectory(plan.pairs[k].waypoints).poseAt(t);
            for (const auto &[key, robot] : {std::make_pair("i", pose.robotI()), std::make_pair("j", pose.robotJ())})
            {
                BOOST_TEST(pairs[k].at(key)[0].get<double>() == robot.x(), boost::test_tools::tolerance(1e-6));
                BOOST_TEST(pairs[k].at(key)[1].get<double>() == robot.y(), boost::test_tools::tolerance(1e-6));
            }
        }
        const auto &shifts = state.at("obstacles");
        BOOST_TEST_REQUIRE(shifts.size() == scenario.obstacles().size());
        for (std::size_t k = 0; k < shifts.size(); ++k)
        {
            const Vec2 d = scenario.obstacles()[k].motion().displacementAt(t);
            BOOST_TEST(shifts[k][0].get<double>() == d.x(), boost::test_tools::tolerance(1e-6));
            BOOST_TEST(shifts[k][1].get<double>() == d.y(), boost::test_tools::tolerance(1e-6));
        }
    }

    double endOf(const Plan &plan)
    {
        double end = 0.0;
        for (const PlanPair &pair : plan.pairs)
            end = std::max(end, pair.waypoints.back()[0]);
        return end;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_page_draws_the_plan_at_the_time_asked)
{
    const CliRunner cli;
    const std::string page = scratch("static.html"), log = scratch("render.log");
    BOOST_TEST_REQUIRE(cli.run("render scenarios/paper-static-10.yaml --plan " + kPlan + " --out " + page, log) == 0,
                       CliRunner::slurp(log));
    const std::string html = CliRunner::slurp(page);
    // Self-contained: nothing to fetch.
    BOOST_TEST(html.find("http://") == std::string::npos);
    BOOST_TEST(html.find("https://") == std::string::npos);
    BOOST_TEST(html.find(" src=") == std::string::npos);
    BOOST_TEST(html.find("<table id=\"metrics\">") != std::string::npos);
    const Scenario scenario = loadScenario("scenarios/paper-static-10.yaml");
    const Plan plan = readPlanFile(kPlan);
    const double end = endOf(plan);
    BOOST_TEST_REQUIRE(end > 1.0);
    for (const double t : {0.0, 0.31 * end, 0.77 * end, end})
    {
        BOOST_TEST_CONTEXT("t = " << t)
        {
            const nlohmann::json state = pageState(page, "t=" + std::to_string(t), 2000);
            BOOST_TEST(!state.at("playing").get<bool>());
            // The page shows at most the plan's end.
            checkDrawnAt(state, scenario, plan, std::min(std::stod(std::to_string(t)), end));
        }
    }
}

BOOST_AUTO_TEST_CASE(playing_moves_pairs_and_obstacles_along_the_plan)
{
    const CliRunner cli;
    const std::string page = scratch("dynamic.html"), log = scratch("render.log");
    // The dynamic world's moving obstacles with the static plan's pairs: the page draws what it is given.
    BOOST_TEST_REQUIRE(cli.run("render scenarios/paper-dynamic-10.yaml --plan " + kPlan + " --out " + page, log) == 0,
                       CliRunner::slurp(log));
    const Scenario scenario = loadScenario("scenarios/paper-dynamic-10.yaml");
    BOOST_TEST_REQUIRE(scenario.hasMovingObstacles());
    const Plan plan = readPlanFile(kPlan);
    const double stop = std::stod(std::to_string(0.6 * endOf(plan)));
    // Played at 8x from t = 0 until it pauses itself at `stop`: many frames, then exactly the plan at `stop`.
    const nlohmann::json state = pageState(page, "t=0&play=1&speed=8&stop=" + std::to_string(stop), 60000);
    BOOST_TEST(!state.at("playing").get<bool>());
    BOOST_TEST(state.at("frames").get<int>() > 10);
    checkDrawnAt(state, scenario, plan, stop);
    checkDrawnAt(pageState(page, "t=" + std::to_string(stop / 3.0), 2000), scenario, plan,
                 std::stod(std::to_string(stop / 3.0)));
}

BOOST_AUTO_TEST_CASE(the_viewer_needs_a_plan_and_no_picture_options)
{
    const CliRunner cli;
    const std::string page = scratch("never.html"), log = scratch("bad.log");
    fs::remove(page);
    BOOST_TEST(cli.run("render scenarios/paper-static-10.yaml --out " + page, log) == 2);
    BOOST_TEST(CliRunner::slurp(log) == "twinmcs render: --out FILE.html writes the viewer of a plan: give --plan\n");
    BOOST_TEST(cli.run("render scenarios/paper-static-10.yaml --plan " + kPlan + " --scale 2 --out " + page, log) == 2);
    BOOST_TEST(!fs::exists(page));
}
