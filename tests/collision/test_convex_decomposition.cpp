// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE collision_convex_decomposition
#include <boost/test/unit_test.hpp>

#include <twinmcs/collision/ConvexDecomposition.h>
#include <twinmcs/collision/PlanarGeometry.h>
#include <twinmcs/model/ModelError.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using twinmcs::Vec2;

namespace
{
    using Polygon = std::vector<Vec2>;

    std::size_t reflexCount(Polygon poly)
    {
        if (twinmcs::signedArea(poly.data(), poly.size()) < 0.0)
        {
            std::reverse(poly.begin(), poly.end());
        }
        std::size_t count = 0;
        const std::size_t n = poly.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            if (twinmcs::orientation(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]) < 0.0)
            {
                ++count;
            }
        }
        return count;
    }

    // Checks every property of a decomposition of `poly`: pieces strictly convex and counter-clockwise, made
    // of the polygon's own vertices, areas summing to the polygon's, no more than 2 r + 1 pieces (r reflex
    // vertices; Hertel-Mehlhorn's bound), and random points inside the polygon in at least one piece while
    // points outside are in none.
    void checkDecomposition(const Polygon &poly, unsigned seed)
    {
        const auto pieces = twinmcs::decomposeSimplePolygon(poly);
        BOOST_REQUIRE(!pieces.empty());
        BOOST_CHECK_LE(pieces.size(), 2 * reflexCount(poly) + 1);
        double area = 0.0;
        for (const auto &piece : pieces)
        {
            BOOST_CHECK(twinmcs::isStrictlyConvex(piece.data(), piece.size()));
            area += twinmcs::signedArea(piece.data(), piece.size());
            for (const Vec2 &v : piece)
            {
                BOOST_CHECK(std::find(poly.begin(), poly.end(), v) != poly.end());
            }
        }
        const double expected = std::abs(twinmcs::signedArea(poly.data(), poly.size()));
        BOOST_CHECK_CLOSE(area, expected, 1e-9);

        Vec2 lo = poly.front(), hi = poly.front();
        for (const Vec2 &v : poly)
        {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> ux(lo.x() - 1.0, hi.x() + 1.0), uy(lo.y() - 1.0, hi.y() + 1.0);
        int insideSeen = 0, outsideSeen = 0;
        for (int k = 0; k < 4000; ++k)
        {
            const Vec2 p(ux(rng), uy(rng));
            const bool inside = twinmcs::pointInSimplePolygon(p, poly.data(), poly.size());
            int covering = 0;
            for (const auto &piece : pieces)
            {
                covering += twinmcs::pointInConvexPolygon(p, piece.data(), piece.size()) ? 1 : 0;
            }
            if (inside)
            {
                ++insideSeen;
                BOOST_CHECK_GE(covering, 1);
            }
            else
            {
                ++outsideSeen;
                BOOST_CHECK_EQUAL(covering, 0);
            }
        }
        BOOST_CHECK_GT(insideSeen, 0);
        BOOST_CHECK_GT(outsideSeen, 0);
    }

    // A star-shaped polygon around c with n vertices at random radii in [rmin, rmax] (simple, usually concave).
    Polygon randomStar(std::mt19937 &rng, const Vec2 &c, std::size_t n, double rmin, double rmax)
    {
        std::uniform_real_distribution<double> radius(rmin, rmax), jitter(-0.3, 0.3);
        Polygon poly;
        for (std::size_t k = 0; k < n; ++k)
        {
            const double a = 2.0 * M_PI * (static_cast<double>(k) + 0.5 + jitter(rng)) / static_cast<double>(n);
            const double r = radius(rng);
            poly.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
        }
        return poly;
    }

    bool fieldIsPoints(const twinmcs::ModelError &e)
    {
        return e.field() == "points";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(convex_input_is_one_piece)
{
    const Polygon hexagon{Vec2(0, 0), Vec2(4, -1), Vec2(7, 1), Vec2(7, 4), Vec2(3, 6), Vec2(-1, 3)};
    const auto pieces = twinmcs::decomposeSimplePolygon(hexagon);
    BOOST_REQUIRE_EQUAL(pieces.size(), 1u);
    BOOST_CHECK_EQUAL(pieces[0].size(), hexagon.size());
    checkDecomposition(hexagon, 1);
}

BOOST_AUTO_TEST_CASE(clockwise_input_gives_counter_clockwise_pieces)
{
    Polygon l{Vec2(0, 0), Vec2(10, 0), Vec2(10, 4), Vec2(4, 4), Vec2(4, 10), Vec2(0, 10)};
    std::reverse(l.begin(), l.end());
    const auto pieces = twinmcs::decomposeSimplePolygon(l);
    BOOST_CHECK_EQUAL(pieces.size(), 2u);  // an L with one reflex vertex
    checkDecomposition(l, 2);
}

BOOST_AUTO_TEST_CASE(collinear_vertices_are_dropped)
{
    // A square with extra points in the middle of two edges: one piece of 4 vertices.
    const Polygon square{Vec2(0, 0), Vec2(5, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10), Vec2(0, 5)};
    const auto pieces = twinmcs::decomposeSimplePolygon(square);
    BOOST_REQUIRE_EQUAL(pieces.size(), 1u);
    BOOST_CHECK_EQUAL(pieces[0].size(), 4u);
    checkDecomposition(square, 3);
}

BOOST_AUTO_TEST_CASE(concave_polygons)
{
    // U shape with a notch.
    checkDecomposition({Vec2(20, 20), Vec2(80, 20), Vec2(80, 80), Vec2(60, 80), Vec2(60, 40), Vec2(40, 40),
                        Vec2(40, 80), Vec2(20, 80)},
                       4);
    // A comb with three teeth.
    checkDecomposition({Vec2(0, 0), Vec2(50, 0), Vec2(50, 30), Vec2(45, 30), Vec2(40, 10), Vec2(30, 30),
                        Vec2(25, 10), Vec2(20, 30), Vec2(15, 10), Vec2(5, 30), Vec2(0, 30)},
                       5);
    // A spiral-like polygon with several reflex vertices in a row.
    checkDecomposition({Vec2(0, 0), Vec2(30, 0), Vec2(30, 30), Vec2(10, 30), Vec2(10, 10), Vec2(20, 10),
                        Vec2(20, 20), Vec2(15, 20), Vec2(15, 25), Vec2(25, 25), Vec2(25, 5), Vec2(5, 5),
                        Vec2(5, 35), Vec2(0, 35)},
                       6);
    // A far-from-origin copy of an arrow head, where rounding is coarser.
    checkDecomposition({Vec2(1e5, 1e5), Vec2(1e5 + 20, 1e5 + 10), Vec2(1e5, 1e5 + 20), Vec2(1e5 + 5, 1e5 + 10)}, 7);
}

BOOST_AUTO_TEST_CASE(random_star_polygons)
{
    std::mt19937 rng(12345);
    std::uniform_int_distribution<std::size_t> count(3, 14);
    for (int k = 0; k < 200; ++k)
    {
        const Polygon poly = randomStar(rng, Vec2(100, 100), count(rng), 5.0, 50.0);
        checkDecomposition(poly, static_cast<unsigned>(100 + k));
    }
}

BOOST_AUTO_TEST_CASE(degenerate_input_throws)
{
    BOOST_CHECK_EXCEPTION(twinmcs::decomposeSimplePolygon({Vec2(0, 0), Vec2(1, 1)}), twinmcs::ModelError,
                          fieldIsPoints);
    BOOST_CHECK_EXCEPTION(twinmcs::decomposeSimplePolygon({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2), Vec2(3, 3)}),
                          twinmcs::ModelError, fieldIsPoints);
    BOOST_CHECK_EXCEPTION(twinmcs::decomposeSimplePolygon({Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(0, 0)}),
                          twinmcs::ModelError, fieldIsPoints);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    BOOST_CHECK_EXCEPTION(twinmcs::decomposeSimplePolygon({Vec2(0, 0), Vec2(1, 0), Vec2(nan, 1)}), twinmcs::ModelError,
                          fieldIsPoints);
    // A bow tie crosses itself: its signed area is 0.
    BOOST_CHECK_EXCEPTION(twinmcs::decomposeSimplePolygon({Vec2(0, 0), Vec2(2, 2), Vec2(2, 0), Vec2(0, 2)}),
                          twinmcs::ModelError, fieldIsPoints);
}
