// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/**
 * @file
 * Exact planar geometry on points, segments, discs and polygons (all coordinates in px). Polygons are passed
 * as `pts` (n vertices; the closing edge from pts[n - 1] to pts[0] is implied). None of these functions
 * allocates or throws; every distance is the exact Euclidean set distance up to floating point, and 0 when the
 * sets touch or overlap.
 */

#include <twinmcs/model/Vec2.h>

#include <cstddef>

namespace twinmcs
{
    /** The z component of the cross product a x b, px^2. */
    double cross(const Vec2 &a, const Vec2 &b);

    /**
     * Twice the signed area of triangle (a, b, c), px^2: positive when a, b, c turn counter-clockwise,
     * negative when clockwise, 0 when collinear.
     */
    double orientation(const Vec2 &a, const Vec2 &b, const Vec2 &c);

    /** The signed area of a polygon with n >= 0 vertices, px^2: positive when counter-clockwise. */
    double signedArea(const Vec2 *pts, std::size_t n);

    /** True when the polygon's signed area is positive. */
    bool isCounterClockwise(const Vec2 *pts, std::size_t n);

    /**
     * True when pts is a strictly convex counter-clockwise polygon: n >= 3, every vertex turns strictly left,
     * and every vertex lies on the left of or on every edge (which rules out polygons that wind twice).
     */
    bool isStrictlyConvex(const Vec2 *pts, std::size_t n);

    /** Distance from point p to the closed segment [a, b] (a == b allowed), px. */
    double pointSegmentDistance(const Vec2 &p, const Vec2 &a, const Vec2 &b);

    /** Distance between the closed segments [a0, a1] and [b0, b1], px; 0 when they touch or cross. */
    double segmentSegmentDistance(const Vec2 &a0, const Vec2 &a1, const Vec2 &b0, const Vec2 &b1);

    /**
     * True when p lies inside or on the boundary of the convex counter-clockwise polygon pts (n >= 1; a
     * degenerate polygon such as a segment is allowed).
     */
    bool pointInConvexPolygon(const Vec2 &p, const Vec2 *pts, std::size_t n);

    /**
     * True when p lies strictly inside the simple polygon pts (either winding, convex or not), by the
     * crossing-number rule. Points exactly on the boundary may give either answer.
     */
    bool pointInSimplePolygon(const Vec2 &p, const Vec2 *pts, std::size_t n);

    /** Distance from p to the convex counter-clockwise polygon pts (n >= 1), px; 0 inside or on it. */
    double pointConvexDistance(const Vec2 &p, const Vec2 *pts, std::size_t n);

    /**
     * True when the convex counter-clockwise polygons a and b (na, nb >= 1) share at least one point, by the
     * separating axis theorem on the edge normals of both; touching counts as overlapping.
     */
    bool convexOverlap(const Vec2 *a, std::size_t na, const Vec2 *b, std::size_t nb);

    /** Distance between the convex counter-clockwise polygons a and b (na, nb >= 1), px; 0 when they overlap. */
    double convexDistance(const Vec2 *a, std::size_t na, const Vec2 *b, std::size_t nb);

    /** Distance between the disc (center, radius >= 0) and the convex counter-clockwise polygon pts, px. */
    double discConvexDistance(const Vec2 &center, double radius, const Vec2 *pts, std::size_t n);

    /** Distance between the discs (c1, r1) and (c2, r2) (radii >= 0), px; 0 when they touch or overlap. */
    double discDiscDistance(const Vec2 &c1, double r1, const Vec2 &c2, double r2);
}  // namespace twinmcs
