// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/Obstacle.h>

#include "Checks.h"

#include <algorithm>
#include <cmath>

namespace twinmcs
{
    namespace
    {
        double cross(const Vec2 &a, const Vec2 &b)
        {
            return a.x() * b.y() - a.y() * b.x();
        }

        // Orientation of c relative to the directed line a->b: +1 left, -1 right, 0 collinear.
        int orientation(const Vec2 &a, const Vec2 &b, const Vec2 &c)
        {
            const double v = cross(b - a, c - a);
            return (v > 0.0) - (v < 0.0);
        }

        bool onSegment(const Vec2 &a, const Vec2 &b, const Vec2 &p)
        {
            return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
                   std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
        }

        // True if the closed segments ab and cd share a point.
        bool segmentsTouch(const Vec2 &a, const Vec2 &b, const Vec2 &c, const Vec2 &d)
        {
            // Segments whose bounding boxes are apart cannot meet. Checked first because for nearly collinear
            // segments (two collinear edges of a rotated polygon) the orientation signs are rounding noise.
            if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) || std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
                std::max(a.y(), b.y()) < std::min(c.y(), d.y()) || std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
                return false;
            const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
            const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
            if (o1 != o2 && o3 != o4)
                return true;
            return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
                   (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
        }

        void requireSimple(const std::vector<Vec2> &points)
        {
            const std::size_t n = points.size();
            for (std::size_t k = 0; k < n; ++k)
                for (std::size_t m = k + 1; m < n; ++m)
                    if (points[k] == points[m])
                        throw ModelError("points", "repeats vertex " + std::to_string(k) + " as vertex " +
                                                       std::to_string(m));
            for (std::size_t k = 0; k < n; ++k)
            {
                const Vec2 &a = points[k], &b = points[(k + 1) % n];
                for (std::size_t m = k + 1; m < n; ++m)
                {
                    const Vec2 &c = points[m], &d = points[(m + 1) % n];
                    const bool adjacent = m == k + 1 || (k == 0 && m == n - 1);
                    if (adjacent)
                    {
                        // Adjacent edges share one vertex; they must not fold back onto each other.
                        const Vec2 &shared = m == k + 1 ? b : a;
                        const Vec2 &p = m == k + 1 ? a : b;
                        const Vec2 &q = m == k + 1 ? d : c;
                        if (orientation(p, shared, q) == 0 && (p - shared).dot(q - shared) > 0.0)
                            throw ModelError("points", "edges " + std::to_string(k) + " and " + std::to_string(m) +
                                                           " overlap");
                    }
                    else if (segmentsTouch(a, b, c, d))
                        throw ModelError("points", "crosses itself: edge " + std::to_string(k) + " meets edge " +
                                                       std::to_string(m));
                }
            }
            double area = 0.0;
            for (std::size_t k = 0; k < n; ++k)
                area += cross(points[k], points[(k + 1) % n]);
            if (area == 0.0)
                throw ModelError("points", "encloses no area");
        }
    }  // namespace

    Obstacle Obstacle::circle(const Vec2 &center, double radius, ObstacleMotion motion)
    {
        requireFinite("center", center);
        requirePositive("radius", radius);
        Obstacle o;
        o.shape_ = Shape::Circle;
        o.center_ = center;
        o.radius_ = radius;
        o.motion_ = std::move(motion);
        return o;
    }

    Obstacle Obstacle::rectangle(const Vec2 &center, const Vec2 &size, double angle, ObstacleMotion motion)
    {
        requireFinite("center", center);
        requirePositive("size[0]", size.x());
        requirePositive("size[1]", size.y());
        requireFinite("angle", angle);
        Obstacle o;
        o.shape_ = Shape::Rectangle;
        o.center_ = center;
        o.size_ = size;
        o.angle_ = angle;
        const Vec2 ax(std::cos(angle), std::sin(angle));
        const Vec2 ay(-ax.y(), ax.x());
        const Vec2 hx = 0.5 * size.x() * ax, hy = 0.5 * size.y() * ay;
        o.outline_ = {center - hx - hy, center + hx - hy, center + hx + hy, center - hx + hy};
        o.motion_ = std::move(motion);
        return o;
    }

    Obstacle Obstacle::polygon(std::vector<Vec2> points, ObstacleMotion motion)
    {
        if (points.size() < 3)
            throw ModelError("points", "a polygon needs at least 3 points, got " + std::to_string(points.size()));
        for (std::size_t k = 0; k < points.size(); ++k)
            requireFinite("points[" + std::to_string(k) + "]", points[k]);
        requireSimple(points);
        Obstacle o;
        o.shape_ = Shape::Polygon;
        o.center_ = points.front();
        o.outline_ = std::move(points);
        o.motion_ = std::move(motion);
        return o;
    }
}  // namespace twinmcs
