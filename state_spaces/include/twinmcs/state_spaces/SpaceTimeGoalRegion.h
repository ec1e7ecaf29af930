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

        /**
         * The pair-space distance of the state's configuration from the goal configuration; before the earliest
         * time (setEarliestTime()), that plus the threshold plus maxSpeed times the time still to wait, so that
         * such a state never satisfies the goal.
         */
        double distanceGoal(const ompl::base::State *state) const override;
        /**
         * The goal counts as reached only at times >= t (s; default 0): e.g. when a pair parked earlier at its
         * goal would still be run over by another pair. @throws ompl::Exception unless t is finite and >= 0.
         */
        void setEarliestTime(double t);
        /** The earliest time at which the goal counts as reached, s. */
        double getEarliestTime() const { return earliestTime_; }
        /** The goal configuration at a time drawn uniformly in [its earliest arrival and earliest time, horizon], s. */
        void sampleGoal(ompl::base::State *state) const override;
        /** Unbounded: every sample has another time. */
        unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

        /** The goal configuration (a state of the pair space). */
        const ompl::base::State *goalConfiguration() const { return goal_.get(); }

    private:
        const SpaceTimePairStateSpace *space_;
        ompl::base::ScopedState<> goal_;
        mutable ompl::RNG rng_;
        double earliestTime_{0.0};
    };
}  // namespace twinmcs
