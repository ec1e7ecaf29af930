// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/guide/PairGuide.h>

#include <twinmcs/model/ModelError.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <utility>

namespace twinmcs
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        constexpr double kTwoPi = 2.0 * kPi;
        constexpr float kUnreached = std::numeric_limits<float>::infinity();

        // |b - a| on the circle, rad in [0, pi].
        double headingGap(double a, double b)
        {
            const double d = std::fmod(std::abs(b - a), kTwoPi);
            return d > kPi ? kTwoPi - d : d;
        }

        // The heading in [0, 2 pi).
        double wrapped(double heading)
        {
            const double w = std::fmod(heading, kTwoPi);
            return w < 0.0 ? w + kTwoPi : w;
        }
    }  // namespace

    PairGuideOptions::PairGuideOptions(double resolution, unsigned int headings, std::size_t maxCells,
                                       double safetyMargin)
      : resolution_(resolution), headings_(headings), maxCells_(maxCells), safetyMargin_(safetyMargin)
    {
        if (!std::isfinite(resolution) || resolution < 0.0)
            throw ModelError("guide_resolution", "must be finite and >= 0 px, got " + std::to_string(resolution));
        if (headings < 4)
            throw ModelError("guide_headings", "must be >= 4, got " + std::to_string(headings));
        if (maxCells < 1000)
            throw ModelError("guide_cells", "must be >= 1000, got " + std::to_string(maxCells));
        if (!std::isfinite(safetyMargin) || safetyMargin <= 0.0)
            throw ModelError("safety_margin", "must be finite and > 0 px, got " + std::to_string(safetyMargin));
    }

    double PairGuide::travel(const PairPose &a, const PairPose &b)
    {
        return (b.center - a.center).norm() + 0.5 * std::max(a.separation, b.separation) * headingGap(a.heading, b.heading);
    }

    PairGuide::PairGuide(const CollisionWorld &world, const PairPose &goal, const PairGuideOptions &options)
      : goal_(goal), headings_(options.headings())
    {
        const auto started = std::chrono::steady_clock::now();
        build(world, options);
        buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }

    PairPose PairGuide::poseOf(std::size_t cell) const
    {
        const std::size_t k = cell % headings_;
        const std::size_t rest = cell / headings_;
        PairPose p;
        p.center = Vec2(x0_ + static_cast<double>(rest % nx_) * h_, y0_ + static_cast<double>(rest / nx_) * h_);
        // Headings in (-pi, pi], as SO(2) states hold them.
        p.heading = kTwoPi * static_cast<double>(k) / headings_;
        if (p.heading > kPi)
            p.heading -= kTwoPi;
        p.separation = goal_.separation;
        return p;
    }

    void PairGuide::build(const CollisionWorld &world, const PairGuideOptions &options)
    {
        const WorldBounds &b = world.bounds();
        const double area = b.width() * b.height();
        // The finest spacing that keeps the lattice within its cell budget.
        const double budget = std::sqrt(area * headings_ / static_cast<double>(options.maxCells()));
        h_ = std::max(options.resolution() > 0.0 ? options.resolution() : PairGuideOptions::kMinResolution, budget);
        nx_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(b.width() / h_)));
        ny_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(b.height() / h_)));
        x0_ = b.xmin() + 0.5 * (b.width() - static_cast<double>(nx_ - 1) * h_);
        y0_ = b.ymin() + 0.5 * (b.height() - static_cast<double>(ny_ - 1) * h_);
        reach_ = world.pairGeometry().reach(goal_.separation);
        const std::size_t cells = nx_ * ny_ * headings_;
        cost_.assign(cells, kUnreached);
        clearance_.assign(cells, std::numeric_limits<float>::quiet_NaN());

        margin_ = options.safetyMargin();
        const double margin = margin_;
        const double turn = kTwoPi / headings_;
        std::size_t n = 0;
        for (int dk = -1; dk <= 1; ++dk)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    if (dx == 0 && dy == 0 && dk == 0)
                        continue;
                    const double move = h_ * std::hypot(dx, dy);
                    offsets_[n++] = {dx, dy, dk, move + 0.5 * goal_.separation * turn * std::abs(dk),
                                    move + reach_ * turn * std::abs(dk)};
                }
        // No edge needs more clearance than this at its ends, so clearances are capped there for speed.
        const double cap = h_ * std::sqrt(2.0) + reach_ * turn + 2.0 * margin + 1.0;
        const auto clearanceOf = [&](std::size_t cell) {
            float &c = clearance_[cell];
            if (std::isnan(c))
            {
                const PairPose p = poseOf(cell);
                c = static_cast<float>(
                    std::min({world.staticObstacleClearance(p, cap), world.boundsClearance(p), cap}));
            }
            return static_cast<double>(c);
        };

        using Entry = std::pair<float, std::uint32_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
        std::size_t peakQueue = 0;
        // Seeds: the cells around the goal that a certified motion joins to it.
        const double goalClearance =
            std::min(world.staticObstacleClearance(goal_, cap), world.boundsClearance(goal_));
        const double fx = (goal_.center.x() - x0_) / h_, fy = (goal_.center.y() - y0_) / h_;
        const double fk = wrapped(goal_.heading) / turn;
        for (int ring = 0; ring < 2 && queue.empty(); ++ring)
            for (int dk = -ring; dk <= 1 + ring; ++dk)
                for (int dy = -ring; dy <= 1 + ring; ++dy)
                    for (int dx = -ring; dx <= 1 + ring; ++dx)
                    {
                        const long ix = static_cast<long>(std::floor(fx)) + dx;
                        const long iy = static_cast<long>(std::floor(fy)) + dy;
                        if (ix < 0 || iy < 0 || ix >= static_cast<long>(nx_) || iy >= static_cast<long>(ny_))
                            continue;
                        const long kk = (static_cast<long>(std::floor(fk)) + dk) % static_cast<long>(headings_);
                        const std::size_t cell =
                            index(ix, iy, static_cast<std::size_t>(kk < 0 ? kk + headings_ : kk));
                        const PairPose p = poseOf(cell);
                        const double c = clearanceOf(cell);
                        const double sweep = (p.center - goal_.center).norm() + reach_ * headingGap(p.heading, goal_.heading);
                        if (c <= margin || !(c + goalClearance > sweep + 2.0 * margin))
                            continue;
                        const float d = static_cast<float>(travel(goal_, p));
                        if (d < cost_[cell])
                        {
                            cost_[cell] = d;
                            seeds_.push_back(cell);
                            queue.emplace(d, static_cast<std::uint32_t>(cell));
                        }
                    }
        std::sort(seeds_.begin(), seeds_.end());
        seeds_.erase(std::unique(seeds_.begin(), seeds_.end()), seeds_.end());
        while (!queue.empty())
        {
            peakQueue = std::max(peakQueue, queue.size());
            const auto [d, cell] = queue.top();
            queue.pop();
            if (d > cost_[cell])
                continue;
            ++reached_;
            const std::size_t k = cell % headings_;
            const std::size_t rest = cell / headings_;
            const long ix = static_cast<long>(rest % nx_), iy = static_cast<long>(rest / nx_);
            for (const Offset &o : offsets_)
            {
                const long jx = ix + o.dx, jy = iy + o.dy;
                if (jx < 0 || jy < 0 || jx >= static_cast<long>(nx_) || jy >= static_cast<long>(ny_))
                    continue;
                const std::size_t jk = (k + headings_ + o.dk) % headings_;
                const std::size_t next = index(jx, jy, jk);
                const float nd = static_cast<float>(d + o.travel);
                if (!(nd < cost_[next]))
                    continue;
                if (clearanceOf(next) <= margin || !edgeCertified(cell, next, o.sweep))
                    continue;
                cost_[next] = nd;
                queue.emplace(nd, static_cast<std::uint32_t>(next));
            }
        }
        memoryBytes_ = cost_.capacity() * sizeof(float) + clearance_.capacity() * sizeof(float) +
                       peakQueue * sizeof(Entry);
    }

    std::size_t PairGuide::bestCellNear(const PairPose &pose, double &value) const
    {
        const double turn = kTwoPi / headings_;
        const double fx = (pose.center.x() - x0_) / h_, fy = (pose.center.y() - y0_) / h_;
        const long bx = static_cast<long>(std::floor(fx)), by = static_cast<long>(std::floor(fy));
        const long bk = static_cast<long>(std::floor(wrapped(pose.heading) / turn));
        std::size_t best = kNoCell;
        value = std::numeric_limits<double>::infinity();
        for (int ring = 0; ring < 2 && best == kNoCell; ++ring)
            for (long dk = -ring; dk <= 1 + ring; ++dk)
                for (long dy = -ring; dy <= 1 + ring; ++dy)
                    for (long dx = -ring; dx <= 1 + ring; ++dx)
                    {
                        const long ix = bx + dx, iy = by + dy;
                        if (ix < 0 || iy < 0 || ix >= static_cast<long>(nx_) || iy >= static_cast<long>(ny_))
                            continue;
                        const long kk = (bk + dk) % static_cast<long>(headings_);
                        const std::size_t cell = index(ix, iy, static_cast<std::size_t>(kk < 0 ? kk + headings_ : kk));
                        const float c = cost_[cell];
                        if (c == kUnreached)
                            continue;
                        const double v = c + travel(pose, poseOf(cell));
                        if (v < value)
                        {
                            value = v;
                            best = cell;
                        }
                    }
        return best;
    }

    double PairGuide::costToGo(const PairPose &pose) const
    {
        double value = 0.0;
        bestCellNear(pose, value);
        // Near the goal (within the cells that are joined to it) the travel straight to it: the goal is the
        // minimum, 0.
        if (!seeds_.empty() && (pose.center - goal_.center).norm() <= 2.0 * h_ &&
            headingGap(pose.heading, goal_.heading) <= 2.0 * kTwoPi / headings_)
            value = std::min(value, travel(pose, goal_));
        return value;
    }

    std::size_t PairGuide::descent(const PairPose &from, PairPose *out, std::size_t capacity) const
    {
        double value = 0.0;
        std::size_t cell = bestCellNear(from, value);
        if (cell == kNoCell || capacity == 0)
            return 0;
        std::size_t written = 0;
        out[written++] = poseOf(cell);
        while (written < capacity)
        {
            // The next pose is the neighbour along which the cost-to-go is least (Dijkstra's parent), or the goal
            // itself from a cell joined to it.
            const double c = cost_[cell];
            double best = std::numeric_limits<double>::infinity();
            if (std::binary_search(seeds_.begin(), seeds_.end(), cell))
                best = travel(poseOf(cell), goal_);
            std::size_t next = kNoCell;
            const std::size_t k = cell % headings_;
            const std::size_t rest = cell / headings_;
            const long ix = static_cast<long>(rest % nx_), iy = static_cast<long>(rest / nx_);
            for (const Offset &o : offsets_)
            {
                const long jx = ix + o.dx, jy = iy + o.dy;
                if (jx < 0 || jy < 0 || jx >= static_cast<long>(nx_) || jy >= static_cast<long>(ny_))
                    continue;
                const std::size_t j = index(jx, jy, (k + headings_ + o.dk) % headings_);
                if (!(cost_[j] < c) || !edgeCertified(cell, j, o.sweep))
                    continue;
                const double via = cost_[j] + o.travel;
                if (via < best)
                {
                    best = via;
                    next = j;
                }
            }
            if (next == kNoCell)
            {
                if (std::isfinite(best))
                    out[written++] = goal_;
                break;
            }
            cell = next;
            out[written++] = poseOf(cell);
        }
        return written;
    }
}  // namespace twinmcs
