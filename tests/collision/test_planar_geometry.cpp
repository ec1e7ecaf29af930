// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE collision_planar_geometry
#include <boost/test/unit_test.hpp>

#include <twinmcs/collision/PlanarGeometry.h>

#include <array>
#include <cmath>
#include <vector>

using twinmcs::Vec2;

namespace
{
    constexpr double kEps = 1e-12;

    // The axis-aligned rectangle [x0, x1] x [y0, y1], counter-clockwise.
    std::array<Vec2, 4> box(double x0, double y0, double x1, double y1)
    {
        return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
    }

    // The square of side 2 centred at c, rotated by 45 degrees: a diamond with vertices sqrt(2) from c.
    std::array<Vec2, 4> diamond(const Vec2 &c)
    {
        const double h = std::sqrt(2.0);
        return {c + Vec2(h, 0), c + Vec2(0, h), c + Vec2(-h, 0), c + Vec2(0, -h)};
    }
}  // namespace

BOOST_AUTO_TEST_CASE(point_segment_distance)
{
    const Vec2 a(0, 0), b(10, 0);
    BOOST_CHECK_CLOSE(twinmcs::pointSegmentDistance(Vec2(5, 3), a, b), 3.0, 1e-12);
    BOOST_CHECK_CLOSE(twinmcs::pointSegmentDistance(Vec2(13, 4), a, b), 5.0, 1e-12);
    BOOST_CHECK_CLOSE(twinmcs::pointSegmentDistance(Vec2(-3, -4), a, b), 5.0, 1e-12);
    BOOST_CHECK_EQUAL(twinmcs::pointSegmentDistance(Vec2(7, 0), a, b), 0.0);
    // A degenerate segment is a point.
    BOOST_CHECK_CLOSE(twinmcs::pointSegmentDistance(Vec2(3, 4), a, a), 5.0, 1e-12);
}

BOOST_AUTO_TEST_CASE(segment_segment_distance)
{
    BOOST_CHECK_EQUAL(twinmcs::segmentSegmentDistance(Vec2(0, 0), Vec2(2, 2), Vec2(0, 2), Vec2(2, 0)), 0.0);
    BOOST_CHECK_CLOSE(twinmcs::segmentSegmentDistance(Vec2(0, 0), Vec2(4, 0), Vec2(1, 2.5), Vec2(3, 2.5)), 2.5, 1e-12);
    BOOST_CHECK_EQUAL(twinmcs::segmentSegmentDistance(Vec2(0, 0), Vec2(4, 0), Vec2(4, 0), Vec2(6, 3)), 0.0);
    BOOST_CHECK_CLOSE(twinmcs::segmentSegmentDistance(Vec2(0, 0), Vec2(1, 0), Vec2(4, 4), Vec2(4, 10)), 5.0, 1e-12);
}

BOOST_AUTO_TEST_CASE(signed_area_and_orientation)
{
    const auto sq = box(0, 0, 10, 5);
    BOOST_CHECK_CLOSE(twinmcs::signedArea(sq.data(), sq.size()), 50.0, 1e-12);
    BOOST_CHECK(twinmcs::isCounterClockwise(sq.data(), sq.size()));
    const std::array<Vec2, 4> cw{sq[3], sq[2], sq[1], sq[0]};
    BOOST_CHECK_CLOSE(twinmcs::signedArea(cw.data(), cw.size()), -50.0, 1e-12);
    BOOST_CHECK(!twinmcs::isCounterClockwise(cw.data(), cw.size()));
    BOOST_CHECK_GT(twinmcs::orientation(Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)), 0.0);
    BOOST_CHECK_LT(twinmcs::orientation(Vec2(0, 0), Vec2(1, 0), Vec2(1, -1)), 0.0);
    BOOST_CHECK_EQUAL(twinmcs::orientation(Vec2(0, 0), Vec2(1, 0), Vec2(3, 0)), 0.0);
}

BOOST_AUTO_TEST_CASE(strict_convexity)
{
    const auto sq = box(0, 0, 10, 5);
    BOOST_CHECK(twinmcs::isStrictlyConvex(sq.data(), sq.size()));
    const std::array<Vec2, 4> cw{sq[3], sq[2], sq[1], sq[0]};
    BOOST_CHECK(!twinmcs::isStrictlyConvex(cw.data(), cw.size()));
    const std::array<Vec2, 5> collinear{Vec2(0, 0), Vec2(5, 0), Vec2(10, 0), Vec2(10, 5), Vec2(0, 5)};
    BOOST_CHECK(!twinmcs::isStrictlyConvex(collinear.data(), collinear.size()));
    const std::array<Vec2, 4> notch{Vec2(0, 0), Vec2(10, 0), Vec2(5, 2), Vec2(5, 10)};
    BOOST_CHECK(!twinmcs::isStrictlyConvex(notch.data(), notch.size()));
    // A pentagram turns left at every vertex but winds twice.
    std::array<Vec2, 5> star;
    for (std::size_t k = 0; k < 5; ++k)
    {
        const double a = 4.0 * M_PI * static_cast<double>(k) / 5.0;
        star[k] = Vec2(std::cos(a), std::sin(a));
    }
    BOOST_CHECK(!twinmcs::isStrictlyConvex(star.data(), star.size()));
}

BOOST_AUTO_TEST_CASE(point_in_polygons)
{
    const auto sq = box(0, 0, 10, 10);
    BOOST_CHECK(twinmcs::pointInConvexPolygon(Vec2(5, 5), sq.data(), sq.size()));
    BOOST_CHECK(twinmcs::pointInConvexPolygon(Vec2(10, 3), sq.data(), sq.size()));  // on an edge
    BOOST_CHECK(twinmcs::pointInConvexPolygon(Vec2(10, 10), sq.data(), sq.size()));  // a corner
    BOOST_CHECK(!twinmcs::pointInConvexPolygon(Vec2(10.000001, 3), sq.data(), sq.size()));
    // A segment is a degenerate convex polygon: inside means on it.
    const std::array<Vec2, 2> seg{Vec2(0, 0), Vec2(4, 0)};
    BOOST_CHECK(twinmcs::pointInConvexPolygon(Vec2(2, 0), seg.data(), seg.size()));
    BOOST_CHECK(!twinmcs::pointInConvexPolygon(Vec2(6, 0), seg.data(), seg.size()));

    // U shape with a notch x in (40, 60), y in (40, 80).
    const std::vector<Vec2> u{Vec2(20, 20), Vec2(80, 20), Vec2(80, 80), Vec2(60, 80),
                              Vec2(60, 40), Vec2(40, 40), Vec2(40, 80), Vec2(20, 80)};
    BOOST_CHECK(!twinmcs::pointInSimplePolygon(Vec2(50, 60), u.data(), u.size()));
    BOOST_CHECK(twinmcs::pointInSimplePolygon(Vec2(30, 60), u.data(), u.size()));
    BOOST_CHECK(twinmcs::pointInSimplePolygon(Vec2(50, 30), u.data(), u.size()));
    BOOST_CHECK(!twinmcs::pointInSimplePolygon(Vec2(90, 30), u.data(), u.size()));
}

BOOST_AUTO_TEST_CASE(disc_against_rectangle_corner)
{
    const auto sq = box(0, 0, 10, 10);
    // The centre (13, 14) is 5 from the corner (10, 10) (3-4-5 triangle).
    BOOST_CHECK_EQUAL(twinmcs::discConvexDistance(Vec2(13, 14), 5.0, sq.data(), sq.size()), 0.0);
    BOOST_CHECK_CLOSE(twinmcs::discConvexDistance(Vec2(13, 14), 2.0, sq.data(), sq.size()), 3.0, 1e-12);
    BOOST_CHECK_CLOSE(twinmcs::pointConvexDistance(Vec2(13, 14), sq.data(), sq.size()), 5.0, 1e-12);
    BOOST_CHECK_GT(twinmcs::discConvexDistance(Vec2(13, 14), 5.0 - 1e-9, sq.data(), sq.size()), 0.0);
    // A disc whose centre is inside.
    BOOST_CHECK_EQUAL(twinmcs::discConvexDistance(Vec2(5, 5), 1.0, sq.data(), sq.size()), 0.0);
}

BOOST_AUTO_TEST_CASE(stick_against_polygon_edge)
{
    const auto obstacle = box(0, 0, 10, 10);
    // A stick (width 10) lying parallel to the top edge, 2.5 above it.
    const auto stick = box(2, 12.5, 8, 22.5);
    BOOST_CHECK(!twinmcs::convexOverlap(stick.data(), stick.size(), obstacle.data(), obstacle.size()));
    const double d = twinmcs::convexDistance(stick.data(), stick.size(), obstacle.data(), obstacle.size());
    BOOST_CHECK_CLOSE(d, 2.5, 1e-12);
    BOOST_CHECK_EQUAL(twinmcs::convexDistance(obstacle.data(), obstacle.size(), stick.data(), stick.size()), d);
    // Touching along the edge is a collision.
    const auto touching = box(2, 10, 8, 20);
    BOOST_CHECK(twinmcs::convexOverlap(touching.data(), touching.size(), obstacle.data(), obstacle.size()));
    BOOST_CHECK_EQUAL(twinmcs::convexDistance(touching.data(), touching.size(), obstacle.data(), obstacle.size()), 0.0);
    // Just off it is not.
    const auto near = box(2, 10 + 1e-9, 8, 20);
    BOOST_CHECK(!twinmcs::convexOverlap(near.data(), near.size(), obstacle.data(), obstacle.size()));
    BOOST_CHECK_GT(twinmcs::convexDistance(near.data(), near.size(), obstacle.data(), obstacle.size()), 0.0);
    // Overlapping, and one inside the other.
    const auto across = box(-5, 4, 15, 6);
    BOOST_CHECK_EQUAL(twinmcs::convexDistance(across.data(), across.size(), obstacle.data(), obstacle.size()), 0.0);
    const auto inner = box(4, 4, 6, 6);
    BOOST_CHECK_EQUAL(twinmcs::convexDistance(inner.data(), inner.size(), obstacle.data(), obstacle.size()), 0.0);
}

BOOST_AUTO_TEST_CASE(rotated_rectangle)
{
    const auto d = diamond(Vec2(0, 0));
    const double h = std::sqrt(2.0);
    BOOST_CHECK_CLOSE(twinmcs::pointConvexDistance(Vec2(3, 0), d.data(), d.size()), 3.0 - h, 1e-12);
    // A point facing an edge: the edge x + y = sqrt(2) is 1 away from the origin.
    BOOST_CHECK_CLOSE(twinmcs::pointConvexDistance(Vec2(2, 2), d.data(), d.size()), 2.0 * h - 1.0, 1e-12);
    BOOST_CHECK_SMALL(twinmcs::discConvexDistance(Vec2(0, 3), 3.0 - h, d.data(), d.size()), kEps);
    // An axis-aligned box whose left edge faces the diamond's right vertex.
    const auto b = box(2, -1, 4, 1);
    BOOST_CHECK_CLOSE(twinmcs::convexDistance(b.data(), b.size(), d.data(), d.size()), 2.0 - h, 1e-12);
    // Diamonds whose facing edges lie on x + y = const: overlapping, touching (centres sqrt(2) * (1, 1) apart
    // put both edges on x + y = sqrt(2)) and separated by (4 - 2 sqrt(2)) / sqrt(2).
    const auto d2 = diamond(Vec2(1, 1));
    BOOST_CHECK(twinmcs::convexOverlap(d.data(), d.size(), d2.data(), d2.size()));
    BOOST_CHECK_EQUAL(twinmcs::convexDistance(d.data(), d.size(), d2.data(), d2.size()), 0.0);
    const auto d3 = diamond(Vec2(h, h));
    BOOST_CHECK_SMALL(twinmcs::convexDistance(d.data(), d.size(), d3.data(), d3.size()), kEps);
    const auto d4 = diamond(Vec2(2, 2));
    BOOST_CHECK_CLOSE(twinmcs::convexDistance(d.data(), d.size(), d4.data(), d4.size()), 2.0 * h - 2.0, 1e-10);
}

BOOST_AUTO_TEST_CASE(discs)
{
    BOOST_CHECK_CLOSE(twinmcs::discDiscDistance(Vec2(0, 0), 1.0, Vec2(3, 4), 2.0), 2.0, 1e-12);
    BOOST_CHECK_EQUAL(twinmcs::discDiscDistance(Vec2(0, 0), 2.0, Vec2(3, 4), 3.0), 0.0);  // touching
    // A disc inside a larger circle.
    BOOST_CHECK_EQUAL(twinmcs::discDiscDistance(Vec2(0.5, 0), 1.0, Vec2(0, 0), 10.0), 0.0);
}

BOOST_AUTO_TEST_CASE(degenerate_convex_polygons)
{
    // A segment against a square along its own line, separated only along the line's direction.
    const auto sq = box(0, 0, 2, 2);
    const std::array<Vec2, 2> seg{Vec2(5, 1), Vec2(8, 1)};
    BOOST_CHECK(!twinmcs::convexOverlap(seg.data(), seg.size(), sq.data(), sq.size()));
    BOOST_CHECK_CLOSE(twinmcs::convexDistance(seg.data(), seg.size(), sq.data(), sq.size()), 3.0, 1e-12);
    // Collinear segments apart along their common line.
    const std::array<Vec2, 2> seg2{Vec2(0, 1), Vec2(2, 1)};
    BOOST_CHECK(!twinmcs::convexOverlap(seg.data(), seg.size(), seg2.data(), seg2.size()));
    // Single points.
    const Vec2 p(1, 1), q(4, 5);
    BOOST_CHECK(twinmcs::convexOverlap(&p, 1, &p, 1));
    BOOST_CHECK_CLOSE(twinmcs::convexDistance(&p, 1, &q, 1), 5.0, 1e-12);
}
