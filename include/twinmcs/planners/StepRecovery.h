// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/collision/CollisionWorld.h>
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
     *   Ng-Thow-Hing 2010) and cut into steps. It joins what the guides do not see: passages finer than the
     *   guide's lattice, and pairs in each other's way that yield() could not part.
     * - yield(): pairs make way for one another (several pairs): one pair's whole guide path is taken as its
     *   route, every other pair that stands on it first moves to the nearest lattice pose off it (a search over
     *   its own guide's lattice that keeps clear of the pairs where they are), then the pair follows its
     *   route to its goal. Prioritised planning (Erdmann & Lozano-Perez 1987) with the pairs that block the
     *   route pushed aside, as in Push and Swap (Luna & Bekris 2011); the pairs are tried in order of their
     *   cost-to-go, the farthest first.
     * Every motion these make is certified by the space information's motion validator.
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

        /**
         * The world and the validity checker's safety margin (px), which yield() measures the pairs' clearances
         * from one another with; without them yield() does nothing.
         */
        void setWorld(std::shared_ptr<const CollisionWorld> world, double safetyMargin);

        /**
         * The most lattice poses a guide's path (PairGuide::descent) needs to cover one step of `stepSize` px on
         * the finest of `guides`' lattices (null guides are skipped), capped at 256.
         */
        static std::size_t oneStepLength(const std::vector<std::shared_ptr<const PairGuide>> &guides, double stepSize);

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

        /**
         * Pairs make way for one pair that then goes to its goal (see the class), from `current`; pairs within
         * `arrivedDistance` px of their goals only make way. Each search for a place off the route settles at
         * most `maxCells` lattice cells.
         * @return true if some pair reached its goal so; the states after `current`, no step longer than the
         *         step size, are then appended to `out` (new states the caller frees).
         */
        bool yield(const ompl::base::State *current, double arrivedDistance, std::size_t maxCells,
                   std::vector<ompl::base::State *> &out) const;

    private:
        /** Lattice poses of a route that yield() takes at most. */
        static constexpr std::size_t kRouteCapacity = 8192;

        /**
         * Pair k's farthest pose among chain[index, length) within one step of poses[k] that a valid motion from
         * `current` reaches (the others at `poses`). On success `next` holds the state, poses[k] the pose and
         * `index` points past it. @return false if none does.
         */
        bool stepAlong(const ompl::base::State *current, PairStateView::Poses &poses, std::size_t k,
                       const PairPose *chain, std::size_t length, std::size_t &index, ompl::base::State *next) const;
        /**
         * True if a pair at `pose` keeps clear of a pair that moves along `route` (consecutive poses, each
         * motion straight): certified as the lattice's edges are, by the clearances at the motions' ends.
         */
        bool offRoute(const std::vector<PairPose> &route, const PairPose &pose) const;
        /** The least clearance, px, of a pair at `pose` from the pairs other than k at `poses`. */
        double clearanceFromOthers(const PairStateView::Poses &poses, std::size_t k, const PairPose &pose) const;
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
        std::shared_ptr<const CollisionWorld> world_;
        double margin_{0.0};
    };
}  // namespace twinmcs
