// SPDX-License-Identifier: BSD-3-Clause
#include "Canvas.h"

#include <algorithm>

namespace twinmcs::detail
{
    namespace
    {
        constexpr double kSafeCoordinate = Canvas::kSafeCoordinate;

        Vec2 lowerCorner(const std::vector<Vec2> &points)
        {
            Vec2 lo = points.front();
            for (const Vec2 &p : points)
                lo = lo.cwiseMin(p);
            return lo;
        }

        Vec2 upperCorner(const std::vector<Vec2> &points)
        {
            Vec2 hi = points.front();
            for (const Vec2 &p : points)
                hi = hi.cwiseMax(p);
            return hi;
        }

        Vec2 clamped(const Vec2 &p)
        {
            return p.cwiseMax(Vec2(-kSafeCoordinate, -kSafeCoordinate)).cwiseMin(Vec2(kSafeCoordinate, kSafeCoordinate));
        }

        // Liang-Barsky: cuts segment ab to the safe square; false if nothing of it is left.
        bool clip(Vec2 &a, Vec2 &b)
        {
            const Vec2 d = b - a;
            double lo = 0.0;
            double hi = 1.0;
            for (int axis = 0; axis < 2; ++axis)
            {
                const double p[2] = {-d[axis], d[axis]};
                const double q[2] = {a[axis] + kSafeCoordinate, kSafeCoordinate - a[axis]};
                for (int side = 0; side < 2; ++side)
                {
                    if (p[side] == 0.0)
                    {
                        if (q[side] < 0.0)
                            return false;
                        continue;
                    }
                    const double r = q[side] / p[side];
                    if (p[side] < 0.0)
                        lo = std::max(lo, r);
                    else
                        hi = std::min(hi, r);
                }
            }
            if (lo > hi)
                return false;
            const Vec2 start = a;
            a = start + lo * d;
            b = start + hi * d;
            return true;
        }
    }  // namespace

    void Canvas::circlePath(const Vec2 &centre, double radius) const
    {
        const Vec2 c = toImage(centre);
        const double r = radius * scale();
        if (!nearImage(c - Vec2(r, r), c + Vec2(r, r)))
            return;
        cairo_new_sub_path(cr_);
        cairo_arc(cr_, c.x(), c.y(), r, 0.0, 2.0 * kPi);
        cairo_close_path(cr_);
    }

    void Canvas::polygonPath(const std::vector<Vec2> &points) const
    {
        std::vector<Vec2> image;
        image.reserve(points.size());
        for (const Vec2 &p : points)
            image.push_back(toImage(p));
        if (image.empty() || !nearImage(lowerCorner(image), upperCorner(image)))
            return;
        cairo_new_sub_path(cr_);
        for (const Vec2 &p : image)
        {
            const Vec2 q = clamped(p);
            cairo_line_to(cr_, q.x(), q.y());
        }
        cairo_close_path(cr_);
    }

    void Canvas::polylinePath(const std::vector<Vec2> &points) const
    {
        if (points.size() < 2)
            return;
        bool joined = false;
        Vec2 last = Vec2::Zero();
        for (std::size_t k = 1; k < points.size(); ++k)
        {
            Vec2 a = toImage(points[k - 1]);
            Vec2 b = toImage(points[k]);
            if (!clip(a, b))
            {
                joined = false;
                continue;
            }
            if (!joined || (last - a).norm() > 1e-9)
                cairo_move_to(cr_, a.x(), a.y());
            cairo_line_to(cr_, b.x(), b.y());
            last = b;
            joined = true;
        }
    }

    void Canvas::fill(const Rgb &c, double alpha) const
    {
        cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
        cairo_fill(cr_);
    }

    void Canvas::fillKeepingPath(const Rgb &c, double alpha) const
    {
        cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
        cairo_fill_preserve(cr_);
    }

    void Canvas::stroke(const Rgb &c, double alpha, double width) const
    {
        cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
        cairo_set_line_width(cr_, width);
        cairo_stroke(cr_);
    }

    void Canvas::dashedStroke(const Rgb &c, double alpha, double width) const
    {
        const double dashes[] = {4.0, 3.0};
        cairo_set_dash(cr_, dashes, 2, 0.0);
        stroke(c, alpha, width);
        cairo_set_dash(cr_, nullptr, 0, 0.0);
    }

    bool Canvas::nearImage(const Vec2 &lo, const Vec2 &hi) const
    {
        return hi.x() >= -kMargin && hi.y() >= -kMargin && lo.x() <= width_ + kMargin && lo.y() <= height_ + kMargin;
    }
}  // namespace twinmcs::detail
