// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE validate_and_render_commands
#include <boost/test/unit_test.hpp>

#include "CliRunner.h"

#include <twinmcs/io/PlanJson.h>

#include <boost/filesystem.hpp>

#include <fstream>
#include <string>

using namespace twinmcs;

namespace
{
    std::string scratch(const std::string &name)
    {
        const auto dir = boost::filesystem::temp_directory_path() / "twinmcs-validate-tests";
        boost::filesystem::create_directories(dir);
        return (dir / name).string();
    }
}  // namespace

BOOST_AUTO_TEST_CASE(validate_exit_codes)
{
    const CliRunner cli;
    const std::string plan = scratch("gap.json");
    BOOST_TEST_REQUIRE(cli.run("plan scenarios/narrow-gap.yaml --planner rrtconnect --seed 2 --out " + plan) == 0);
    BOOST_TEST(cli.run("validate scenarios/narrow-gap.yaml " + plan) == 0);

    // Teleport the pair straight through the wall: both waypoints kept clear, the motion is not.
    Plan bad = readPlanFile(plan);
    auto &w = bad.pairs.front().waypoints;
    const Waypoint first = w.front(), last = w.back();
    const double dt = 1000.0;
    w = {first, {first[0] + dt, last[1], last[2], last[3], last[4]}};
    const std::string badPath = scratch("gap-teleport.json");
    writePlanFile(bad, badPath);
    const std::string log = scratch("validate.log");
    BOOST_TEST(cli.run("validate scenarios/narrow-gap.yaml " + badPath, log) == 1);
    BOOST_TEST(!CliRunner::slurp(log).empty());

    // Unreadable input: exit 2.
    const std::string garbage = scratch("garbage.json");
    std::ofstream(garbage) << "{not json";
    BOOST_TEST(cli.run("validate scenarios/narrow-gap.yaml " + garbage) == 2);
    BOOST_TEST(cli.run("validate scenarios/does-not-exist.yaml " + plan) == 2);
    BOOST_TEST(cli.run("validate scenarios/narrow-gap.yaml") == 2);
}

BOOST_AUTO_TEST_CASE(render_writes_png_and_svg)
{
    const CliRunner cli;
    const std::string plan = scratch("open.json");
    BOOST_TEST_REQUIRE(cli.run("plan scenarios/open.yaml --planner rrtconnect --out " + plan) == 0);
    const std::string png = scratch("open.png"), svg = scratch("open.svg");
    boost::filesystem::remove(png);
    boost::filesystem::remove(svg);
    BOOST_TEST(cli.run("render scenarios/open.yaml --plan " + plan + " --out " + png) == 0);
    BOOST_TEST(CliRunner::slurp(png).substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
    BOOST_TEST(cli.run("render scenarios/open.yaml --out " + svg) == 0);
    BOOST_TEST(CliRunner::slurp(svg).find("<svg") != std::string::npos);
    const std::string bmp = scratch("open.bmp");
    BOOST_TEST(cli.run("render scenarios/open.yaml --out " + bmp) == 2);
    BOOST_TEST(!boost::filesystem::exists(bmp));
}
