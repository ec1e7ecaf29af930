// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE scenario_writer
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/io/ScenarioWriter.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using twinmcs::Obstacle;
using twinmcs::ObstacleMotion;
using twinmcs::PairPlacement;
using twinmcs::PairSpec;
using twinmcs::Scenario;
using twinmcs::Vec2;

namespace
{
    /** True if the two scenarios are equal in every value the file format holds, bit for bit. */
    bool same(const Scenario &a, const Scenario &b)
    {
        if (a.name() != b.name() || a.bounds().xmin() != b.bounds().xmin() || a.bounds().ymin() != b.bounds().ymin() ||
            a.bounds().xmax() != b.bounds().xmax() || a.bounds().ymax() != b.bounds().ymax() ||
            a.robot().radius() != b.robot().radius() || a.robot().maxSpeed() != b.robot().maxSpeed() ||
            a.stick().length() != b.stick().length() || a.stick().width() != b.stick().width() ||
            a.stick().tolerance() != b.stick().tolerance() || a.goalTolerance() != b.goalTolerance() ||
            a.obstacles().size() != b.obstacles().size() || a.pairs().size() != b.pairs().size())
            return false;
        for (std::size_t k = 0; k < a.obstacles().size(); ++k)
        {
            const Obstacle &x = a.obstacles()[k], &y = b.obstacles()[k];
            const ObstacleMotion &m = x.motion(), &n = y.motion();
            if (x.shape() != y.shape() || x.center() != y.center() || x.radius() != y.radius() ||
                x.size() != y.size() || x.angle() != y.angle() || x.outline() != y.outline() ||
                m.type() != n.type() || m.velocity() != n.velocity() || m.points() != n.points() ||
                m.speed() != n.speed() || m.cycle() != n.cycle())
                return false;
        }
        for (std::size_t k = 0; k < a.pairs().size(); ++k)
        {
            const PairSpec &p = a.pairs()[k], &q = b.pairs()[k];
            if (p.name() != q.name() || p.start().i != q.start().i || p.start().j != q.start().j ||
                p.goal().i != q.goal().i || p.goal().j != q.goal().j)
                return false;
        }
        return true;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(every_shipped_scenario_reads_back_the_same)
{
    std::vector<fs::path> files;
    for (const char *dir : {"scenarios", "scenarios/worlds"})
        for (const fs::directory_entry &entry : fs::directory_iterator(dir))
            if (entry.path().extension() == ".yaml")
                files.push_back(entry.path());
    BOOST_TEST(files.size() >= 13u);
    for (const fs::path &file : files)
    {
        BOOST_TEST_CONTEXT(file.string())
        {
            const Scenario original = twinmcs::loadScenario(file.string());
            const std::string text = twinmcs::writeScenarioYaml(original);
            const Scenario back = twinmcs::parseScenario(text, "<written>");
            BOOST_TEST(same(original, back));
            BOOST_TEST(twinmcs::writeScenarioYaml(back) == text);
        }
    }
}

BOOST_AUTO_TEST_CASE(numbers_are_short_and_exact)
{
    const double third = 1.0 / 3.0, tiny = 1e-300, huge = 1.5e300;
    const Scenario s("numbers", twinmcs::WorldBounds(-0.5, 0.0, 550.0, 1e6), twinmcs::RobotSpec(5.0, 20.0),
                     twinmcs::StickSpec(20.0, 10.0, 0.5), 2.0,
                     {Obstacle::circle(Vec2(12.3, 0.1), third),
                      Obstacle::rectangle(Vec2(tiny, huge), Vec2(40.0, 60.0), -0.3,
                                          ObstacleMotion::linear(Vec2(3.0, -2.0))),
                      Obstacle::circle(Vec2(200.0, 300.0), 15.0,
                                       ObstacleMotion::waypoints({Vec2(200.0, 300.0), Vec2(200.0, 100.0)}, 10.0,
                                                                 ObstacleMotion::Cycle::PingPong)),
                      Obstacle::polygon({Vec2(400.0, 50.0), Vec2(460.0, 60.0), Vec2(430.0, 120.0)})},
                     {PairSpec("null", PairPlacement{Vec2(40.0, 60.0), Vec2(60.0, 60.0)},
                               PairPlacement{Vec2(480.0, 330.0), Vec2(500.0, 330.0)})});
    const std::string text = twinmcs::writeScenarioYaml(s);
    BOOST_TEST(text.find("bounds: [-0.5, 0, 550, 1000000]") != std::string::npos);
    BOOST_TEST(text.find("{type: circle, center: [12.3, 0.1], radius: 0.3333333333333333}") != std::string::npos);
    BOOST_TEST(text.find("angle: -0.3, motion: {type: linear, velocity: [3, -2]}") != std::string::npos);
    BOOST_TEST(text.find("motion: {type: waypoints, points: [[200, 300], [200, 100]], speed: 10, cycle: pingpong}") !=
               std::string::npos);
    BOOST_TEST(text.find("{type: polygon, points: [[400, 50], [460, 60], [430, 120]]}") != std::string::npos);
    BOOST_TEST(text.find("name: \"null\"") != std::string::npos);
    BOOST_TEST(same(s, twinmcs::parseScenario(text, "<written>")));
}

BOOST_AUTO_TEST_CASE(no_obstacles_is_an_empty_list)
{
    const Scenario s("open", twinmcs::WorldBounds(0.0, 0.0, 550.0, 400.0), twinmcs::RobotSpec(5.0, 20.0),
                     twinmcs::StickSpec(20.0, 10.0, 0.5), 2.0, {},
                     {PairSpec("pair1", PairPlacement{Vec2(40.0, 60.0), Vec2(60.0, 60.0)},
                               PairPlacement{Vec2(480.0, 330.0), Vec2(500.0, 330.0)})});
    const std::string text = twinmcs::writeScenarioYaml(s);
    BOOST_TEST(text.find("obstacles: []\n") != std::string::npos);
    BOOST_TEST(same(s, twinmcs::parseScenario(text, "<written>")));
}
