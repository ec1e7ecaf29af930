// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/ObstacleMotion.h>

#include "Checks.h"

#include <algorithm>
#include <cmath>

namespace twinmcs
{
    ObstacleMotion ObstacleMotion::linear(const Vec2 &velocity)
    {
        requireFinite("velocity", velocity);
        ObstacleMotion motion;
        motion.type_ = Type::Linear;
        motion.velocity_ = velocity;
        return motion;
    }

    ObstacleMotion ObstacleMotion::waypoints(std::vector<Vec2> points, double speed, Cycle cycle)
    {
        if (points.size() < 2)
            throw ModelError("points", "needs at least 2 points, got " + std::to_string(points.size()));
        for (std::size_t k = 0; k < points.size(); ++k)
            requireFinite("points[" + std::to_string(k) + "]", points[k]);
        requirePositive("speed", speed);
        ObstacleMotion motion;
        motion.type_ = Type::Waypoints;
        motion.speed_ = speed;
        motion.cycle_ = cycle;
        if (cycle == Cycle::Loop)
            points.push_back(points.front());
        motion.cumulative_.push_back(0.0);
        for (std::size_t k = 1; k < points.size(); ++k)
            motion.cumulative_.push_back(motion.cumulative_.back() + (points[k] - points[k - 1]).norm());
        if (motion.cumulative_.back() <= 0.0)
            throw ModelError("points", "must not all be the same point");
        motion.points_ = std::move(points);
        return motion;
    }

    Vec2 ObstacleMotion::displacementAt(double t) const
    {
        t = std::max(t, 0.0);
        switch (type_)
        {
            case Type::Static:
                return Vec2::Zero();
            case Type::Linear:
                return velocity_ * t;
            case Type::Waypoints:
                break;
        }
        const double total = cumulative_.back();
        double s = speed_ * t;
        switch (cycle_)
        {
            case Cycle::Loop:
                s = std::fmod(s, total);
                break;
            case Cycle::PingPong:
                s = std::fmod(s, 2.0 * total);
                if (s > total)
                    s = 2.0 * total - s;
                break;
            case Cycle::Stop:
                s = std::min(s, total);
                break;
        }
        const auto upper = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
        const std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - cumulative_.begin(), 1),
                                                    cumulative_.size() - 1);
        const double length = cumulative_[k] - cumulative_[k - 1];
        const double u = length > 0.0 ? (s - cumulative_[k - 1]) / length : 0.0;
        return points_[k - 1] + u * (points_[k] - points_[k - 1]) - points_.front();
    }

    double ObstacleMotion::maxSpeed() const
    {
        switch (type_)
        {
            case Type::Static:
                return 0.0;
            case Type::Linear:
                return velocity_.norm();
            case Type::Waypoints:
                return speed_;
        }
        return 0.0;
    }
}  // namespace twinmcs
