// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE collision_world
#include <boost/test/unit_test.hpp>

#include <twinmcs/collision/CollisionWorld.h>
#include <twinmcs/collision/PlanarGeometry.h>
#include <twinmcs/model/ModelError.h>

#include "collision/StaticBroadphase.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <set>
#include <thread>
#include <vector>

using twinmcs::CollisionWorld;
using twinmcs::ConvexPiece;
using twinmcs::Obstacle;
using twinmcs::ObstacleMotion;
using twinmcs::PairGeometry;
using twinmcs::PairPose;
using twinmcs::Vec2;
using twinmcs::WorldBounds;

// Every heap allocation of this program is counted, so that the tests can show that queries make none.
namespace
{
    std::atomic<std::size_t> allocationCount{0};
}  // namespace

// Kept out of line so that the compiler does not pair an inlined delete's free() with a new expression.
[[gnu::noinline]] void *operator new(std::size_t size)
{
    ++allocationCount;
    if (void *p = std::malloc(size == 0 ? 1 : size))
    {
        return p;
    }
    throw std::bad_alloc();
}

[[gnu::noinline]] void operator delete(void *p) noexcept
{
    std::free(p);
}

[[gnu::noinline]] void operator delete(void *p, std::size_t) noexcept
{
    std::free(p);
}

namespace
{
    const PairGeometry kPair(5.0, 10.0);

    PairPose pose(double x, double y, double heading, double separation = 20.0)
    {
        return {Vec2(x, y), heading, separation};
    }

    // The piece moved by offset, as a static piece.
    ConvexPiece moved(const ConvexPiece &piece, const Vec2 &offset)
    {
        if (piece.isCircle())
        {
            return ConvexPiece::circle(piece.center() + offset, piece.radius(), piece.obstacle(), ObstacleMotion());
        }
        std::vector<Vec2> v = piece.vertices();
        for (Vec2 &p : v)
        {
            p += offset;
        }
        return ConvexPiece::polygon(std::move(v), piece.obstacle(), ObstacleMotion());
    }

    // Every piece of the world at its place at time t.
    std::vector<ConvexPiece> piecesAt(const CollisionWorld &world, double t)
    {
        std::vector<ConvexPiece> out;
        for (const ConvexPiece &piece : world.pieces())
        {
            out.push_back(moved(piece, piece.motion().displacementAt(t)));
        }
        return out;
    }

    // Brute force: the exact distance between the pair and one (static) piece, from the planar primitives.
    double pieceDistance(const PairGeometry &g, const PairPose &p, const ConvexPiece &piece)
    {
        const double r = g.robotRadius();
        const auto stick = g.stickCorners(p);
        if (piece.isCircle())
        {
            return std::min({twinmcs::discDiscDistance(p.robotI(), r, piece.center(), piece.radius()),
                             twinmcs::discDiscDistance(p.robotJ(), r, piece.center(), piece.radius()),
                             twinmcs::discConvexDistance(piece.center(), piece.radius(), stick.data(), stick.size())});
        }
        const auto &v = piece.vertices();
        return std::min({twinmcs::discConvexDistance(p.robotI(), r, v.data(), v.size()),
                         twinmcs::discConvexDistance(p.robotJ(), r, v.data(), v.size()),
                         twinmcs::convexDistance(stick.data(), stick.size(), v.data(), v.size())});
    }

    double bruteClearance(const PairGeometry &g, const PairPose &p, const std::vector<ConvexPiece> &pieces)
    {
        double best = CollisionWorld::kNoCap;
        for (const ConvexPiece &piece : pieces)
        {
            best = std::min(best, pieceDistance(g, p, piece));
        }
        return best;
    }

    // A star-shaped simple polygon around c.
    std::vector<Vec2> randomStar(std::mt19937 &rng, const Vec2 &c, std::size_t n, double rmin, double rmax)
    {
        std::uniform_real_distribution<double> radius(rmin, rmax), jitter(-0.3, 0.3);
        std::vector<Vec2> poly;
        for (std::size_t k = 0; k < n; ++k)
        {
            const double a = 2.0 * M_PI * (static_cast<double>(k) + 0.5 + jitter(rng)) / static_cast<double>(n);
            const double r = radius(rng);
            poly.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
        }
        return poly;
    }

    // 1000 random obstacles in a 1000 x 1000 world: circles, rotated rectangles, concave polygons, about 5 %
    // of them moving.
    std::vector<Obstacle> randomObstacles(unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u01(0.0, 1.0), coord(0.0, 1000.0), angle(-M_PI, M_PI);
        std::uniform_int_distribution<std::size_t> count(3, 8);
        std::vector<Obstacle> obstacles;
        for (int k = 0; k < 1000; ++k)
        {
            const Vec2 c(coord(rng), coord(rng));
            ObstacleMotion motion;
            const double m = u01(rng);
            if (m < 0.03)
            {
                motion = ObstacleMotion::linear(Vec2(10.0 * u01(rng) - 5.0, 10.0 * u01(rng) - 5.0));
            }
            else if (m < 0.05)
            {
                motion = ObstacleMotion::waypoints({c, c + Vec2(30, 0), c + Vec2(30, 30)}, 5.0,
                                                   u01(rng) < 0.5 ? ObstacleMotion::Cycle::Loop
                                                                  : ObstacleMotion::Cycle::PingPong);
            }
            const double s = u01(rng);
            if (s < 0.4)
            {
                obstacles.push_back(Obstacle::circle(c, 3.0 + 12.0 * u01(rng), motion));
            }
            else if (s < 0.75)
            {
                obstacles.push_back(
                    Obstacle::rectangle(c, Vec2(4.0 + 26.0 * u01(rng), 4.0 + 26.0 * u01(rng)), angle(rng), motion));
            }
            else
            {
                std::vector<Vec2> poly = randomStar(rng, c, count(rng), 3.0, 20.0);
                if (motion.type() == ObstacleMotion::Type::Waypoints)
                {
                    // A polygon's reference point is its first vertex.
                    motion = ObstacleMotion::waypoints({poly[0], poly[0] + Vec2(30, 0)}, 5.0,
                                                       ObstacleMotion::Cycle::PingPong);
                }
                obstacles.push_back(Obstacle::polygon(std::move(poly), motion));
            }
        }
        return obstacles;
    }

    PairPose randomPose(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> coord(0.0, 1000.0), angle(-M_PI, M_PI), sep(19.5, 20.5);
        return {Vec2(coord(rng), coord(rng)), angle(rng), sep(rng)};
    }

    // The pair's parts as FCL shapes (z-axis cylinders and a box turned by the heading) collide with any
    // piece of `broadphase`, by FCL's exact collide().
    bool fclCollides(const PairGeometry &g, const PairPose &p, const twinmcs::StaticBroadphase &broadphase)
    {
        const auto disc = std::make_shared<fcl::Cylinderd>(g.robotRadius(), 2.0);
        const auto stick = std::make_shared<fcl::Boxd>(std::abs(p.separation), g.stickWidth(), 2.0);
        fcl::Transform3d ti = fcl::Transform3d::Identity(), tj = ti, ts = ti;
        ti.translation() = fcl::Vector3d(p.robotI().x(), p.robotI().y(), 0.0);
        tj.translation() = fcl::Vector3d(p.robotJ().x(), p.robotJ().y(), 0.0);
        ts.linear() = Eigen::AngleAxisd(p.heading, fcl::Vector3d::UnitZ()).toRotationMatrix();
        ts.translation() = fcl::Vector3d(p.center.x(), p.center.y(), 0.0);
        const double reach = g.reach(p.separation) + 1.0;
        bool hit = false;
        broadphase.forEachOverlapping(p.center - Vec2(reach, reach), p.center + Vec2(reach, reach), [&](std::size_t k) {
            const fcl::CollisionObjectd &object = broadphase.object(k);
            const fcl::CollisionGeometryd *geometry = object.collisionGeometry().get();
            const fcl::CollisionRequestd request;
            for (const auto &part : {std::make_pair(static_cast<const fcl::CollisionGeometryd *>(disc.get()), ti),
                                     std::make_pair(static_cast<const fcl::CollisionGeometryd *>(disc.get()), tj),
                                     std::make_pair(static_cast<const fcl::CollisionGeometryd *>(stick.get()), ts)})
            {
                fcl::CollisionResultd result;
                if (fcl::collide(part.first, part.second, geometry, object.getTransform(), request, result) > 0)
                {
                    hit = true;
                }
            }
        });
        return hit;
    }

    bool fieldIs(const twinmcs::ModelError &e, const std::string &field)
    {
        return e.field() == field;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(pair_geometry)
{
    BOOST_CHECK_EXCEPTION(PairGeometry(0.0, 10.0), twinmcs::ModelError,
                          [](const twinmcs::ModelError &e) { return fieldIs(e, "robotRadius"); });
    BOOST_CHECK_EXCEPTION(PairGeometry(5.0, -1.0), twinmcs::ModelError,
                          [](const twinmcs::ModelError &e) { return fieldIs(e, "stickWidth"); });
    BOOST_CHECK_CLOSE(kPair.reach(20.0), 15.0, 1e-12);
    BOOST_CHECK_CLOSE(PairGeometry(1.0, 10.0).reach(20.0), std::hypot(10.0, 5.0), 1e-12);
    const auto corners = kPair.stickCorners(pose(50, 50, 0.0));
    BOOST_CHECK(twinmcs::isStrictlyConvex(corners.data(), corners.size()));
    BOOST_CHECK_SMALL((corners[0] - Vec2(40, 45)).norm(), 1e-12);
    BOOST_CHECK_SMALL((corners[2] - Vec2(60, 55)).norm(), 1e-12);
    const auto turned = kPair.stickCorners(pose(0, 0, 2.0));
    BOOST_CHECK(twinmcs::isStrictlyConvex(turned.data(), turned.size()));
    BOOST_CHECK_CLOSE(twinmcs::signedArea(turned.data(), turned.size()), 200.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(world_bounds)
{
    const CollisionWorld world(WorldBounds(0, 0, 100, 100), {}, kPair);
    BOOST_CHECK_EQUAL(world.obstacleClearance(pose(50, 50, 0.0)), CollisionWorld::kNoCap);
    // Discs at x = 40 and 60 (radius 5), stick y in [45, 55]: 35 to the left and right walls.
    BOOST_CHECK_CLOSE(world.boundsClearance(pose(50, 50, 0.0)), 35.0, 1e-12);
    BOOST_CHECK_CLOSE(world.clearance(pose(50, 50, 0.0)), 35.0, 1e-12);
    // Disc i touching the left wall, then just inside.
    BOOST_CHECK_EQUAL(world.boundsClearance(pose(15, 50, 0.0)), 0.0);
    BOOST_CHECK_CLOSE(world.boundsClearance(pose(15.5, 50, 0.0)), 0.5, 1e-9);
    BOOST_CHECK_EQUAL(world.boundsClearance(pose(-30, 50, 0.0)), 0.0);
    // Upright: the stick's corners are 5 from x = 45 and 55; disc j (at y = 95) touches the top wall.
    BOOST_CHECK_EQUAL(world.boundsClearance(pose(50, 85, M_PI / 2)), 0.0);
    BOOST_CHECK_CLOSE(world.boundsClearance(pose(50, 80, M_PI / 2)), 5.0, 1e-9);
    // Stick corners (not discs) nearest the wall: a wide stick.
    const CollisionWorld wide(WorldBounds(0, 0, 100, 100), {}, PairGeometry(1.0, 30.0));
    BOOST_CHECK_CLOSE(wide.boundsClearance(pose(50, 20, 0.0)), 5.0, 1e-12);
    BOOST_CHECK_EQUAL(wide.clearance(pose(50, 15, 0.0)), 0.0);
}

BOOST_AUTO_TEST_CASE(hand_computed_obstacles)
{
    const std::vector<Obstacle> obstacles{
        Obstacle::circle(Vec2(50, 70), 5.0),
        Obstacle::rectangle(Vec2(200, 80), Vec2(10, 10), M_PI / 4),
        Obstacle::polygon({Vec2(320, 20), Vec2(380, 20), Vec2(380, 80), Vec2(360, 80), Vec2(360, 40), Vec2(340, 40),
                           Vec2(340, 80), Vec2(320, 80)}),
        Obstacle::rectangle(Vec2(500, 50), Vec2(20, 20), 0.0)};
    const CollisionWorld world(WorldBounds(0, 0, 600, 200), obstacles, kPair);
    BOOST_CHECK_EQUAL(world.obstacleCount(), 4u);
    BOOST_CHECK_GE(world.pieces().size(), 5u);  // the U polygon is split
    for (const ConvexPiece &piece : world.pieces())
    {
        BOOST_CHECK_LT(piece.obstacle(), 4u);
    }

    // The circle's bottom (y = 65) is 10 above the stick's top edge (y = 55).
    BOOST_CHECK_CLOSE(world.obstacleClearance(pose(50, 50, 0.0)), 10.0, 1e-12);
    BOOST_CHECK_EQUAL(world.obstacleClearance(pose(50, 60, 0.0)), 0.0);  // touching
    BOOST_CHECK_EQUAL(world.obstacleClearance(pose(50, 70, 0.0)), 0.0);  // the circle inside the stick
    // Cap: below the true clearance gives the cap, above it the exact value.
    BOOST_CHECK_EQUAL(world.obstacleClearance(pose(50, 50, 0.0), 0.0, 4.0), 4.0);
    BOOST_CHECK_CLOSE(world.obstacleClearance(pose(50, 50, 0.0), 0.0, 11.0), 10.0, 1e-12);

    // Square turned by 45 degrees: its lowest vertex is at y = 80 - 5 sqrt(2).
    BOOST_CHECK_CLOSE(world.obstacleClearance(pose(200, 50, 0.0)), 25.0 - 5.0 * std::sqrt(2.0), 1e-12);
    // Disc j below the vertex, 3-4-5: vertex (200, 80 - 5 sqrt 2); centre 3 left and 4 below, radius 5.
    const Vec2 vertex(200, 80 - 5.0 * std::sqrt(2.0));
    const Vec2 j = vertex - Vec2(3, 4);
    BOOST_CHECK_SMALL(world.obstacleClearance(pose(j.x() - 10, j.y(), 0.0)), 1e-9);
    BOOST_CHECK_CLOSE(world.obstacleClearance(pose(j.x() - 10 - 3, j.y() - 4, 0.0)), 5.0, 1e-9);

    // Upright pair in the U's notch (x in [340, 360], y from 40): 5 from both sides and the bottom, although
    // it is inside the polygon's convex hull.
    BOOST_CHECK_CLOSE(world.obstacleClearance(pose(350, 60, M_PI / 2)), 5.0, 1e-12);
    BOOST_CHECK_EQUAL(world.obstacleClearance(pose(350, 55, M_PI / 2)), 0.0);

    // Stick parallel to the square's top edge (y = 60) at distance 2.5: the pair hangs above, discs outside
    // the square's x range.
    BOOST_CHECK_CLOSE(world.obstacleClearance(pose(500, 67.5, 0.0, 30.0)), 2.5, 1e-12);
    BOOST_CHECK_EQUAL(world.obstacleClearance(pose(500, 65, 0.0, 30.0)), 0.0);
}

BOOST_AUTO_TEST_CASE(pair_clearance)
{
    const CollisionWorld world(WorldBounds(0, 0, 100, 100), {}, kPair);
    BOOST_CHECK_CLOSE(world.pairClearance(pose(50, 50, 0.0), pose(50, 70, 0.0)), 10.0, 1e-12);
    BOOST_CHECK_EQUAL(world.pairClearance(pose(50, 50, 0.0), pose(50, 60, 0.0)), 0.0);  // sticks touching
    BOOST_CHECK_EQUAL(world.pairClearance(pose(50, 50, 0.0), pose(50, 50, M_PI / 2)), 0.0);  // crossing
    // End to end: disc j at x = 60, the other's disc i at x = 75: 15 - 10.
    BOOST_CHECK_CLOSE(world.pairClearance(pose(50, 50, 0.0), pose(85, 50, 0.0)), 5.0, 1e-12);
    // Symmetry on a turned pair: disc of one near the stick of the other.
    const PairPose a = pose(50, 50, 0.3), b = pose(60, 75, 1.9);
    BOOST_CHECK_EQUAL(world.pairClearance(a, b), world.pairClearance(b, a));
}

BOOST_AUTO_TEST_CASE(moving_obstacles)
{
    const std::vector<Obstacle> obstacles{
        Obstacle::circle(Vec2(10, 80), 5.0, ObstacleMotion::linear(Vec2(10, 0))),
        Obstacle::rectangle(Vec2(300, 50), Vec2(10, 10), 0.0),
        Obstacle::circle(Vec2(500, 150), 5.0,
                         ObstacleMotion::waypoints({Vec2(500, 150), Vec2(500, 80)}, 10.0,
                                                   ObstacleMotion::Cycle::Stop))};
    const CollisionWorld world(WorldBounds(0, 0, 600, 200), obstacles, kPair);
    // Static pieces come first.
    BOOST_REQUIRE_EQUAL(world.pieces().size(), 3u);
    BOOST_CHECK(world.pieces()[0].motion().isStatic());
    BOOST_CHECK_EQUAL(world.pieces()[0].obstacle(), 1u);
    BOOST_CHECK(!world.pieces()[1].motion().isStatic());

    // At t = 4 the linear circle is at (50, 80): 20 above the stick's top edge (55) plus its radius.
    const PairPose p = pose(50, 50, 0.0);
    BOOST_CHECK_CLOSE(world.obstacleClearance(p, 4.0), 20.0, 1e-12);
    // At t = 0 it is at (10, 80): nearest to disc i at (40, 50).
    BOOST_CHECK_CLOSE(world.obstacleClearance(p, 0.0), std::sqrt(1800.0) - 10.0, 1e-12);
    // Heading straight at a pair sitting in its way: collision at t = 4.
    BOOST_CHECK_EQUAL(world.obstacleClearance(pose(50, 75, 0.0), 4.0), 0.0);
    BOOST_CHECK_GT(world.obstacleClearance(pose(50, 75, 0.0), 0.0), 0.0);
    // The waypoint circle stops at (500, 80) after 7 s.
    BOOST_CHECK_CLOSE(world.obstacleClearance(pose(500, 50, 0.0), 100.0), 20.0, 1e-12);
    BOOST_CHECK_CLOSE(world.obstacleClearance(pose(500, 50, 0.0), 3.0), 60.0, 1e-12);
}

BOOST_AUTO_TEST_CASE(broadphase_matches_brute_force)
{
    const CollisionWorld world(WorldBounds(0, 0, 1000, 1000), randomObstacles(2024), kPair);
    BOOST_REQUIRE_EQUAL(world.obstacleCount(), 1000u);
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> time(0.0, 20.0);
    int colliding = 0, free = 0;
    for (int k = 0; k < 400; ++k)
    {
        const PairPose p = randomPose(rng);
        const double t = k % 4 == 0 ? 0.0 : time(rng);
        const double brute = bruteClearance(kPair, p, piecesAt(world, t));
        const double c = world.obstacleClearance(p, t);
        BOOST_CHECK_SMALL(c - brute, 1e-9);
        (brute == 0.0 ? colliding : free) += 1;
        for (double cap : {0.5, 3.0, 10.0, 40.0})
        {
            const double capped = world.obstacleClearance(p, t, cap);
            BOOST_CHECK_SMALL(capped - std::min(cap, brute), 1e-9);
            BOOST_CHECK_LE(capped, brute + 1e-9);
        }
    }
    BOOST_CHECK_GT(colliding, 20);
    BOOST_CHECK_GT(free, 20);
}

BOOST_AUTO_TEST_CASE(fcl_collide_agrees)
{
    const std::vector<Obstacle> obstacles = randomObstacles(99);
    const CollisionWorld world(WorldBounds(0, 0, 1000, 1000), obstacles, kPair);
    // The same pair 1e-6 thinner everywhere: where it still collides, the real one overlaps by more than that.
    const CollisionWorld thinner(WorldBounds(0, 0, 1000, 1000), obstacles, PairGeometry(5.0 - 1e-6, 10.0 - 2e-6));
    std::mt19937 rng(5);
    int hits = 0, misses = 0;
    for (double t : {0.0, 7.5})
    {
        const std::vector<ConvexPiece> pieces = piecesAt(world, t);
        const twinmcs::StaticBroadphase oracle(pieces, pieces.size());
        for (int k = 0; k < 300; ++k)
        {
            const PairPose p = randomPose(rng);
            const bool fcl = fclCollides(kPair, p, oracle);
            if (world.obstacleClearance(p, t) > 1e-6)
            {
                BOOST_CHECK(!fcl);
                ++misses;
            }
            else if (thinner.obstacleClearance(p, t) == 0.0)
            {
                BOOST_CHECK(fcl);
                ++hits;
            }
        }
    }
    BOOST_CHECK_GT(hits, 20);
    BOOST_CHECK_GT(misses, 20);
}

BOOST_AUTO_TEST_CASE(static_broadphase_queries)
{
    const CollisionWorld world(WorldBounds(0, 0, 1000, 1000), randomObstacles(7), kPair);
    std::vector<ConvexPiece> statics;
    for (const ConvexPiece &piece : world.pieces())
    {
        if (piece.motion().isStatic())
        {
            statics.push_back(piece);
        }
    }
    const twinmcs::StaticBroadphase broadphase(statics, statics.size());
    BOOST_REQUIRE_EQUAL(broadphase.size(), statics.size());
    for (std::size_t k = 0; k < statics.size(); ++k)
    {
        const fcl::AABBd &box = broadphase.object(k).getAABB();
        BOOST_CHECK_SMALL(box.min_.x() - statics[k].aabbMin().x(), 1e-9);
        BOOST_CHECK_SMALL(box.max_.y() - statics[k].aabbMax().y(), 1e-9);
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coord(-50.0, 1050.0), size(0.0, 80.0);
    for (int q = 0; q < 300; ++q)
    {
        const Vec2 lo(coord(rng), coord(rng));
        const Vec2 hi = lo + Vec2(size(rng), size(rng));
        std::set<std::size_t> expected, found;
        for (std::size_t k = 0; k < statics.size(); ++k)
        {
            const Vec2 &a = statics[k].aabbMin();
            const Vec2 &b = statics[k].aabbMax();
            if (a.x() <= hi.x() && b.x() >= lo.x() && a.y() <= hi.y() && b.y() >= lo.y())
            {
                expected.insert(k);
            }
        }
        broadphase.forEachOverlapping(lo, hi, [&](std::size_t k) { BOOST_CHECK(found.insert(k).second); });
        BOOST_CHECK(found == expected);
    }
    // A visitor returning false stops the walk at once.
    int visits = 0;
    const double margin = 2000.0;
    broadphase.forEachNear(Vec2(0, 0), Vec2(1, 1), margin, [&](std::size_t) {
        ++visits;
        return false;
    });
    BOOST_CHECK_EQUAL(visits, 1);
}

BOOST_AUTO_TEST_CASE(queries_do_not_allocate_and_are_thread_safe)
{
    const CollisionWorld world(WorldBounds(0, 0, 1000, 1000), randomObstacles(31), kPair);
    std::mt19937 rng(3);
    std::vector<PairPose> poses;
    for (int k = 0; k < 200; ++k)
    {
        poses.push_back(randomPose(rng));
    }
    std::vector<double> serial(poses.size()), parallel(poses.size());

    const std::size_t before = allocationCount.load();
    double sink = 0.0;
    for (std::size_t k = 0; k < poses.size(); ++k)
    {
        serial[k] = world.clearance(poses[k], 0.1 * static_cast<double>(k), 25.0);
        sink += world.obstacleClearance(poses[k], 1.0) + world.boundsClearance(poses[k]) +
                world.pairClearance(poses[k], poses[(k + 1) % poses.size()]);
    }
    BOOST_CHECK_EQUAL(allocationCount.load(), before);
    BOOST_CHECK(std::isfinite(sink));

    const auto work = [&](std::size_t first) {
        for (std::size_t k = first; k < poses.size(); k += 2)
        {
            parallel[k] = world.clearance(poses[k], 0.1 * static_cast<double>(k), 25.0);
        }
    };
    std::thread a(work, 0), b(work, 1);
    a.join();
    b.join();
    BOOST_CHECK(serial == parallel);
}
