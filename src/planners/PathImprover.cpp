// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/PathImprover.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    PathImprover::PathImprover(ompl::base::SpaceInformationPtr si, ompl::base::OptimizationObjectivePtr objective,
                               double stepSize)
      : si_(std::move(si)), objective_(std::move(objective)), stepSize_(stepSize)
    {
        if (!si_)
            throw ompl::Exception("PathImprover", "needs space information, got null");
        if (!objective_)
            throw ompl::Exception("PathImprover", "needs an optimisation objective, got null");
        if (!std::isfinite(stepSize) || stepSize <= 0.0)
            throw ompl::Exception("PathImprover", "the step must be finite and > 0, got " + std::to_string(stepSize));
    }

    unsigned int PathImprover::improve(
        ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc, unsigned int patience,
        ompl::RNG &rng, const std::function<void(const ompl::geometric::PathGeometric &, ompl::base::Cost)> &better) const
    {
        if (path.getStateCount() < 3)
            return 0;
        ompl::base::Cost best = path.cost(objective_);
        unsigned int found = 0;
        for (unsigned int misses = 0; misses < patience && !ptc && !objective_->isSatisfied(best);)
        {
            ompl::geometric::PathGeometric candidate(path);
            // Both kinds of shortcut every round (no short-circuit: the partial ones also run after a whole one).
            const bool whole = shortcut(candidate, ptc, rng);
            const bool partial = partial_ && partialShortcut(candidate, ptc, rng);
            if (!whole && !partial)
            {
                ++misses;
                continue;
            }
            cutIntoSteps(si_, candidate, stepSize_);
            const ompl::base::Cost cost = candidate.cost(objective_);
            // Better by more than a rounding error, and certified again whole.
            const bool gain = objective_->isCostBetterThan(cost, best) &&
                              std::abs(cost.value() - best.value()) > 1e-9 * std::max(1.0, std::abs(best.value()));
            if (!gain || !candidate.check())
            {
                ++misses;
                continue;
            }
            // A better path is kept; a round that gains less than kMinGain of the cost still counts as a miss, so
            // that the improvement ends once it only polishes.
            const bool small = std::abs(cost.value() - best.value()) < kMinGain * std::abs(best.value());
            misses = small ? misses + 1 : 0;
            path = candidate;
            best = cost;
            ++found;
            if (better)
                better(path, best);
        }
        return found;
    }

    bool PathImprover::shortcut(ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc,
                                ompl::RNG &rng) const
    {
        std::vector<ompl::base::State *> &states = path.getStates();
        const std::size_t attempts = std::max<std::size_t>(8, states.size());
        std::vector<double> at;
        ompl::base::State *a = si_->allocState();
        ompl::base::State *b = si_->allocState();
        bool changed = false;
        for (std::size_t attempt = 0; attempt < attempts && !ptc && states.size() >= 3; ++attempt)
        {
            // The path's length so far at each state, in the space's distance.
            at.assign(1, 0.0);
            for (std::size_t i = 1; i < states.size(); ++i)
                at.push_back(at.back() + si_->distance(states[i - 1], states[i]));
            double t1 = rng.uniformReal(0.0, at.back()), t2 = rng.uniformReal(0.0, at.back());
            if (t1 > t2)
                std::swap(t1, t2);
            // A point near a state is that state (no new corner), as OMPL's snapToVertex does.
            const double snap = kSnap * at.back();
            const auto snapped = [&](double t) {
                const auto k = std::lower_bound(at.begin(), at.end(), t);
                if (k != at.end() && *k - t <= snap)
                    return *k;
                return k != at.begin() && t - *(k - 1) <= snap ? *(k - 1) : t;
            };
            t1 = snapped(t1);
            t2 = snapped(t2);
            // The segments they fall on: i holds t1 (states i, i + 1), j holds t2; one segment is straight already.
            const auto segment = [&](double t) {
                const std::size_t k = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), t) - at.begin());
                return std::min(k == 0 ? 0 : k - 1, states.size() - 2);
            };
            const std::size_t i = segment(t1), j = segment(t2);
            if (j <= i)
                continue;
            // The fraction is clamped and the point put back within bounds: a fraction a rounding error past 1
            // would carry a heading of pi past the SO(2) bound.
            const auto point = [&](std::size_t k, double t, ompl::base::State *out) {
                const double length = at[k + 1] - at[k];
                si_->getStateSpace()->interpolate(states[k], states[k + 1],
                                                  length > 0.0 ? std::clamp((t - at[k]) / length, 0.0, 1.0) : 0.0, out);
                si_->enforceBounds(out);
            };
            point(i, t1, a);
            point(j, t2, b);
            // The cost of what the shortcut replaces: a to state i + 1, on to state j, then to b.
            ompl::base::Cost replaced = objective_->motionCost(a, states[i + 1]);
            for (std::size_t k = i + 1; k < j; ++k)
                replaced = objective_->combineCosts(replaced, objective_->motionCost(states[k], states[k + 1]));
            replaced = objective_->combineCosts(replaced, objective_->motionCost(states[j], b));
            if (!objective_->isCostBetterThan(objective_->motionCost(a, b), replaced) || !si_->checkMotion(a, b))
                continue;
            // States i + 1 .. j give way to a and b (which lie on certified segments, so they are valid).
            for (std::size_t k = i + 1; k <= j; ++k)
                si_->freeState(states[k]);
            states.erase(states.begin() + static_cast<long>(i) + 1, states.begin() + static_cast<long>(j) + 1);
            // A point that is a state already (snapped to it) is not added again.
            auto at1 = states.begin() + static_cast<long>(i) + 1;
            if (si_->distance(b, *at1) > kSame)
                at1 = states.insert(at1, si_->cloneState(b));
            if (si_->distance(a, states[i]) > kSame)
                states.insert(at1, si_->cloneState(a));
            changed = true;
        }
        si_->freeState(a);
        si_->freeState(b);
        return changed;
    }

    bool PathImprover::partialShortcut(ompl::geometric::PathGeometric &path,
                                       const ompl::base::PlannerTerminationCondition &ptc, ompl::RNG &rng) const
    {
        const ompl::base::StateSpacePtr &space = si_->getStateSpace();
        if (!space->isCompound() || space->as<ompl::base::CompoundStateSpace>()->getSubspaceCount() < 2)
            return false;
        const auto *compound = space->as<ompl::base::CompoundStateSpace>();
        const int subspaces = static_cast<int>(compound->getSubspaceCount());
        std::vector<ompl::base::State *> &states = path.getStates();
        const std::size_t attempts = std::max<std::size_t>(8, states.size());
        std::vector<ompl::base::State *> between;
        bool changed = false;
        for (std::size_t attempt = 0; attempt < attempts && !ptc && states.size() >= 3; ++attempt)
        {
            const int last = static_cast<int>(states.size()) - 1;
            std::size_t i = static_cast<std::size_t>(rng.uniformInt(0, last));
            std::size_t j = static_cast<std::size_t>(rng.uniformInt(0, last));
            if (i > j)
                std::swap(i, j);
            if (j < i + 2)
                continue;
            const auto c = static_cast<unsigned int>(rng.uniformInt(0, subspaces - 1));
            const ompl::base::StateSpacePtr &sub = compound->getSubspace(c);
            const auto part = [c](const ompl::base::State *s) {
                return s->as<ompl::base::CompoundState>()->components[c];
            };
            while (between.size() < j - i - 1)
                between.push_back(si_->allocState());
            ompl::base::Cost replaced = objective_->identityCost(), now = objective_->identityCost();
            for (std::size_t k = i + 1; k < j; ++k)
            {
                ompl::base::State *s = between[k - i - 1];
                si_->copyState(s, states[k]);
                sub->interpolate(part(states[i]), part(states[j]), static_cast<double>(k - i) / static_cast<double>(j - i),
                                 s->as<ompl::base::CompoundState>()->components[c]);
                // Back within bounds, as shortcut() does: an interpolated heading may land a rounding error outside
                // SO(2)'s [-pi, pi).
                si_->enforceBounds(s);
                now = objective_->combineCosts(now, objective_->motionCost(k == i + 1 ? states[i] : between[k - i - 2], s));
            }
            now = objective_->combineCosts(now, objective_->motionCost(between[j - i - 2], states[j]));
            for (std::size_t k = i; k < j; ++k)
                replaced = objective_->combineCosts(replaced, objective_->motionCost(states[k], states[k + 1]));
            if (!objective_->isCostBetterThan(now, replaced) ||
                std::abs(now.value() - replaced.value()) <= kSame * std::max(1.0, std::abs(replaced.value())))
                continue;
            bool valid = true;
            for (std::size_t k = i + 1; k < j && valid; ++k)
                valid = si_->isValid(between[k - i - 1]) &&
                        si_->checkMotion(k == i + 1 ? states[i] : between[k - i - 2], between[k - i - 1]);
            if (!valid || !si_->checkMotion(between[j - i - 2], states[j]))
                continue;
            for (std::size_t k = i + 1; k < j; ++k)
                si_->copyState(states[k], between[k - i - 1]);
            changed = true;
        }
        for (ompl::base::State *s : between)
            si_->freeState(s);
        return changed;
    }

    void PathImprover::cutIntoSteps(const ompl::base::SpaceInformationPtr &si, ompl::geometric::PathGeometric &path,
                                    double stepSize)
    {
        if (path.getStateCount() < 2)
            return;
        ompl::geometric::PathGeometric cut(si, path.getState(0));
        std::vector<ompl::base::State *> pieces;
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
        {
            const ompl::base::State *a = path.getState(i - 1), *b = path.getState(i);
            // A segment of no length adds nothing (plans need strictly increasing times).
            if (!(si->distance(a, b) > kSame))
                continue;
            const unsigned int m =
                std::max(1u, static_cast<unsigned int>(std::ceil(si->distance(a, b) / stepSize - 1e-9)));
            bool accepted = true;
            for (unsigned int p = 1; p <= m && accepted; ++p)
            {
                ompl::base::State *piece = si->allocState();
                si->getStateSpace()->interpolate(a, b, static_cast<double>(p) / m, piece);
                accepted = si->checkMotion(pieces.empty() ? a : pieces.back(), piece);
                pieces.push_back(piece);
            }
            if (!accepted)
            {
                for (ompl::base::State *piece : pieces)
                    si->freeState(piece);
                pieces.assign(1, si->cloneState(b));
            }
            for (ompl::base::State *piece : pieces)
            {
                si->enforceBounds(piece);
                cut.append(piece);
                si->freeState(piece);
            }
            pieces.clear();
        }
        path = cut;
    }
}  // namespace twinmcs
