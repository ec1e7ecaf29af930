// SPDX-License-Identifier: BSD-3-Clause
// PairGuide: the cost-to-go against values computed by hand on tiny worlds, its descent, and its bounds.
#define BOOST_TEST_MODULE pair_guide
#include <boost/test/unit_test.hpp>

#include <twinmcs/guide/GuideCache.h>
#include <twinmcs/guide/PairGuide.h>
#include <twinmcs/model/ModelError.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <memory>
#include <vector>

using namespace twinmcs;

namespace
{
    constexpr double kPi = boost::math::constants::pi<double>();
    // A quarter turn of a pair whose robots are 20 px apart moves each robot 10 * pi / 2 px.
    constexpr double kQuarter = 10.0 * kPi / 2.0;

    PairPose pose(double x, double y, double heading)
    {
        return {Vec2(x, y), heading, 20.0};
    }

    CollisionWorld world(std::vector<Obstacle> obstacles)
    {
        return CollisionWorld(WorldBounds(0.0, 0.0, 200.0, 200.0), obstacles, PairGeometry(5.0, 10.0));
    }

    // Spacing 10 px, 4 headings: on 200 x 200 px the cells sit at 5, 15, ..., 195 in x and y.
    const PairGuideOptions kCoarse(10.0, 4);
}  // namespace

BOOST_AUTO_TEST_CASE(open_world_costs_are_the_travel_along_the_axes_and_near_it_elsewhere)
{
    const CollisionWorld w = world({});
    const PairGuide guide(w, pose(105.0, 105.0, 0.0), kCoarse);
    BOOST_TEST(guide.resolution() == 10.0);
    BOOST_TEST(guide.cellCount() == 20u * 20u * 4u);
    BOOST_TEST(guide.costToGo(pose(105.0, 105.0, 0.0)) == 0.0, boost::test_tools::tolerance(1e-9));
    const auto tol = boost::test_tools::tolerance(1e-4);
    BOOST_TEST(guide.costToGo(pose(135.0, 105.0, 0.0)) == 30.0, tol);
    // Off the axes first-order fast marching over-estimates the Euclidean distance, most near the goal.
    const double diagonal = std::hypot(30.0, 20.0);
    BOOST_TEST(guide.costToGo(pose(135.0, 125.0, 0.0)) >= diagonal);
    BOOST_TEST(guide.costToGo(pose(135.0, 125.0, 0.0)) <= 1.1 * diagonal);
    BOOST_TEST(guide.costToGo(pose(105.0, 105.0, 0.5 * kPi)) == kQuarter, tol);
    BOOST_TEST(guide.costToGo(pose(105.0, 105.0, kPi)) == 2.0 * kQuarter, tol);
    BOOST_TEST(guide.costToGo(pose(105.0, 105.0, -0.5 * kPi)) == kQuarter, tol);
    // Travel and turn together: the Euclidean distance in (x, y, (separation / 2) heading).
    const double mixed = std::hypot(20.0 * std::sqrt(2.0), 2.0 * kQuarter);
    BOOST_TEST(guide.costToGo(pose(125.0, 85.0, kPi)) >= mixed);
    BOOST_TEST(guide.costToGo(pose(125.0, 85.0, kPi)) <= 1.2 * mixed);
    // Between cells: the nearest cell's cost plus the travel to it.
    BOOST_TEST(guide.costToGo(pose(108.0, 105.0, 0.0)) == 3.0, tol);
    BOOST_TEST(guide.reachedCount() > 0u);
    BOOST_TEST(guide.memoryBytes() >= guide.cellCount() * 8u);
}

BOOST_AUTO_TEST_CASE(far_from_the_goal_the_cost_is_nearly_euclidean_in_every_direction)
{
    // Unlike Dijkstra on the 8-neighbour grid (octile distances, up to 8 % long at 22.5 degrees).
    const CollisionWorld w = world({});
    const PairGuide guide(w, pose(40.0, 40.0, 0.0), PairGuideOptions(2.5, 16));
    for (const double angle : {0.0, 0.2, 0.3927, 0.6, 0.7854})
    {
        const double cost = guide.costToGo(pose(40.0 + 120.0 * std::cos(angle), 40.0 + 120.0 * std::sin(angle), 0.0));
        BOOST_TEST(cost >= 120.0 - 1e-6, "angle " << angle);
        BOOST_TEST(cost <= 1.03 * 120.0, "angle " << angle);
    }
}

BOOST_AUTO_TEST_CASE(a_wall_makes_the_guide_go_round_it)
{
    // A wall x = 95..115 from the floor up to y = 150: the pair must pass above it, its centre at y >= 155.
    const CollisionWorld w = world({Obstacle::rectangle(Vec2(105.0, 75.0), Vec2(20.0, 150.0), 0.0)});
    const PairGuide guide(w, pose(50.0, 105.0, 0.0), PairGuideOptions(5.0, 16));
    const double cost = guide.costToGo(pose(160.0, 105.0, 0.0));
    // The shortest centre path passes over [95, 115] x {155}: 2 hypot(45, 50) + 20 px at least.
    const double lowerBound = 2.0 * std::hypot(45.0, 50.0) + 20.0;
    BOOST_TEST(std::isfinite(cost));
    BOOST_TEST(cost >= lowerBound);
    BOOST_TEST(cost <= 1.3 * lowerBound);
}

BOOST_AUTO_TEST_CASE(descent_follows_certified_edges_to_the_goal)
{
    const CollisionWorld w = world({Obstacle::rectangle(Vec2(105.0, 75.0), Vec2(20.0, 150.0), 0.0),
                                    Obstacle::circle(Vec2(150.0, 160.0), 12.0)});
    const PairPose goal = pose(50.0, 105.0, 0.3);
    const PairGuide guide(w, goal, PairGuideOptions(5.0, 16));
    std::vector<PairPose> chain(400);
    const PairPose from = pose(161.0, 104.0, 1.2);
    const std::size_t n = guide.descent(from, chain.data(), chain.size());
    BOOST_TEST_REQUIRE(n >= 2u);
    BOOST_TEST(chain[n - 1].center == goal.center);
    BOOST_TEST(chain[n - 1].heading == goal.heading);
    double previous = guide.costToGo(chain[0]);
    for (std::size_t i = 1; i < n; ++i)
    {
        const double now = guide.costToGo(chain[i]);
        BOOST_TEST(now < previous, "step " << i);
        previous = now;
        // Independently of the build's clearance test: the edge, sampled finely, keeps clear of everything.
        for (int u = 0; u <= 50; ++u)
        {
            const double f = u / 50.0;
            PairPose p = chain[i - 1];
            p.center = (1.0 - f) * chain[i - 1].center + f * chain[i].center;
            double turn = std::remainder(chain[i].heading - chain[i - 1].heading, 2.0 * kPi);
            p.heading = chain[i - 1].heading + f * turn;
            BOOST_TEST_REQUIRE(w.clearance(p) > 0.0, "edge " << i << " at " << f);
        }
    }
}

BOOST_AUTO_TEST_CASE(a_sealed_goal_is_unreachable)
{
    // A closed box around the goal, walls 10 px thick, corners overlapping.
    const CollisionWorld w = world({Obstacle::rectangle(Vec2(100.0, 60.0), Vec2(100.0, 10.0), 0.0),
                                    Obstacle::rectangle(Vec2(100.0, 140.0), Vec2(100.0, 10.0), 0.0),
                                    Obstacle::rectangle(Vec2(55.0, 100.0), Vec2(10.0, 90.0), 0.0),
                                    Obstacle::rectangle(Vec2(145.0, 100.0), Vec2(10.0, 90.0), 0.0)});
    const PairGuide guide(w, pose(100.0, 100.0, 0.0), PairGuideOptions(5.0, 16));
    BOOST_TEST(std::isfinite(guide.costToGo(pose(100.0, 100.0, 0.0))));
    BOOST_TEST(std::isinf(guide.costToGo(pose(20.0, 20.0, 0.0))));
    BOOST_TEST(std::isinf(guide.costToGo(pose(180.0, 170.0, 1.0))));
    std::vector<PairPose> chain(10);
    BOOST_TEST(guide.descent(pose(20.0, 20.0, 0.0), chain.data(), chain.size()) == 0u);
    // Only the inside of the box is reached.
    BOOST_TEST(guide.reachedCount() < guide.cellCount() / 4);
}

BOOST_AUTO_TEST_CASE(the_cell_budget_coarsens_the_lattice)
{
    const CollisionWorld w = world({});
    const PairGuide guide(w, pose(105.0, 105.0, 0.0), PairGuideOptions(0.0, 32, 10000));
    BOOST_TEST(guide.cellCount() <= 10000u);
    BOOST_TEST(guide.resolution() >= std::sqrt(200.0 * 200.0 * 32.0 / 10000.0) - 1e-9);
}

BOOST_AUTO_TEST_CASE(options_are_validated)
{
    BOOST_CHECK_EXCEPTION(PairGuideOptions(-1.0), ModelError,
                          [](const ModelError &e) { return std::string(e.what()).find("guide_resolution") != std::string::npos; });
    BOOST_CHECK_EXCEPTION(PairGuideOptions(0.0, 3), ModelError,
                          [](const ModelError &e) { return std::string(e.what()).find("got 3") != std::string::npos; });
    BOOST_CHECK_THROW(PairGuideOptions(0.0, 32, 999), ModelError);
}

BOOST_AUTO_TEST_CASE(the_cache_shares_one_build_per_world_goal_and_options)
{
    auto w = std::make_shared<const CollisionWorld>(WorldBounds(0.0, 0.0, 200.0, 200.0), std::vector<Obstacle>{},
                                                    PairGeometry(5.0, 10.0));
    bool built = false;
    const auto a = GuideCache::get(w, pose(105.0, 105.0, 0.0), kCoarse, &built);
    BOOST_TEST(built);
    const auto b = GuideCache::get(w, pose(105.0, 105.0, 0.0), kCoarse, &built);
    BOOST_TEST(!built);
    BOOST_TEST(a.get() == b.get());
    GuideCache::get(w, pose(95.0, 105.0, 0.0), kCoarse, &built);
    BOOST_TEST(built);
}

BOOST_AUTO_TEST_CASE(a_stopped_build_is_incomplete_and_not_cached)
{
    auto w = std::make_shared<const CollisionWorld>(WorldBounds(0.0, 0.0, 200.0, 200.0), std::vector<Obstacle>{},
                                                    PairGeometry(5.0, 10.0));
    const PairGuideOptions fine(2.5, 16);
    unsigned int polls = 0;
    const PairGuide stopped(*w, pose(105.0, 105.0, 0.0), fine, [&polls] { return ++polls >= 2; });
    BOOST_TEST(!stopped.complete());
    BOOST_TEST(polls == 2u);
    BOOST_TEST(stopped.reachedCount() < stopped.cellCount());
    const PairGuide whole(*w, pose(105.0, 105.0, 0.0), fine, [] { return false; });
    BOOST_TEST(whole.complete());
    BOOST_TEST(whole.reachedCount() > stopped.reachedCount());

    GuideCache::clear();
    bool built = false;
    const auto first = GuideCache::get(w, pose(105.0, 105.0, 0.0), fine, &built, [] { return true; });
    BOOST_TEST(built);
    BOOST_TEST(!first->complete());
    const auto second = GuideCache::get(w, pose(105.0, 105.0, 0.0), fine, &built);
    BOOST_TEST(built);
    BOOST_TEST(second->complete());
}

BOOST_AUTO_TEST_CASE(nearest_where_walks_the_lattice_to_the_nearest_target_pose)
{
    const CollisionWorld w = world({});
    const PairGuide guide(w, pose(105.0, 105.0, 0.0), kCoarse);
    const auto free = [](const PairPose &) { return 1e9; };
    const auto east = [](const PairPose &p) { return p.center.x() >= 150.0; };
    // Straight east from (105, 105) along the cells at 105 (or 115), ..., 155: 50 px in all.
    const PairPose from = pose(105.0, 105.0, 0.0);
    const std::vector<PairPose> path = guide.nearestWhere(from, free, east, 10000);
    BOOST_TEST_REQUIRE(path.size() >= 5u);
    BOOST_TEST(PairGuide::travel(from, path.front()) <= 10.0 + 1e-9);
    double travel = PairGuide::travel(from, path.front());
    for (std::size_t i = 0; i < path.size(); ++i)
    {
        BOOST_TEST(path[i].center.y() == 105.0, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(path[i].heading == 0.0);
        if (i > 0)
        {
            BOOST_TEST(path[i].center.x() == path[i - 1].center.x() + 10.0, boost::test_tools::tolerance(1e-9));
            travel += PairGuide::travel(path[i - 1], path[i]);
        }
    }
    BOOST_TEST(path.back().center.x() == 155.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(travel == 50.0, boost::test_tools::tolerance(1e-9));
    // Nothing satisfies the target: empty, after the cell budget or the whole lattice.
    BOOST_TEST(guide.nearestWhere(pose(105.0, 105.0, 0.0), free, [](const PairPose &) { return false; }, 50).empty());
}

BOOST_AUTO_TEST_CASE(nearest_where_keeps_clear_of_bodies_the_guide_does_not_know)
{
    const CollisionWorld w = world({});
    const PairGuide guide(w, pose(105.0, 105.0, 0.0), kCoarse);
    // A disc of radius 10 at (130, 105) on the way east; the pair reaches 15 px from its stick centre, so its
    // clearance from the disc is at least the centres' distance less 25.
    const Vec2 disc(130.0, 105.0);
    const auto clearance = [&](const PairPose &p) { return (p.center - disc).norm() - 25.0; };
    const auto east = [](const PairPose &p) { return p.center.x() >= 150.0; };
    const PairPose from = pose(105.0, 75.0, 0.0);
    const std::vector<PairPose> path = guide.nearestWhere(from, clearance, east, 10000);
    BOOST_TEST_REQUIRE(path.size() >= 2u);
    BOOST_TEST(path.back().center.x() >= 150.0);
    double travel = PairGuide::travel(from, path.front());
    for (std::size_t i = 0; i < path.size(); ++i)
    {
        BOOST_TEST(clearance(path[i]) > 0.0, "pose " << i);
        if (i == 0)
            continue;
        const double sweep = (path[i].center - path[i - 1].center).norm() +
                             15.0 * std::abs(std::remainder(path[i].heading - path[i - 1].heading, 2.0 * kPi));
        BOOST_TEST(clearance(path[i - 1]) + clearance(path[i]) > sweep, "edge " << i);
        travel += PairGuide::travel(path[i - 1], path[i]);
    }
    // Straight east from (105, 75) the pair would be 30 px from the disc's centre: clear. From (105, 95) it
    // could not pass; the path there goes round.
    BOOST_TEST(travel == 50.0, boost::test_tools::tolerance(1e-9));
    const std::vector<PairPose> round = guide.nearestWhere(pose(105.0, 95.0, 0.0), clearance, east, 10000);
    BOOST_TEST_REQUIRE(!round.empty());
    double roundTravel = PairGuide::travel(pose(105.0, 95.0, 0.0), round.front());
    for (std::size_t i = 1; i < round.size(); ++i)
        roundTravel += PairGuide::travel(round[i - 1], round[i]);
    BOOST_TEST(roundTravel > 50.0);
    for (const PairPose &p : round)
        BOOST_TEST(clearance(p) > 0.0);
}
