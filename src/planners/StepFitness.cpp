// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/StepFitness.h>

#include <ompl/util/Exception.h>

#include <cmath>
#include <string>

namespace twinmcs
{
    namespace
    {
        void requireNonNegative(const char *name, double value)
        {
            if (!std::isfinite(value) || value < 0.0)
                throw ompl::Exception("StepFitness", std::string(name) + " must be finite and >= 0, got " +
                                                         std::to_string(value));
        }

        void requirePositive(const char *name, double value)
        {
            if (!std::isfinite(value) || value <= 0.0)
                throw ompl::Exception("StepFitness", std::string(name) + " must be finite and > 0, got " +
                                                         std::to_string(value));
        }
    }  // namespace

    void StepFitness::setGoalWeight(double weight)
    {
        requireNonNegative("goal_weight", weight);
        goalWeight_ = weight;
    }

    void StepFitness::setStickWeight(double weight)
    {
        requireNonNegative("stick_weight", weight);
        stickWeight_ = weight;
    }

    void StepFitness::setObstacleWeight(double weight)
    {
        requireNonNegative("obstacle_weight", weight);
        obstacleWeight_ = weight;
    }

    void StepFitness::setSmoothWeight(double weight)
    {
        requireNonNegative("smooth_weight", weight);
        smoothWeight_ = weight;
    }

    void StepFitness::setClearanceThreshold(double threshold)
    {
        requirePositive("clearance_threshold", threshold);
        clearanceThreshold_ = threshold;
    }

    void StepFitness::setCollisionPenalty(double penalty)
    {
        requirePositive("collision_penalty", penalty);
        collisionPenalty_ = penalty;
    }

    double StepFitness::obstacleTerm(const CollisionWorld &world, const PairPose *poses, std::size_t count,
                                     double t) const
    {
        double sum = 0.0;
        for (std::size_t k = 0; k < count; ++k)
        {
            world.forEachObstacleWithin(poses[k], t, clearanceThreshold_,
                                        [&](std::size_t, double clearance) { sum += clearanceTerm(clearance); });
            for (std::size_t m = k + 1; m < count; ++m)
                sum += clearanceTerm(world.pairClearance(poses[k], poses[m], clearanceThreshold_));
        }
        return sum;
    }
}  // namespace twinmcs
