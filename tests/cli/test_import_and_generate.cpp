// SPDX-License-Identifier: BSD-3-Clause
// `twinmcs import-map` and `twinmcs generate` end to end: the shipped worlds are what `twinmcs generate` writes
// (byte for byte), an imported map of rooms and doors plans and validates, and bad maps and options exit 2
// with one message and write nothing.
#define BOOST_TEST_MODULE import_and_generate
#include <boost/test/unit_test.hpp>

#include "CliRunner.h"

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/worlds/WorldGenerator.h>

#include <boost/filesystem.hpp>

#include <string>
#include <unistd.h>

using namespace twinmcs;
namespace fs = boost::filesystem;

namespace
{
    std::string scratch(const std::string &name)
    {
        const fs::path dir = fs::temp_directory_path() / ("twinmcs-import-generate-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        return (dir / name).string();
    }

    /** The command line of `request` without the leading "twinmcs ". */
    std::string argumentsOf(const WorldRequest &request)
    {
        return generateCommand(request).substr(std::string("twinmcs ").size());
    }

    std::string trimmed(const std::string &text)
    {
        return text.substr(0, text.find_last_not_of('\n') + 1);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_shipped_worlds_are_what_generate_writes)
{
    const CliRunner cli;
    std::size_t compared = 0;
    for (const WorldRequest &request : shippedWorldRequests())
    {
        const std::string out = scratch("world.yaml");
        fs::remove(out);
        BOOST_TEST_REQUIRE(cli.run(argumentsOf(request) + " --out " + out) == 0, generateCommand(request));
        const std::string name = generateWorld(request).fileName;
        BOOST_TEST(CliRunner::slurp(out) == CliRunner::slurp("scenarios/worlds/" + name),
                   "scenarios/worlds/" << name << " differs from `" << generateCommand(request) << "`");
        ++compared;
    }
    BOOST_TEST(compared == 18u);
}

BOOST_AUTO_TEST_CASE(generate_is_repeatable_and_refuses_bad_options)
{
    const CliRunner cli;
    const std::string a = scratch("a.yaml"), b = scratch("b.yaml"), log = scratch("generate.log");
    BOOST_TEST_REQUIRE(cli.run("generate paper --seed 5 --obstacles 12 --moving --out " + a) == 0);
    BOOST_TEST_REQUIRE(cli.run("generate paper --seed 5 --obstacles 12 --moving --out -", b) == 0);
    BOOST_TEST(CliRunner::slurp(a) == CliRunner::slurp(b));
    BOOST_TEST(loadScenario(a).hasMovingObstacles());
    const std::string none = scratch("none.yaml");
    fs::remove(none);
    BOOST_TEST(cli.run("generate paper --obstacles 30 --out " + none, log) == 2);
    BOOST_TEST(trimmed(CliRunner::slurp(log)) == "twinmcs generate: --obstacles of paper must be 8 to 15, got 30");
    BOOST_TEST(cli.run("generate forest --out " + none, log) == 2);
    BOOST_TEST(cli.run("generate maze --pairs 2 --out " + none, log) == 2);
    BOOST_TEST(trimmed(CliRunner::slurp(log)) == "twinmcs generate: --pairs does not apply to kind maze");
    BOOST_TEST(!fs::exists(none));
}

BOOST_AUTO_TEST_CASE(an_imported_map_of_rooms_plans_and_validates)
{
    const CliRunner cli;
    const std::string prefix = scratch("rooms");
    BOOST_TEST_REQUIRE(std::system(("/usr/bin/python3 scripts/make-rooms-map.py '" + prefix + "' --cells 200").c_str()) == 0);
    const std::string scenario = scratch("rooms-scenario.yaml"), log = scratch("import.log");
    // 200 x 200 cells of 0.05 m, origin (-5, -5) m: from the lower left room through its door, along the
    // corridor and into the upper right room; a pair across the corridor.
    BOOST_TEST_REQUIRE(cli.run("import-map " + prefix + ".yaml --pair -1.5,-2,0,1,3.5,0 --pair -4,0,1.5708,4,0,0 "
                               "--out " + scenario, log) == 0, CliRunner::slurp(log));
    const Scenario s = loadScenario(scenario);
    BOOST_TEST(s.bounds().width() == 200.0);
    BOOST_TEST(s.pairs().size() == 2u);
    BOOST_TEST(s.obstacles().size() > 10u);
    const std::string plan = scratch("rooms-plan.json");
    BOOST_TEST_REQUIRE(cli.run("plan " + scenario + " --planner rrtconnect --seed 3 --time-limit 60 --out " + plan,
                               log) == 0, CliRunner::slurp(log));
    BOOST_TEST(cli.run("validate " + scenario + " " + plan, log) == 0, CliRunner::slurp(log));
}

BOOST_AUTO_TEST_CASE(bad_maps_and_poses_exit_2_with_one_message_and_write_nothing)
{
    const CliRunner cli;
    const std::string out = scratch("never.yaml"), log = scratch("bad.log");
    fs::remove(out);
    const std::string good = " --pair 0,-1.5,0,2.5,-1.5,0 --robot-radius 0.2 --stick-length 0.6 --stick-width 0.2";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"tests/data/maps/bad/missing-image.yaml" + good,
         "tests/data/maps/bad/missing-image.yaml: image: 'tests/data/maps/bad/nothing.pgm' does not exist or is not a file"},
        {"tests/data/maps/bad/unreadable-image.yaml" + good,
         "tests/data/maps/bad/garbage.pgm: is not an 8-bit PGM (P5, P2) or PNG image"},
        {"tests/data/maps/bad/occupied-thresh.yaml" + good,
         "tests/data/maps/bad/occupied-thresh.yaml: occupied_thresh: must be in [0, 1], got 1.5"},
        {"tests/data/maps/tiny.yaml --pair 0,1,0,2.5,-1.5,0 --robot-radius 0.2 --stick-length 0.6 --stick-width 0.2",
         "tests/data/maps/tiny.yaml: --pair 1: start: the pair at (0, 1) m overlaps occupied cell (column 1, row 5 "
         "from the bottom left)"},
        {"tests/data/maps/tiny.yaml --pair 0,1,0 ", "--pair needs six numbers SX,SY,SH,GX,GY,GH (metres, radians), got '0,1,0'"},
        {"tests/data/maps/tiny.yaml" + good + " --unknown maybe", "--unknown must be occupied or free, got 'maybe'"}};
    for (const auto &[args, message] : cases)
    {
        BOOST_TEST(cli.run("import-map " + args + " --out " + out, log) == 2, args);
        BOOST_TEST(trimmed(CliRunner::slurp(log)) == "twinmcs import-map: " + message);
        BOOST_TEST(!fs::exists(out));
    }
    BOOST_TEST(cli.run("import-map tests/data/maps/tiny.yaml" + good + " --out " + out, log) == 0,
               CliRunner::slurp(log));
    BOOST_TEST(loadScenario(out).obstacles().size() > 0u);
}
