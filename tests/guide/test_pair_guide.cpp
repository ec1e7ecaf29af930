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
