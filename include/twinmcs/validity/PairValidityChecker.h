// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/collision/CollisionWorld.h>
#include <twinmcs/validity/PairStateView.h>

#include <ompl/base/StateValidityChecker.h>

#include <memory>

namespace twinmcs
{
    /**
     * State validity for robot pairs in a CollisionWorld: every pair (discs and stick) strictly inside the
     * world bounds, clear of every obstacle and of every other pair by more than a safety margin. On a
     * SpaceTimePairStateSpace the obstacles are taken where they are at the state's time.
     *
     * const and thread-safe: isValid() and clearance() read immutable data only, allocate nothing and log
     * nothing. Clearances are exact (our planar distance code), so touching is always a collision.
     */
    class PairValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /**
         * @param si over a StickPairStateSpace or MultiPairStateSpace, or a SpaceTimePairStateSpace over one;
         * @param world the obstacles and bounds (shared, immutable);
         * @param safetyMargin clearance (px) at or below which a state is invalid; > 0 makes touching invalid
         *        with a margin for floating-point error (default 1e-3 px).
         * @throws ompl::Exception for another space, a null world, or a margin not finite and > 0.
         */
        PairValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const CollisionWorld> world,
                            double safetyMargin = kDefaultSafetyMargin);

        /** True if every pair's clearance exceeds the safety margin (at the state's time, on a space-time space). */
        bool isValid(const ompl::base::State *state) const override;

        /** OMPL's clearance(state, validState, validStateAvailable) stays visible beside the overloads here. */
        using ompl::base::StateValidityChecker::clearance;

        /** The smallest exact clearance (px) between any pair and the bounds, the obstacles or another pair. */
        double clearance(const ompl::base::State *state) const override;

        /**
         * The smallest clearance (px) of the given poses (pairCount() of them) with the obstacles where they are
         * at time t (s), capped at `cap` for speed.
         */
        double clearance(const PairStateView::Poses &poses, double cap = CollisionWorld::kNoCap, double t = 0.0) const;

        /** The world the states are checked in. */
        const CollisionWorld &world() const { return *world_; }
        /** The world, shared (for precomputed structures, such as guides, that are keyed on it). */
        const std::shared_ptr<const CollisionWorld> &sharedWorld() const { return world_; }
        /** Reads the pairs' poses (and time) out of a state. */
        const PairStateView &view() const { return view_; }
        /** The clearance (px) at or below which a state is invalid. */
        double safetyMargin() const { return safetyMargin_; }

        /** Default safety margin, px. */
        static constexpr double kDefaultSafetyMargin = 1e-3;

    private:
        std::shared_ptr<const CollisionWorld> world_;
        PairStateView view_;
        double safetyMargin_;
    };
}  // namespace twinmcs
