// SPDX-License-Identifier: BSD-3-Clause
// generateWorld: every kind is the same for the same request and (for the random kinds) differs between seeds;
// starts and goals are clear of the obstacles; bad options are refused naming the value.
#define BOOST_TEST_MODULE test_worlds_world_generator
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioWriter.h>
#include <twinmcs/worlds/WorldGenerator.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <limits>

using namespace twinmcs;

namespace
{
    WorldRequest request(const std::string &kind, std::uint64_t seed)
    {
        WorldRequest r;
        r.kind = kind;
        r.seed = seed;
        return r;
    }

    std::string textOf(const WorldRequest &r)
    {
        return worldFileText(generateWorld(r), generateCommand(r));
    }

    std::string refusal(const WorldRequest &r)
    {
        try
        {
            generateWorld(r);
        }
        catch (const ompl::Exception &e)
        {
            return e.what();
        }
        return "(generated)";
    }

    /** The distance from `p` to obstacle `o` at t = 0 (0 inside it), px. */
    double distanceTo(const Obstacle &o, const Vec2 &p)
    {
        if (o.shape() == Obstacle::Shape::Circle)
            return std::max(0.0, (p - o.center()).norm() - o.radius());
        const std::vector<Vec2> &v = o.outline();
        double d = std::numeric_limits<double>::infinity();
        bool inside = false;
        for (std::size_t k = 0, prev = v.size() - 1; k < v.size(); prev = k++)
        {
            const Vec2 a = v[prev], b = v[k], e = b - a;
            const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
            d = std::min(d, (p - (a + t * e)).norm());
            if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) / (b.y() - a.y()) * e.x())
                inside = !inside;
        }
        return inside ? 0.0 : d;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(every_kind_is_repeatable_and_the_random_ones_follow_the_seed)
{
    for (const std::string &kind : worldKinds())
    {
        BOOST_TEST_CONTEXT(kind)
        {
            WorldRequest a = request(kind, 3), b = request(kind, 4);
            if (kind == "scale")
                a.obstacles = b.obstacles = 200;
            BOOST_TEST(textOf(a) == textOf(a));
            const bool random = kind == "paper" || kind == "circles" || kind == "maze" || kind == "scale";
            BOOST_TEST((writeScenarioYaml(generateWorld(a).scenario) != writeScenarioYaml(generateWorld(b).scenario)) ==
                       random);
        }
    }
}

BOOST_AUTO_TEST_CASE(paper_worlds_keep_their_obstacles_off_the_starts_and_goals)
{
    for (const bool moving : {false, true})
        for (std::size_t count = 8; count <= 15; ++count)
            for (std::uint64_t seed = 1; seed <= 5; ++seed)
            {
                WorldRequest r = request("paper", seed);
                r.obstacles = count;
                r.moving = moving;
                const Scenario s = generateWorld(r).scenario;
                BOOST_TEST(s.obstacles().size() == count);
                BOOST_TEST(s.hasMovingObstacles() == moving, "seed " << seed << " count " << count);
                BOOST_TEST(s.pairs().size() == 2u);
                // Every robot of every start and goal is at least 6 px clear of every obstacle where it starts
                // and where it is at the far end of its track (pingpong: half a period later).
                for (const PairSpec &pair : s.pairs())
                    for (const Vec2 &robot : {pair.start().i, pair.start().j, pair.goal().i, pair.goal().j})
                        for (const Obstacle &o : s.obstacles())
                        {
                            BOOST_TEST(distanceTo(o, robot) - s.robot().radius() >= 6.0);
                            if (!o.motion().isStatic())
                            {
                                const Vec2 end = o.motion().points().back() - o.motion().points().front();
                                BOOST_TEST(distanceTo(o, robot - end) - s.robot().radius() >= 6.0);
                            }
                        }
            }
}

BOOST_AUTO_TEST_CASE(options_a_kind_does_not_take_or_out_of_range_are_refused)
{
    WorldRequest r = request("paper", 1);
    r.obstacles = 7;
    BOOST_TEST(refusal(r) == "--obstacles of paper must be 8 to 15, got 7");
    r = request("maze", 1);
    r.moving = true;
    BOOST_TEST(refusal(r) == "--moving does not apply to kind maze");
    r = request("cup", 1);
    r.pairs = 3;
    BOOST_TEST(refusal(r) == "--pairs of cup must be 1 to 2, got 3");
    r = request("circles", 1);
    r.query = 4;
    BOOST_TEST(refusal(r) == "--query of circles must be 1 to 3, got 4");
    BOOST_TEST(refusal(request("forest", 1)) ==
               "unknown kind 'forest' (kinds: paper, circles, maze, cup, utrap, door, parked, sealed, scale)");
}

BOOST_AUTO_TEST_CASE(the_command_line_names_the_options_given)
{
    WorldRequest r = request("circles", 50);
    r.obstacles = 50;
    r.query = 2;
    BOOST_TEST(generateCommand(r) == "twinmcs generate circles --seed 50 --obstacles 50 --query 2");
    r = request("door", 9);
    r.pairs = 2;
    BOOST_TEST(generateCommand(r) == "twinmcs generate door --pairs 2");
}
