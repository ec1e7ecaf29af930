// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/collision/CollisionWorld.h>
#include <twinmcs/model/PairPose.h>
#include <twinmcs/model/Vec2.h>

#include <cmath>
#include <cstddef>

namespace twinmcs
{
    /**
     * The fitness every step-wise planner minimises, whatever its per-step optimiser (CS, MCS, ...):
     *
     *     fitness = w_g f_goal + w1 f1 + w2 f2 (+ collisionPenalty for an invalid candidate)
     *
     * read from B. Sahu, P. K. Das and M. R. Kabat, "Multi-robot cooperation and path planning using modified
     * cuckoo search", Eq. 12-14, with the goal term of the Konar group's step-wise formulation (Chakraborty,
     * Konar et al., "Cooperative multi-robot path planning using differential evolution", 2009), as
     * docs/algorithms.md explains:
     * - f_goal = sum over robots r of (|C_r - C_r'| + |C_r' - G_r|), divided by (sum over robots of
     *   |C_r - G_r| + 2 s_max per pair): dimensionless, about 1;
     * - f1 = sum over pairs of | |C_i' - C_j'| - l | / l, the stick-length term (Eq. 13), on the optimiser's
     *   proposal before it is projected onto the stick tolerance;
     * - f2 = sum over obstacles and over the other pairs of max(0, D_th - D) / D_th, D the exact clearance
     *   of the pair (discs and stick) from that obstacle or pair (Eq. 14 with the threshold D_th).
     * The literal Eq. 12 (no goal term) is goalWeight = 0.
     *
     * A value class: the setters validate, the evaluation functions are const and allocation-free.
     */
    class StepFitness
    {
    public:
        /** w_g = 1, w1 = w2 = 0.5, D_th = 10 px, collision penalty 1e6, no smoothness term (w_s = 0). */
        StepFitness() = default;

        /** w_g, >= 0 and finite. @throws ompl::Exception naming goal_weight and the value otherwise. */
        void setGoalWeight(double weight);
        /** See setGoalWeight(). */
        double getGoalWeight() const { return goalWeight_; }
        /** w1, >= 0 and finite. @throws ompl::Exception naming stick_weight and the value otherwise. */
        void setStickWeight(double weight);
        /** See setStickWeight(). */
        double getStickWeight() const { return stickWeight_; }
        /** w2, >= 0 and finite. @throws ompl::Exception naming obstacle_weight and the value otherwise. */
        void setObstacleWeight(double weight);
        /** See setObstacleWeight(). */
        double getObstacleWeight() const { return obstacleWeight_; }
        /** D_th, px, > 0 and finite. @throws ompl::Exception naming clearance_threshold and the value otherwise. */
        void setClearanceThreshold(double threshold);
        /** See setClearanceThreshold(). */
        double getClearanceThreshold() const { return clearanceThreshold_; }
        /**
         * w_s, >= 0 and finite: the weight of the smoothness term, which is not the paper's (docs/algorithms.md,
         * "Smooth steps"). @throws ompl::Exception naming smooth_weight and the value otherwise.
         */
        void setSmoothWeight(double weight);
        /** See setSmoothWeight(). */
        double getSmoothWeight() const { return smoothWeight_; }
        /**
         * The penalty added to an invalid (colliding) candidate, > 0 and finite; candidates at or above it are
         * never chosen. @throws ompl::Exception naming collision_penalty and the value otherwise.
         */
        void setCollisionPenalty(double penalty);
        /** See setCollisionPenalty(). */
        double getCollisionPenalty() const { return collisionPenalty_; }

        /**
         * One robot's part of the goal term's numerator: |C - C'| + |C' - G| (px).
         */
        static double goalPart(const Vec2 &current, const Vec2 &candidate, const Vec2 &goal)
        {
            return (candidate - current).norm() + (goal - candidate).norm();
        }

        /**
         * One pair's smoothness part of the goal term's numerator, px: w_s s (|angle between the previous step's
         * centre move and this one's| + |heading change|), the angles in rad, s the step size in px; the
         * direction change counts only when both moves are longer than 1e-6 px. A turn of 1 rad then costs what
         * w_s steps of extra travel would, wherever the pair is, so that straight continuation wins the ties of
         * the goal term (which only grows with the square of a small deviation).
         */
        double smoothPart(const Vec2 &previousMove, const Vec2 &move, double headingChange, double step) const
        {
            if (!(smoothWeight_ > 0.0))
                return 0.0;
            constexpr double kStill = 1e-6;
            double change = headingChange < 0.0 ? -headingChange : headingChange;
            if (previousMove.norm() > kStill && move.norm() > kStill)
            {
                const double cross = previousMove.x() * move.y() - previousMove.y() * move.x();
                change += std::atan2(cross < 0.0 ? -cross : cross, previousMove.dot(move));
            }
            return smoothWeight_ * step * change;
        }

        /** One pair's stick-length term | |C_i' - C_j'| - l | / l for a proposed separation (px); l > 0. */
        static double stickTerm(double separation, double length)
        {
            return (separation > length ? separation - length : length - separation) / length;
        }

        /** One obstacle's (or pair's) share of f2: max(0, D_th - D) / D_th, D the clearance in px. */
        double clearanceTerm(double clearance) const
        {
            return clearance >= clearanceThreshold_ ? 0.0 : (clearanceThreshold_ - clearance) / clearanceThreshold_;
        }

        /**
         * f2 of a joint candidate: the clearance terms of every pair against every obstacle of `world` (at
         * time t, s) and of every two pairs. @param world the obstacles; @param poses the candidate poses;
         * @param count how many poses; @param t the time, s.
         */
        double obstacleTerm(const CollisionWorld &world, const PairPose *poses, std::size_t count, double t = 0.0) const;

        /** w_g f_goal + w1 f1 + w2 f2 (+ the penalty if not valid). */
        double combine(double goalTerm, double stickTerm, double obstacleTerm, bool valid) const
        {
            const double f = goalWeight_ * goalTerm + stickWeight_ * stickTerm + obstacleWeight_ * obstacleTerm;
            return valid ? f : f + collisionPenalty_;
        }

        /** True if a fitness value carries the collision penalty (the candidate is infeasible). */
        bool isPenalized(double fitness) const { return !(fitness < collisionPenalty_); }

    private:
        double goalWeight_{1.0};
        double stickWeight_{0.5};
        double obstacleWeight_{0.5};
        double clearanceThreshold_{10.0};
        double collisionPenalty_{1e6};
        double smoothWeight_{0.0};
    };
}  // namespace twinmcs
