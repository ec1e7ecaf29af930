// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/collision/PlanarGeometry.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace twinmcs
{
    namespace
    {
        // The vertex after i in a closed polygon of n vertices.
        std::size_t nextIndex(std::size_t i, std::size_t n)
        {
            return i + 1 == n ? 0 : i + 1;
        }

        // The projection interval [lo, hi] of the polygon pts onto the direction axis.
        void project(const Vec2 &axis, const Vec2 *pts, std::size_t n, double &lo, double &hi)
        {
            lo = std::numeric_limits<double>::infinity();
            hi = -lo;
            for (std::size_t i = 0; i < n; ++i)
            {
                const double d = axis.dot(pts[i]);
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
        }

        // True when `axis` separates a and b strictly (their projections leave a positive gap).
        bool separatesOn(const Vec2 &axis, const Vec2 *a, std::size_t na, const Vec2 *b, std::size_t nb)
        {
            double loA, hiA, loB, hiB;
            project(axis, a, na, loA, hiA);
            project(axis, b, nb, loB, hiB);
            return loB > hiA || loA > hiB;
        }

        // True when one of the edge normals of `poly` separates poly and other. A degenerate poly (zero area,
        // such as a segment) also tries its edge directions, which a proper polygon never needs.
        bool edgeAxesSeparate(const Vec2 *poly, std::size_t n, const Vec2 *other, std::size_t m)
        {
            const bool degenerate = signedArea(poly, n) == 0.0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const Vec2 e = poly[nextIndex(i, n)] - poly[i];
                if (e.x() == 0.0 && e.y() == 0.0)
                {
                    continue;
                }
                if (separatesOn(Vec2(e.y(), -e.x()), poly, n, other, m))
                {
                    return true;
                }
                if (degenerate && separatesOn(e, poly, n, other, m))
                {
                    return true;
                }
            }
            return false;
        }

        // The smallest distance from a vertex of a to an edge of b.
        double vertexEdgeDistance(const Vec2 *a, std::size_t na, const Vec2 *b, std::size_t nb)
        {
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < nb; ++j)
            {
                const Vec2 &b0 = b[j];
                const Vec2 &b1 = b[nextIndex(j, nb)];
                for (std::size_t i = 0; i < na; ++i)
                {
                    best = std::min(best, pointSegmentDistance(a[i], b0, b1));
                }
            }
            return best;
        }
    }  // namespace

    double cross(const Vec2 &a, const Vec2 &b)
    {
        return a.x() * b.y() - a.y() * b.x();
    }

    double orientation(const Vec2 &a, const Vec2 &b, const Vec2 &c)
    {
        return cross(b - a, c - a);
    }

    double signedArea(const Vec2 *pts, std::size_t n)
    {
        if (n < 3)
        {
            return 0.0;
        }
        // Relative to the first vertex, which keeps the sum accurate far from the origin.
        double twice = 0.0;
        for (std::size_t i = 1; i + 1 < n; ++i)
        {
            twice += orientation(pts[0], pts[i], pts[i + 1]);
        }
        return 0.5 * twice;
    }

    bool isCounterClockwise(const Vec2 *pts, std::size_t n)
    {
        return signedArea(pts, n) > 0.0;
    }

    bool isStrictlyConvex(const Vec2 *pts, std::size_t n)
    {
        if (n < 3)
        {
            return false;
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vec2 &prev = pts[i == 0 ? n - 1 : i - 1];
            if (!(orientation(prev, pts[i], pts[nextIndex(i, n)]) > 0.0))
            {
                return false;
            }
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vec2 &a = pts[i];
            const Vec2 &b = pts[nextIndex(i, n)];
            for (std::size_t j = 0; j < n; ++j)
            {
                if (orientation(a, b, pts[j]) < 0.0)
                {
                    return false;
                }
            }
        }
        return true;
    }

    double pointSegmentDistance(const Vec2 &p, const Vec2 &a, const Vec2 &b)
    {
        const Vec2 ab = b - a;
        const double len2 = ab.squaredNorm();
        if (len2 == 0.0)
        {
            return (p - a).norm();
        }
        const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
        return (p - (a + u * ab)).norm();
    }

    double segmentSegmentDistance(const Vec2 &a0, const Vec2 &a1, const Vec2 &b0, const Vec2 &b1)
    {
        const double d0 = orientation(a0, a1, b0);
        const double d1 = orientation(a0, a1, b1);
        const double d2 = orientation(b0, b1, a0);
        const double d3 = orientation(b0, b1, a1);
        if (((d0 > 0.0 && d1 < 0.0) || (d0 < 0.0 && d1 > 0.0)) && ((d2 > 0.0 && d3 < 0.0) || (d2 < 0.0 && d3 > 0.0)))
        {
            return 0.0;
        }
        // Otherwise they do not cross properly, and the nearest points include an endpoint.
        return std::min(std::min(pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1)),
                        std::min(pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1)));
    }

    bool pointInConvexPolygon(const Vec2 &p, const Vec2 *pts, std::size_t n)
    {
        if (n == 0)
        {
            return false;
        }
        if (signedArea(pts, n) == 0.0)
        {
            // A point or a segment: inside means on it.
            for (std::size_t i = 0; i < n; ++i)
            {
                if (pointSegmentDistance(p, pts[i], pts[nextIndex(i, n)]) == 0.0)
                {
                    return true;
                }
            }
            return false;
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            if (orientation(pts[i], pts[nextIndex(i, n)], p) < 0.0)
            {
                return false;
            }
        }
        return true;
    }

    bool pointInSimplePolygon(const Vec2 &p, const Vec2 *pts, std::size_t n)
    {
        bool inside = false;
        for (std::size_t i = 0, j = n == 0 ? 0 : n - 1; i < n; j = i++)
        {
            const Vec2 &a = pts[i];
            const Vec2 &b = pts[j];
            if ((a.y() > p.y()) != (b.y() > p.y()))
            {
                const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
                if (p.x() < x)
                {
                    inside = !inside;
                }
            }
        }
        return inside;
    }

    double pointConvexDistance(const Vec2 &p, const Vec2 *pts, std::size_t n)
    {
        if (pointInConvexPolygon(p, pts, n))
        {
            return 0.0;
        }
        return vertexEdgeDistance(&p, 1, pts, n);
    }

    bool convexOverlap(const Vec2 *a, std::size_t na, const Vec2 *b, std::size_t nb)
    {
        if (na == 0 || nb == 0)
        {
            return false;
        }
        if (edgeAxesSeparate(a, na, b, nb) || edgeAxesSeparate(b, nb, a, na))
        {
            return false;
        }
        // With no usable axis on either side both are single points (possibly repeated).
        const Vec2 d = b[0] - a[0];
        return !(separatesOn(d, a, na, b, nb));
    }

    double convexDistance(const Vec2 *a, std::size_t na, const Vec2 *b, std::size_t nb)
    {
        if (convexOverlap(a, na, b, nb))
        {
            return 0.0;
        }
        // Disjoint convex polygons: the nearest pair of points includes a vertex of one of them.
        return std::min(vertexEdgeDistance(a, na, b, nb), vertexEdgeDistance(b, nb, a, na));
    }

    double discConvexDistance(const Vec2 &center, double radius, const Vec2 *pts, std::size_t n)
    {
        return std::max(0.0, pointConvexDistance(center, pts, n) - radius);
    }

    double discDiscDistance(const Vec2 &c1, double r1, const Vec2 &c2, double r2)
    {
        return std::max(0.0, (c1 - c2).norm() - r1 - r2);
    }
}  // namespace twinmcs
