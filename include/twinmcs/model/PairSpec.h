// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Vec2.h>

#include <string>

namespace twinmcs
{
    /** The two robot centres of a pair at one instant, px: i and j (the stick heading points from i to j). */
    struct PairPlacement
    {
        /** The centre of robot i. */
        Vec2 i;
        /** The centre of robot j. */
        Vec2 j;
    };

    /** A robot pair of a scenario: its name, start and goal placements. */
    class PairSpec
    {
    public:
        /** @throws ModelError ("name") unless name matches [A-Za-z0-9_.-]+, or ("start", "goal") if not finite. */
        PairSpec(std::string name, const PairPlacement &start, const PairPlacement &goal);

        /** The pair's name, unique within its scenario. */
        const std::string &name() const { return name_; }
        /** Where the robots start. */
        const PairPlacement &start() const { return start_; }
        /** Where the robots are to arrive. */
        const PairPlacement &goal() const { return goal_; }

    private:
        std::string name_;
        PairPlacement start_;
        PairPlacement goal_;
    };
}  // namespace twinmcs
