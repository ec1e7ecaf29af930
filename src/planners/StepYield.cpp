// SPDX-License-Identifier: BSD-3-Clause
// StepRecovery::yield(): pairs make way for one another (docs/algorithms.md, "Yielding"). The guide steps and
// the bridge are in StepRecovery.cpp.
#include <twinmcs/planners/StepRecovery.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace twinmcs
{
    namespace
    {
        // How far any point of a pair moves along a straight motion between two poses of one separation, px:
        // |dc| + reach |dheading| (the StickPairStateSpace distance), the sweep that certifies it.
        double sweep(const PairPose &a, const PairPose &b, double reach)
        {
            const double turn = std::abs(std::remainder(b.heading - a.heading, 2.0 * boost::math::constants::pi<double>()));
            return (b.center - a.center).norm() + reach * turn + std::abs(b.separation - a.separation);
        }
    }  // namespace

    double StepRecovery::clearanceFromOthers(const PairStateView::Poses &poses, std::size_t k,
                                             const PairPose &pose) const
    {
        double least = CollisionWorld::kNoCap;
        for (std::size_t m = 0; m < view_->pairCount(); ++m)
            if (m != k)
                least = std::min(least, world_->pairClearance(pose, poses[m], least));
        return least;
    }

    bool StepRecovery::offRoute(const std::vector<PairPose> &route, const PairPose &pose) const
    {
        const PairGeometry &geometry = world_->pairGeometry();
        const double reachPose = geometry.reach(pose.separation);
        // The clearance at a motion's end only matters up to the longest sweep (plus the margins).
        double cap = 1.0;
        for (std::size_t i = 1; i < route.size(); ++i)
            cap = std::max(cap, sweep(route[i - 1], route[i], geometry.reach(route[i].separation)));
        cap += 2.0 * margin_ + 1.0;
        double previous = 0.0;
        for (std::size_t i = 0; i < route.size(); ++i)
        {
            const double reachRoute = geometry.reach(route[i].separation);
            // Points of two pairs are no nearer than their centres' distance less both reaches.
            const double bound = (pose.center - route[i].center).norm() - reachPose - reachRoute;
            const double c = bound >= cap ? bound : world_->pairClearance(route[i], pose, cap);
            if (!(c > margin_))
                return false;
            if (i > 0 && !(previous + c > sweep(route[i - 1], route[i], reachRoute) + 2.0 * margin_))
                return false;
            previous = c;
        }
        return true;
    }

    bool StepRecovery::yield(const ompl::base::State *current, double arrivedDistance, std::size_t maxCells,
                             std::vector<ompl::base::State *> &out) const
    {
        if (view_ == nullptr || !world_ || view_->pairCount() < 2 || maxCells == 0 || view_->timed())
            return false;
        const std::size_t n = view_->pairCount();
        PairStateView::Poses from;
        view_->read(current, from);
        // The pairs that may go, farthest from their goals first.
        std::vector<std::pair<double, std::size_t>> movers;
        for (std::size_t k = 0; k < n && k < guides_.size(); ++k)
        {
            if (!guides_[k] || robotShift(from[k], guides_[k]->goal()) <= arrivedDistance)
                continue;
            const double cost = guides_[k]->costToGo(from[k]);
            if (std::isfinite(cost))
                movers.emplace_back(-cost, k);
        }
        std::sort(movers.begin(), movers.end());
        std::vector<PairPose> chain(kRouteCapacity);
        for (const auto &mover : movers)
        {
            const std::size_t a = mover.second;
            const std::size_t length = guides_[a]->descent(from[a], chain.data(), chain.size());
            if (length == 0 || PairGuide::travel(chain[length - 1], guides_[a]->goal()) > 1e-9)
                continue;
            // The route: from where the pair is, along its guide's path to its goal.
            std::vector<PairPose> route(1, from[a]);
            route.insert(route.end(), chain.begin(), chain.begin() + static_cast<long>(length));
            // Every pair on the route moves off it, to the nearest place its own guide's lattice reaches.
            PairStateView::Poses poses = from;
            std::vector<std::pair<std::size_t, std::vector<PairPose>>> moves;
            bool parted = true;
            for (std::size_t b = 0; b < n && parted; ++b)
            {
                if (b == a || offRoute(route, poses[b]))
                    continue;
                std::vector<PairPose> aside;
                if (b < guides_.size() && guides_[b])
                    aside = guides_[b]->nearestWhere(
                        poses[b], [&](const PairPose &p) { return clearanceFromOthers(poses, b, p); },
                        [&](const PairPose &p) { return offRoute(route, p); }, maxCells);
                parted = !aside.empty();
                if (parted)
                {
                    poses[b] = aside.back();
                    moves.emplace_back(b, std::move(aside));
                }
            }
            if (!parted)
                continue;
            moves.emplace_back(a, std::vector<PairPose>(route.begin() + 1, route.end()));
            // The moves in turn, in steps, each a certified motion from the last state.
            std::vector<ompl::base::State *> states;
            PairStateView::Poses at = from;
            bool walked = true;
            for (const auto &[k, path] : moves)
            {
                std::size_t index = 0;
                while (walked && index < path.size() && robotShift(at[k], path.back()) > 1e-9)
                {
                    ompl::base::State *next = si_->allocState();
                    walked = stepAlong(states.empty() ? current : states.back(), at, k, path.data(), path.size(),
                                       index, next);
                    if (walked)
                        states.push_back(next);
                    else
                        si_->freeState(next);
                }
                if (!walked)
                    break;
            }
            if (walked)
            {
                out.insert(out.end(), states.begin(), states.end());
                return true;
            }
            for (ompl::base::State *state : states)
                si_->freeState(state);
        }
        return false;
    }
}  // namespace twinmcs
