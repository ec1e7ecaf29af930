// SPDX-License-Identifier: BSD-3-Clause
#include "PolygonCheck.h"

// Boost 1.74's rescale policy trips GCC 12's -Wmaybe-uninitialized (a false positive in
// get_rescale_policy.hpp); keep the warning off for these headers only. Clang (the fuzz build) has no such
// warning: the first two lines keep each compiler quiet about the other's warning names.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpragmas"
#pragma GCC diagnostic ignored "-Wunknown-warning-option"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/is_simple.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>
#include <boost/geometry/algorithms/validity_failure_type.hpp>
#include <boost/geometry/core/exception.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>

namespace twinmcs
{
    namespace
    {
        namespace bg = boost::geometry;
        using Point = bg::model::d2::point_xy<double>;
        // Counter-clockwise, open (the last point does not repeat the first), as scenario files write them.
        using Polygon = bg::model::polygon<Point, false, false>;

        // Outlines whose largest coordinate reaches 2^40 px (about 1.1e12) are scaled below it for the check.
        constexpr int kLargestCheckedExponent = 40;

        std::optional<std::string> boostGeometryProblem(const std::vector<Vec2> &points)
        {
            Polygon polygon;
            for (const Vec2 &p : points)
                polygon.outer().emplace_back(p.x(), p.y());
            const double area = bg::area(polygon);
            if (area == 0.0)
                return std::string("encloses no area");
            if (area < 0.0)
                std::reverse(polygon.outer().begin(), polygon.outer().end());

            bg::validity_failure_type failure = bg::no_failure;
            if (!bg::is_valid(polygon, failure))
            {
                switch (failure)
                {
                    case bg::failure_few_points:
                        return std::string("a polygon needs at least 3 distinct points");
                    case bg::failure_wrong_topological_dimension:
                        return std::string("encloses no area");
                    case bg::failure_spikes:
                        return std::string("has a spike (an edge folds back onto its neighbour)");
                    case bg::failure_self_intersections:
                        return std::string("crosses itself (Boost.Geometry found intersecting edges)");
                    default:
                        return "is not a valid polygon (Boost.Geometry failure " + std::to_string(failure) + ")";
                }
            }
            if (!bg::is_simple(polygon))
                return std::string("is not simple (Boost.Geometry found a repeated point or a spike)");
            return std::nullopt;
        }
    }  // namespace

    std::optional<std::string> polygonProblem(const std::vector<Vec2> &points)
    {
        // Boost.Geometry works in doubles here (rescaling to integers is off, see CMakeLists.txt), whose
        // products overflow for coordinates beyond about 1e154 px. Scaling every point by the same power of two
        // is exact and changes neither crossings nor winding, so huge outlines are scaled down first.
        double largest = 0.0;
        for (const Vec2 &p : points)
            largest = std::max({largest, std::abs(p.x()), std::abs(p.y())});
        int exponent = 0;
        std::frexp(largest, &exponent);
        std::vector<Vec2> scaled = points;
        if (exponent > kLargestCheckedExponent)
            for (Vec2 &p : scaled)
                p = Vec2(std::ldexp(p.x(), kLargestCheckedExponent - exponent),
                         std::ldexp(p.y(), kLargestCheckedExponent - exponent));
        try
        {
            return boostGeometryProblem(scaled);
        }
        catch (const bg::exception &e)
        {
            return std::string("cannot be checked for self-crossings (Boost.Geometry: ") + e.what() + ")";
        }
    }
}  // namespace twinmcs
