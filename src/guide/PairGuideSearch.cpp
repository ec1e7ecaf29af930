// SPDX-License-Identifier: BSD-3-Clause
// PairGuide: searches over the lattice besides the cost-to-go (the build and the queries are in PairGuide.cpp).
#include <twinmcs/guide/PairGuide.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>

namespace twinmcs
{
    std::vector<PairPose> PairGuide::nearestWhere(const PairPose &from,
                                                  const std::function<double(const PairPose &)> &clearanceFrom,
                                                  const std::function<bool(const PairPose &)> &target,
                                                  std::size_t maxCells) const
    {
        std::vector<PairPose> path;
        if (maxCells == 0)
            return path;
        struct Visit
        {
            double travel;
            double clearance;
            std::size_t parent;
            bool settled;
        };
        std::unordered_map<std::size_t, Visit> visits;
        visits.reserve(std::min<std::size_t>(4 * maxCells, nodes_.size()));
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
        // Sources: the reached cells of the 2 x 2 x 2 that enclose `from` that keep clear of the other bodies, at
        // their travel from it, or of the 4 x 4 x 4 when none does (another pair may stand close).
        std::array<std::size_t, 64> cells{};
        for (int ring = 0; ring < 2 && queue.empty(); ++ring)
        {
            const std::size_t n = cellsNear(from, ring, cells);
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::size_t cell = cells[i];
                if (!std::isfinite(nodes_[cell].cost))
                    continue;
                const PairPose p = poseOf(cell);
                const double clearance = clearanceFrom(p);
                if (!(clearance > margin_))
                    continue;
                const double t = travel(from, p);
                visits[cell] = Visit{t, clearance, kNoCell, false};
                queue.emplace(t, cell);
            }
        }
        std::size_t settledCount = 0;
        std::size_t found = kNoCell;
        while (!queue.empty() && settledCount < maxCells)
        {
            const auto [sofar, cell] = queue.top();
            queue.pop();
            Visit &visit = visits[cell];
            if (visit.settled || sofar > visit.travel)
                continue;
            visit.settled = true;
            ++settledCount;
            if (target(poseOf(cell)))
            {
                found = cell;
                break;
            }
            const double clearance = visit.clearance;
            long ix = 0, iy = 0;
            std::size_t k = 0;
            decode(cell, ix, iy, k);
            for (const Offset &o : offsets_)
            {
                const std::size_t j = neighbour(ix, iy, k, o);
                if (j == kNoCell || !std::isfinite(nodes_[j].cost) || !edgeCertified(cell, j, o.sweep))
                    continue;
                auto [it, fresh] = visits.try_emplace(j, Visit{0.0, 0.0, kNoCell, false});
                if (fresh)
                    it->second = Visit{std::numeric_limits<double>::infinity(), clearanceFrom(poseOf(j)), kNoCell, false};
                Visit &next = it->second;
                if (next.settled || !(next.clearance > margin_) || !(clearance + next.clearance > o.sweep + 2.0 * margin_))
                    continue;
                const double t = sofar + o.travel;
                if (t < next.travel)
                {
                    next.travel = t;
                    next.parent = cell;
                    queue.emplace(t, j);
                }
            }
        }
        if (found == kNoCell)
            return path;
        for (std::size_t cell = found; cell != kNoCell; cell = visits[cell].parent)
            path.push_back(poseOf(cell));
        std::reverse(path.begin(), path.end());
        return path;
    }
}  // namespace twinmcs
