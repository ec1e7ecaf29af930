// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/guide/PairGuide.h>
#include <twinmcs/validity/PairStateView.h>

#include <ompl/base/Goal.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <memory>
#include <vector>

namespace twinmcs
{
    /**
     * How a step-wise planner gets out of a place where its local search is stuck (docs/algorithms.md,
     * "Recovery"), in two ways:
     * - guideStep(): every pair moves along its guide's path (PairGuide::descent) to the farthest pose of that
     *   path within one step that a certified motion reaches; all pairs together when the joint motion is
     *   valid, else one pair at a time (the others wait). This is the descent of Barraquand & Latombe's
     *   Randomized Path Planner (1991) on a navigation function, so it cannot be caught in a local minimum.
     * - bridge(): OMPL's RRT-Connect (Kuffner & LaValle 2000) from the current state to the goal, with a
     *   deterministic iteration budget, its path shortened by OMPL's simplifier (shortcutting, Hauser &
     *   Ng-Thow-Hing 2010) and cut into steps. It joins what the guides do not see: a pair in another pair's
     *   way, and passages finer than the guide's lattice.
     * Every motion either makes is certified by the space information's motion validator.
     */
    class StepRecovery
    {
    public:
        /**
         * @param si the problem's space information; @param stepSize the planner's step, px (how far the robot
         *        that moves most moves in one step; the state-space distance on a space without pairs).
         * @throws ompl::Exception if si is null or the step is not finite and > 0.
         */
        StepRecovery(ompl::base::SpaceInformationPtr si, double stepSize);

        /**
         * Robot pairs: the view of the states, each pair's guide (null where it has none) and goal pose.
         * A space-time problem passes `timeStep`, which sets the time of a step's end from its start.
         */
        void setPairs(const PairStateView *view, std::vector<std::shared_ptr<const PairGuide>> guides,
                      std::function<void(const ompl::base::State *, ompl::base::State *)> timeStep);

        /** True if pair k has a guide and its guide reaches the goal from `pose`. */
        bool guides(std::size_t k, const PairPose &pose) const;

        /**
         * One step along the guides from `current` into `next` (pairs within `arrivedDistance` px of their goal
         * poses' robot centres stay). @return false when no pair can move along its guide.
         */
        bool guideStep(const ompl::base::State *current, ompl::base::State *next, double arrivedDistance);

        /**
         * RRT-Connect from `current` to `goal`, stopped by `ptc` or after `iterations` iterations. On success the
         * path after `current`, cut so that no step is longer than the step size, is appended to `out` (new
         * states the caller frees).
         * @return true if it reached the goal.
         */
        bool bridge(const ompl::base::State *current, const ompl::base::GoalPtr &goal,
                    const ompl::base::PlannerTerminationCondition &ptc, unsigned int iterations,
                    std::vector<ompl::base::State *> &out) const;

    private:
        /** The largest robot-centre displacement between two poses of a pair, px. */
        static double robotShift(const PairPose &a, const PairPose &b);
        /** True if `to` (pair poses) is a valid step from `current`, time set; `next` holds it on success. */
        bool tryMove(const ompl::base::State *current, const PairStateView::Poses &to, ompl::base::State *next) const;

        ompl::base::SpaceInformationPtr si_;
        double stepSize_;
        const PairStateView *view_{nullptr};
        std::vector<std::shared_ptr<const PairGuide>> guides_;
        std::function<void(const ompl::base::State *, ompl::base::State *)> timeStep_;
        std::vector<PairPose> chain_;
    };
}  // namespace twinmcs
