// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include <limits>
#include <memory>

namespace twinmcs
{
    class SpaceTimePairStateSpace;

    /**
     * A goal configuration reached at any time, on a SpaceTimePairStateSpace: a state satisfies the goal when
     * its configuration is within `threshold` (pair-space distance) of the goal configuration, whatever its
     * time. Goal samples are the goal configuration at a time drawn uniformly from its reachable part of
     * [0, horizon] (SpaceTimePairStateSpace::earliestArrival), so that bidirectional planners (RRT-Connect)
     * can grow a tree backwards in time from them.
     */
    class SpaceTimeGoalRegion : public ompl::base::GoalSampleableRegion
    {
    public:
        /**
         * @param si whose space is a SpaceTimePairStateSpace; @param goal a state of its pair space;
         * @param threshold the pair-space distance within which the goal counts as reached (px).
         * @throws ompl::Exception if the space is not a SpaceTimePairStateSpace or threshold is not finite and >= 0.
         */
        SpaceTimeGoalRegion(const ompl::base::SpaceInformationPtr &si, const ompl::base::State *goal, double threshold);

        /** The pair-space distance of the state's configuration from the goal configuration. */
        double distanceGoal(const ompl::base::State *state) const override;
        /** The goal configuration at a time drawn uniformly in [its earliest arrival, horizon], s. */
        void sampleGoal(ompl::base::State *state) const override;
        /** Unbounded: every sample has another time. */
        unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

        /** The goal configuration (a state of the pair space). */
        const ompl::base::State *goalConfiguration() const { return goal_.get(); }

    private:
        const SpaceTimePairStateSpace *space_;
        ompl::base::ScopedState<> goal_;
        mutable ompl::RNG rng_;
    };
}  // namespace twinmcs
