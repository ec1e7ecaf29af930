// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/PairPose.h>
#include <twinmcs/planners/RectangleDetour.h>
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/validity/PairStateView.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace twinmcs
{
    /**
     * SDA, the shortest distance algorithm of A. Ali et al., "An algorithm for multi-robot collision-free
     * navigation based on shortest distance", Robotics and Autonomous Systems 75 (2016), one of the
     * competitors of B. Sahu, P. K. Das and M. R. Kabat, "Multi-robot cooperation and path planning using
     * modified cuckoo search", in the same step-wise framework (StepwisePlanner: step window, full steps,
     * separation projection, certified motion checks, waits and stall limit) as Twin-MCS and CS.
     *
     * Each step is a deterministic enumeration instead of a search. The pairs move in priority order (pair 0
     * first); for pair k every combination of `headings` directions of the stick centre's motion (evenly
     * spaced, the first one straight at the goal) and 2 `rotations` + 1 stick rotations (0, +-1, ..., +-rotations
     * times rotation_step) is proposed as a full step (PairEncoding::proposeMove). Candidates whose state is invalid
     * (pair k not clear one step later of the obstacles, the bounds, the pairs before k at their chosen poses
     * and the later ones where they are) are dropped; the rest are ranked by
     *
     *     remaining distance of the stick centre to its goal (RectangleDetour: obstacles as enclosing
     *     rectangles inflated by the pair's reach plus rectangle_margin; straight if visible, else around the
     *     shorter side of the first blocker) + heading_weight * reach * |heading - goal heading|
     *
     * (ties go to the earlier candidate); with the framework's goal_term = guide (the default) they are ranked
     * by the pair's cost-to-go instead (PairEncoding::guideCost), which knows the real obstacles and the
     * stick's heading; goal_term = straight is the reading above. Every pair's best move is tried jointly first; if that joint motion
     * is refused, the pairs from the lowest priority up try their next-best moves, a pair that finds none
     * waiting, until a joint motion is accepted or every pair waits. Among moving
     * obstacles the rectangles are those of the obstacles where they will be at the end of the step, and a
     * step without a move is a wait (StepwisePlanner). A pair within one
     * step of its goal goes straight to it. No randomness: the same problem gives
     * the same path. Robot-pair problems only (solve() aborts on other spaces).
     *
     * Parameters: those of StepwisePlanner (the optimiser's evaluation budget does not apply: the enumeration
     * has a fixed size), and headings, rotations, rotation_step (rad), rectangle_margin (px), heading_weight.
     * "fitness evaluations" counts the candidates whose validity was checked.
     */
    class ShortestDistancePlanner : public StepwisePlanner
    {
    public:
        /** @throws ompl::Exception if si is null. */
        explicit ShortestDistancePlanner(const ompl::base::SpaceInformationPtr &si);
        ~ShortestDistancePlanner() override;

        /** StepwisePlanner::clear(), and forgets the rectangles of the last solve()'s world. */
        void clear() override;

        /** Directions of the centre's motion, >= 4; default 72. @throws ompl::Exception naming headings and the value otherwise. */
        void setHeadingCount(unsigned int count);
        /** See setHeadingCount(). */
        unsigned int getHeadingCount() const { return headingCount_; }
        /** Stick rotations on each side, <= 20; default 2. @throws ompl::Exception naming rotations and the value otherwise. */
        void setRotationCount(unsigned int count);
        /** See setRotationCount(). */
        unsigned int getRotationCount() const { return rotationCount_; }
        /** The rotation increment, rad, in (0, pi/2]; default 5 degrees. @throws ompl::Exception naming rotation_step and the value otherwise. */
        void setRotationStep(double step);
        /** See setRotationStep(). */
        double getRotationStep() const { return rotationStep_; }
        /** Added to the pair's reach when the obstacles' rectangles are inflated, px, finite and >= 0; default 2. @throws ompl::Exception naming rectangle_margin and the value otherwise. */
        void setRectangleMargin(double margin);
        /** See setRectangleMargin(). */
        double getRectangleMargin() const { return rectangleMargin_; }
        /** Weight of the heading error (times the reach, px per rad), finite and >= 0; default 1. @throws ompl::Exception naming heading_weight and the value otherwise. */
        void setHeadingWeight(double weight);
        /** See setHeadingWeight(). */
        double getHeadingWeight() const { return headingWeight_; }

    protected:
        bool takeStep(const ompl::base::State *current, StepProblem &problem, ompl::base::State *next,
                      const ompl::base::PlannerTerminationCondition &ptc) override;
        bool requiresPairs() const override { return true; }

    private:
        /** One ranked candidate of a pair's enumeration. */
        struct Candidate
        {
            double score;
            std::size_t index;
            PairPose pose;
        };

        /**
         * Ranks pair k's candidates from `current` into ranked_[k]: those whose pair is clear one step later
         * (pairClear, with the other pairs at `poses`), best first.
         */
        void rankCandidates(std::size_t k, const ompl::base::State *current, const PairPose &from,
                            PairStateView::Poses &poses, ompl::base::State *scratch,
                            const ompl::base::PlannerTerminationCondition &ptc);
        /**
         * True if pair k at `pose` is clear by more than the safety margin of the bounds, the obstacles at time
         * t (s) and the other pairs at `others`.
         */
        bool pairClear(std::size_t k, const PairPose &pose, const PairStateView::Poses &others, double t) const;
        /** Writes `chosen` one step after `current` into `next`; true if something moves and the motion is valid. */
        bool jointMove(const ompl::base::State *current, const PairStateView::Poses &chosen, ompl::base::State *next) const;
        /** Remaining distance of a pose: detour of the centre plus the weighted heading error. */
        double score(std::size_t k, const PairPose &pose) const;
        void freeScratch();

        unsigned int headingCount_{72};
        unsigned int rotationCount_{2};
        double rotationStep_;
        double rectangleMargin_{2.0};
        double headingWeight_{1.0};

        std::optional<RectangleDetour> detour_;
        /** The world detour_ was built for (rebuilt when the problem's world changes). */
        const CollisionWorld *detourWorld_{nullptr};
        double reach_{0.0};
        /** The ranked candidates of each pair at the current step. */
        std::vector<std::vector<Candidate>> ranked_;
        ompl::base::State *scratch_{nullptr};
    };

    using ShortestDistancePlannerPtr = std::shared_ptr<ShortestDistancePlanner>;
}  // namespace twinmcs
