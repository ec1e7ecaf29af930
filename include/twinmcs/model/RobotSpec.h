// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace twinmcs
{
    /** The disc robots, all alike: their radius (px) and the speed limit of their centres (px/s). */
    class RobotSpec
    {
    public:
        /** The speed limit of a scenario that gives none (the paper's value), px/s. */
        static constexpr double kDefaultMaxSpeed = 20.0;

        /** @throws ModelError unless radius and maxSpeed are finite and positive. */
        RobotSpec(double radius, double maxSpeed = kDefaultMaxSpeed);

        /** Disc radius, px. */
        double radius() const { return radius_; }
        /** Speed limit of each robot centre, px/s. */
        double maxSpeed() const { return maxSpeed_; }

    private:
        double radius_;
        double maxSpeed_;
    };
}  // namespace twinmcs
