// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/guide/PairGuide.h>

#include <twinmcs/model/ModelError.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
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

        // The largest float not above v (a clearance may only be under-stated).
        float roundedDown(double v)
        {
            const float f = static_cast<float>(v);
            return static_cast<double>(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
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
        if (headings < 4 || headings % 4 != 0)
            throw ModelError("guide_headings", "must be a multiple of 4 and >= 4, got " + std::to_string(headings));
        if (maxCells < 1000)
            throw ModelError("guide_cells", "must be >= 1000, got " + std::to_string(maxCells));
        if (!std::isfinite(safetyMargin) || safetyMargin <= 0.0)
            throw ModelError("safety_margin", "must be finite and > 0 px, got " + std::to_string(safetyMargin));
    }

    double PairGuide::travel(const PairPose &a, const PairPose &b)
    {
        const double turn = 0.5 * std::max(a.separation, b.separation) * headingGap(a.heading, b.heading);
        return std::hypot((b.center - a.center).norm(), turn);
    }

    PairGuide::PairGuide(const CollisionWorld &world, const PairPose &goal, const PairGuideOptions &options,
                         const std::function<bool()> &stop)
      : goal_(goal), headings_(options.headings())
    {
        const auto started = std::chrono::steady_clock::now();
        build(world, options, stop);
        buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }

    PairPose PairGuide::poseOf(std::size_t cell) const
    {
        long ix = 0, iy = 0;
        std::size_t k = 0;
        decode(cell, ix, iy, k);
        PairPose p;
        p.center = Vec2(x0_ + static_cast<double>(ix) * h_, y0_ + static_cast<double>(iy) * h_);
        // Headings in (-pi, pi], as SO(2) states hold them.
        p.heading = kTwoPi * static_cast<double>(k) / headings_;
        if (p.heading > kPi)
            p.heading -= kTwoPi;
        p.separation = goal_.separation;
        return p;
    }

    void PairGuide::build(const CollisionWorld &world, const PairGuideOptions &options,
                          const std::function<bool()> &stop)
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
        nodes_.assign(nx_ * ny_ * headings_, Node{kUnreached, std::numeric_limits<float>::quiet_NaN()});

        margin_ = options.safetyMargin();
        const double margin = margin_;
        const double turn = kTwoPi / headings_;
        // Edges: the 8 neighbours in x and y at the same heading, and the next heading bin either way in place.
        std::size_t n = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (dx != 0 || dy != 0)
                {
                    const double move = h_ * std::hypot(dx, dy);
                    offsets_[n++] = {dx, dy, 0, move, move};
                }
        for (int dk = -1; dk <= 1; dk += 2)
            offsets_[n++] = {0, 0, dk, 0.5 * goal_.separation * turn, reach_ * turn};
        // No edge needs more clearance than this at its ends, so clearances are capped there for speed.
        const double cap = std::max(h_ * std::sqrt(2.0), reach_ * turn) + 2.0 * margin + 1.0;
        // Clearance is 1-Lipschitz in how far the pair's points move, and turning by d moves none more than
        // reach d: a cell within d of the nearest anchor heading (0, 90, 180 or 270 degrees) at its place, when
        // that anchor is clear by cap + reach d, needs no query of its own: it is at least cap clear.
        const std::size_t quarter = headings_ / 4;
        const double anchorCap = cap + reach_ * turn * (quarter / 2 + 1);
        const auto exact = [&](std::size_t cell, double bound) {
            const PairPose p = poseOf(cell);
            return roundedDown(std::min({world.staticObstacleClearance(p, bound), world.boundsClearance(p), bound}));
        };
        const auto clearanceOf = [&](std::size_t cell) {
            float &c = nodes_[cell].clearance;
            if (std::isnan(c))
            {
                long ix = 0, iy = 0;
                std::size_t k = 0;
                decode(cell, ix, iy, k);
                const std::size_t a = ((k + quarter / 2) / quarter * quarter) % headings_;
                const std::size_t anchorCell = index(ix, iy, a);
                float &anchor = nodes_[anchorCell].clearance;
                if (std::isnan(anchor))
                    anchor = exact(anchorCell, anchorCap);
                const std::size_t gap = k > a ? std::min(k - a, headings_ - k + a) : std::min(a - k, headings_ - a + k);
                if (anchorCell != cell)
                    c = anchor - reach_ * turn * gap >= cap ? roundedDown(cap) : exact(cell, cap);
            }
            return static_cast<double>(c);
        };

        // The cells are settled in order of value with a bucket queue (Dial, 1969), buckets a third of the
        // smallest spacing wide.
        const double width = std::min(h_, 0.5 * goal_.separation * turn) / 3.0;
        std::vector<std::vector<std::uint32_t>> buckets;
        std::size_t pending = 0, peakPending = 0;
        const auto bucketOf = [width](float cost) { return static_cast<std::size_t>(cost / width); };
        const auto push = [&](std::size_t cell, float cost) {
            const std::size_t b = bucketOf(cost);
            if (b >= buckets.size())
                buckets.resize(b + 1);
            buckets[b].push_back(static_cast<std::uint32_t>(cell));
            peakPending = std::max(peakPending, ++pending);
        };
        // Seeds: the cells around the goal that a certified motion joins to it.
        const double goalClearance =
            std::min(world.staticObstacleClearance(goal_, cap), world.boundsClearance(goal_));
        const double fx = (goal_.center.x() - x0_) / h_, fy = (goal_.center.y() - y0_) / h_;
        const double fk = wrapped(goal_.heading) / turn;
        for (int ring = 0; ring < 2 && pending == 0; ++ring)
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
                        if (d < nodes_[cell].cost)
                        {
                            nodes_[cell].cost = d;
                            seeds_.push_back(cell);
                            push(cell, d);
                        }
                    }
        std::sort(seeds_.begin(), seeds_.end());
        seeds_.erase(std::unique(seeds_.begin(), seeds_.end()), seeds_.end());
        // Fast marching (Sethian 1996): a cell's value solves the eikonal equation |grad T| = 1 in the scaled
        // coordinates (x, y, (separation / 2) heading) from its settled neighbours along each axis, joined by
        // certified edges; first order, upwind. Unlike Dijkstra on the 8-neighbour grid, whose distances are
        // octile (up to 8 % long, and shortest along the grid's axes and diagonals), it is close to Euclidean in
        // every direction, so that a descent runs straight where the world is open.
        std::vector<bool> settled(nodes_.size(), false);
        const double spacing[3] = {h_, h_, 0.5 * goal_.separation * turn};
        const double sweeps[3] = {h_, h_, reach_ * turn};
        const auto axisNeighbour = [&](long ix, long iy, std::size_t k, int axis, int side) -> std::size_t {
            if (axis == 0)
                return ix + side < 0 || ix + side >= static_cast<long>(nx_) ? kNoCell : index(ix + side, iy, k);
            if (axis == 1)
                return iy + side < 0 || iy + side >= static_cast<long>(ny_) ? kNoCell : index(ix, iy + side, k);
            return index(ix, iy, (k + headings_ + side) % headings_);
        };
        const auto march = [&](std::size_t cell) {
            long ix = 0, iy = 0;
            std::size_t k = 0;
            decode(cell, ix, iy, k);
            std::array<std::pair<double, double>, 3> known{};
            std::size_t count = 0;
            for (int axis = 0; axis < 3; ++axis)
            {
                double least = std::numeric_limits<double>::infinity();
                for (int side = -1; side <= 1; side += 2)
                {
                    const std::size_t n = axisNeighbour(ix, iy, k, axis, side);
                    if (n != kNoCell && settled[n] && nodes_[n].cost < least && edgeCertified(cell, n, sweeps[axis]))
                        least = nodes_[n].cost;
                }
                if (std::isfinite(least))
                    known[count++] = {least, spacing[axis]};
            }
            for (std::size_t i = 1; i < count; ++i)
                for (std::size_t j = i; j > 0 && known[j] < known[j - 1]; --j)
                    std::swap(known[j], known[j - 1]);
            // Add the axes in order of their values while the solution stays above the next one.
            double value = known[0].first + known[0].second;
            for (std::size_t used = 2; used <= count && value > known[used - 1].first; ++used)
            {
                double a = 0.0, b = 0.0, c = -1.0;
                for (std::size_t i = 0; i < used; ++i)
                {
                    const double w = 1.0 / (known[i].second * known[i].second);
                    a += w;
                    b -= 2.0 * w * known[i].first;
                    c += w * known[i].first * known[i].first;
                }
                value = (-b + std::sqrt(std::max(0.0, b * b - 4.0 * a * c))) / (2.0 * a);
            }
            return value;
        };
        const auto relax = [&](std::size_t cell) {
            ++reached_;
            long ix = 0, iy = 0;
            std::size_t k = 0;
            decode(cell, ix, iy, k);
            for (int axis = 0; axis < 3; ++axis)
                for (int side = -1; side <= 1; side += 2)
                {
                    const std::size_t next = axisNeighbour(ix, iy, k, axis, side);
                    if (next == kNoCell || settled[next] || clearanceOf(next) <= margin ||
                        !edgeCertified(cell, next, sweeps[axis]))
                        continue;
                    const float value = static_cast<float>(march(next));
                    if (value < nodes_[next].cost)
                    {
                        nodes_[next].cost = value;
                        push(next, value);
                    }
                }
        };
        // A marching update may land in the bucket being settled (its value can exceed the settled one by
        // less than the width): such cells are settled in the same bucket, in a further round.
        std::vector<std::uint32_t> current;
        // The stop condition is polled every kPollStride settled cells; a stopped build is incomplete.
        constexpr std::size_t kPollStride = 4096;
        std::size_t nextPoll = kPollStride;
        for (std::size_t b = 0; pending > 0 && complete_; ++b)
        {
            while (!buckets[b].empty() && complete_)
            {
                current.clear();
                current.swap(buckets[b]);
                pending -= current.size();
                for (const std::uint32_t cell : current)
                    if (!settled[cell] && bucketOf(nodes_[cell].cost) == b)
                    {
                        settled[cell] = true;
                        relax(cell);
                    }
                if (stop && reached_ >= nextPoll)
                {
                    nextPoll = reached_ + kPollStride;
                    complete_ = !stop();
                }
            }
            std::vector<std::uint32_t>().swap(buckets[b]);
        }
        memoryBytes_ = nodes_.capacity() * sizeof(Node) + seeds_.capacity() * sizeof(std::size_t) +
                       settled.capacity() / 8 + buckets.capacity() * sizeof(buckets[0]) +
                       peakPending * sizeof(std::uint32_t);
    }

    std::size_t PairGuide::cellsNear(const PairPose &pose, int ring, std::array<std::size_t, 64> &out) const
    {
        const double turn = kTwoPi / headings_;
        const long bx = static_cast<long>(std::floor((pose.center.x() - x0_) / h_));
        const long by = static_cast<long>(std::floor((pose.center.y() - y0_) / h_));
        const long bk = static_cast<long>(std::floor(wrapped(pose.heading) / turn));
        const long h = static_cast<long>(headings_);
        std::size_t n = 0;
        for (long dk = -ring; dk <= 1 + ring; ++dk)
            for (long dy = -ring; dy <= 1 + ring; ++dy)
                for (long dx = -ring; dx <= 1 + ring; ++dx)
                {
                    const long ix = bx + dx, iy = by + dy;
                    if (ix < 0 || iy < 0 || ix >= static_cast<long>(nx_) || iy >= static_cast<long>(ny_))
                        continue;
                    out[n++] = index(ix, iy, static_cast<std::size_t>(((bk + dk) % h + h) % h));
                }
        return n;
    }

    std::size_t PairGuide::bestCellNear(const PairPose &pose, double &value) const
    {
        std::size_t best = kNoCell;
        value = std::numeric_limits<double>::infinity();
        std::array<std::size_t, 64> cells{};
        for (int ring = 0; ring < 2 && best == kNoCell; ++ring)
        {
            const std::size_t n = cellsNear(pose, ring, cells);
            for (std::size_t i = 0; i < n; ++i)
            {
                const float c = nodes_[cells[i]].cost;
                if (c == kUnreached)
                    continue;
                const double v = c + travel(pose, poseOf(cells[i]));
                if (v < value)
                {
                    value = v;
                    best = cells[i];
                }
            }
        }
        return best;
    }

    double PairGuide::costToGo(const PairPose &pose) const
    {
        // Inside a box of 8 reached cells: the trilinear interpolation of their values (smooth, so that the
        // local search sees a gradient); elsewhere the least cell value plus the travel to that cell.
        const double turn = kTwoPi / headings_;
        const double fx = (pose.center.x() - x0_) / h_, fy = (pose.center.y() - y0_) / h_;
        const double fk = wrapped(pose.heading) / turn;
        const long bx = static_cast<long>(std::floor(fx)), by = static_cast<long>(std::floor(fy));
        const long bk = static_cast<long>(std::floor(fk));
        double value = std::numeric_limits<double>::infinity();
        if (bx >= 0 && by >= 0 && bx + 1 < static_cast<long>(nx_) && by + 1 < static_cast<long>(ny_))
        {
            const double u = fx - bx, v = fy - by, w = fk - bk;
            double sum = 0.0;
            for (int corner = 0; corner < 8 && std::isfinite(sum); ++corner)
            {
                const int dx = corner & 1, dy = (corner >> 1) & 1, dk = (corner >> 2) & 1;
                const std::size_t cell = index(bx + dx, by + dy, static_cast<std::size_t>(bk + dk) % headings_);
                sum += (dx ? u : 1.0 - u) * (dy ? v : 1.0 - v) * (dk ? w : 1.0 - w) * nodes_[cell].cost;
            }
            value = sum;
        }
        if (!std::isfinite(value))
            bestCellNear(pose, value);
        // Near the goal (within the cells that are joined to it) the travel straight to it: the goal is the
        // minimum, 0.
        if (!seeds_.empty() && (pose.center - goal_.center).norm() <= 2.0 * h_ &&
            headingGap(pose.heading, goal_.heading) <= 2.0 * turn)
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
            // The next pose is the neighbour along whose certified edge the cost-to-go falls most steeply (per
            // unit of travel), or the goal itself from a cell joined to it when that is at least as steep.
            const double c = nodes_[cell].cost;
            double best = 0.0;
            bool toGoal = false;
            if (std::binary_search(seeds_.begin(), seeds_.end(), cell))
            {
                const double t = travel(poseOf(cell), goal_);
                toGoal = true;
                best = t > 0.0 ? c / t : std::numeric_limits<double>::infinity();
            }
            std::size_t next = kNoCell;
            long ix = 0, iy = 0;
            std::size_t k = 0;
            decode(cell, ix, iy, k);
            for (const Offset &o : offsets_)
            {
                const std::size_t j = neighbour(ix, iy, k, o);
                if (j == kNoCell || !(nodes_[j].cost < c) || !edgeCertified(cell, j, o.sweep))
                    continue;
                const double slope = (c - nodes_[j].cost) / o.travel;
                if (slope > best)
                {
                    best = slope;
                    next = j;
                    toGoal = false;
                }
            }
            if (toGoal)
            {
                out[written++] = goal_;
                break;
            }
            if (next == kNoCell)
                break;
            cell = next;
            out[written++] = poseOf(cell);
        }
        return written;
    }
}  // namespace twinmcs
