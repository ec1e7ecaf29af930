// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Obstacle.h>
#include <twinmcs/model/PairSpec.h>
#include <twinmcs/model/RobotSpec.h>
#include <twinmcs/model/StickSpec.h>
#include <twinmcs/model/WorldBounds.h>

#include <string>
#include <vector>

namespace twinmcs
{
    /** Everything a scenario file says (FORMATS.md section 1), validated as a whole. */
    class Scenario
    {
    public:
        /**
         * @throws ModelError ("name") if name is outside [A-Za-z0-9_.-]+, ("goal_tolerance") unless positive,
         *         ("pairs") if empty, ("pairs[k].name") on a duplicate name, ("pairs[k].start" /
         *         "pairs[k].goal") if the two centres are not stick.length() apart within stick.tolerance().
         */
        Scenario(std::string name, const WorldBounds &bounds, const RobotSpec &robot, const StickSpec &stick,
                 double goalTolerance, std::vector<Obstacle> obstacles, std::vector<PairSpec> pairs);

        /** The scenario's name. */
        const std::string &name() const { return name_; }
        /** The world's bounds. */
        const WorldBounds &bounds() const { return bounds_; }
        /** The robots (every robot alike). */
        const RobotSpec &robot() const { return robot_; }
        /** The stick (every pair's alike). */
        const StickSpec &stick() const { return stick_; }
        /** A pair has arrived when both robots are within this distance of their goals, px. */
        double goalTolerance() const { return goalTolerance_; }
        /** The obstacles at t = 0, with their motions. */
        const std::vector<Obstacle> &obstacles() const { return obstacles_; }
        /** The robot pairs, one or more, in file order. */
        const std::vector<PairSpec> &pairs() const { return pairs_; }
        /** True when at least one obstacle moves. */
        bool hasMovingObstacles() const;

    private:
        std::string name_;
        WorldBounds bounds_;
        RobotSpec robot_;
        StickSpec stick_;
        double goalTolerance_;
        std::vector<Obstacle> obstacles_;
        std::vector<PairSpec> pairs_;
    };

    /** True if name is non-empty and made only of [A-Za-z0-9_.-]. */
    bool isValidName(const std::string &name);
}  // namespace twinmcs
