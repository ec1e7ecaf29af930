// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/validity/PairStateView.h>

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    /**
     * ST-RRT* (Grothe, Hartmann, Orthey & Toussaint, "ST-RRT*: Asymptotically-Optimal Bidirectional Motion
     * Planning through Space-Time", ICRA 2022) on a SpaceTimePairStateSpace: minimum arrival time among moving
     * obstacles. Written for twinmcs (OMPL 1.5.2 has no ST-RRT*); the structure follows the paper:
     *
     * - a start tree grown forward in time and a goal tree grown backward in time from goal states sampled at
     *   times within the current time bound; every edge is a directed, certified motion (forward in time, within
     *   the speed limit);
     * - conditional sampling: a configuration, then a time between the earliest the start can reach it and the
     *   latest from which the goal can still be reached within the bound (the best arrival time once there is
     *   a solution), both at max speed;
     * - progressive time bound: it starts at initial_time_bound_factor times the least possible arrival time and
     *   grows by time_bound_factor_increase after every batch of batch_size samples without a solution (up to the
     *   horizon);
     * - rewiring of the goal tree (RRT*-style, k-nearest or radius): a goal-tree node takes the neighbour whose
     *   goal is reached earliest as its parent, and neighbours are re-parented through a new node when that
     *   makes them arrive earlier;
     * - after every better solution, both trees are pruned of the nodes that cannot lead to an earlier arrival,
     *   and only solutions earlier than optimum_approx_factor times the best count as better.
     *
     * Nearest neighbours use the space's (symmetric) distance in a GNAT; among the nearest few, the nearest that
     * the directed motion can join (time order, speed) is taken.
     */
    class STRRTstar : public ompl::base::Planner
    {
    public:
        /** Any space; solve() aborts (with an error message) unless it is a SpaceTimePairStateSpace. */
        explicit STRRTstar(const ompl::base::SpaceInformationPtr &si);
        ~STRRTstar() override;

        /** Longest motion added to a tree, in the space's distance (px); 0 chooses one in setup(). */
        void setRange(double range);
        /** See setRange(). */
        double getRange() const { return range_; }
        /** Later solutions must arrive before this factor times the best so far; in (0, 1]. */
        void setOptimumApproxFactor(double factor);
        /** See setOptimumApproxFactor(). */
        double getOptimumApproxFactor() const { return optimumApproxFactor_; }
        /** Samples (tree nodes) per batch before the time bound grows; > 0. */
        void setBatchSize(unsigned int size);
        /** See setBatchSize(). */
        unsigned int getBatchSize() const { return batchSize_; }
        /** The factor by which the time bound grows after a batch; > 1. */
        void setTimeBoundFactorIncrease(double factor);
        /** See setTimeBoundFactorIncrease(). */
        double getTimeBoundFactorIncrease() const { return timeBoundFactorIncrease_; }
        /** The first time bound as a multiple of the least possible arrival time; >= 1. */
        void setInitialTimeBoundFactor(double factor);
        /** See setInitialTimeBoundFactor(). */
        double getInitialTimeBoundFactor() const { return initialTimeBoundFactor_; }
        /** One goal state is sampled per this many goal-tree nodes; >= 1. */
        void setGoalStateSampleRatio(double ratio);
        /** See setGoalStateSampleRatio(). */
        double getGoalStateSampleRatio() const { return goalStateSampleRatio_; }
        /** "knearest" (default), "radius" or "off": how goal-tree neighbours are rewired. */
        void setRewiring(const std::string &rewiring);
        /** See setRewiring(). */
        std::string getRewiring() const;
        /** Scales the rewiring neighbourhood (k or radius); >= 1. */
        void setRewireFactor(double factor);
        /** See setRewireFactor(). */
        double getRewireFactor() const { return rewireFactor_; }

        /** Checks the space (a SpaceTimePairStateSpace; otherwise the planner stays not set up) and reads its
         *  speed limit and horizon. */
        void setup() override;
        /**
         * Grows both trees until the condition fires; EXACT_SOLUTION with the earliest arrival found, TIMEOUT
         * without a solution, INVALID_START without a start, UNRECOGNIZED_GOAL_TYPE unless the goal is a
         * SpaceTimeGoalRegion, ABORT on a space that is not space-time.
         */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** Frees both trees and the sampler, and forgets the best arrival time. */
        void clear() override;
        /** Both trees: start-tree edges parent to child, goal-tree edges child to parent (in time order). */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** The best arrival time found (s), +infinity before a solution. */
        double bestArrival() const { return bestArrival_; }

    private:
        enum class Rewiring
        {
            Off,
            Radius,
            KNearest
        };
        struct Motion;
        using Tree = std::shared_ptr<ompl::NearestNeighbors<Motion *>>;

        double timeOf(const ompl::base::State *state) const;
        /** Lower bound on the time from configuration a to configuration b at max speed, s. */
        double travelTime(const ompl::base::State *a, const ompl::base::State *b) const;
        /** True if the directed motion from `from` to `to` could respect time order and the speed limit. */
        bool reachable(const ompl::base::State *from, const ompl::base::State *to) const;
        bool sampleConditional(ompl::base::State *state);
        Motion *sampleGoalRoot(const ompl::base::PlannerTerminationCondition &ptc, unsigned int tries);
        /** The nearest node of `tree` that can join `target` (towards it for the start tree, from it for the goal). */
        Motion *nearestJoinable(const Tree &tree, bool startTree, const ompl::base::State *target) const;
        /** Grows `tree` one step towards `target`; the node added, or nullptr. reached: the step ends at target. */
        Motion *extend(const Tree &tree, bool startTree, const ompl::base::State *target, bool &reached, Motion *&from);
        void rewireGoalTree(Motion *added);
        void setRoot(Motion *motion, Motion *root);
        void updateBest();
        void prune();
        void freeMemory();

        double range_{0.0};
        double optimumApproxFactor_{1.0};
        unsigned int batchSize_{512};
        double timeBoundFactorIncrease_{2.0};
        double initialTimeBoundFactor_{2.0};
        double goalStateSampleRatio_{4.0};
        Rewiring rewiring_{Rewiring::KNearest};
        double rewireFactor_{1.1};

        std::unique_ptr<PairStateView> view_;
        double maxSpeed_{0.0};
        double horizon_{0.0};
        ompl::base::StateSamplerPtr sampler_;
        ompl::RNG rng_;
        Tree startTree_;
        Tree goalTree_;
        Motion *start_{nullptr};
        const ompl::base::State *goalConfiguration_{nullptr};
        ompl::base::State *goalTemplate_{nullptr};
        std::vector<std::pair<Motion *, Motion *>> connections_;
        double minimumTime_{0.0};
        double timeBound_{0.0};
        double bestArrival_{std::numeric_limits<double>::infinity()};
        unsigned long iterations_{0};
        unsigned int goalRoots_{0};
    };
}  // namespace twinmcs
