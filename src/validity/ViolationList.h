// SPDX-License-Identifier: BSD-3-Clause
// The violations one PlanValidator::validate() call finds, and the pieces of their messages (private to
// src/validity).
#pragma once

#include <twinmcs/model/Vec2.h>
#include <twinmcs/validity/PlanValidator.h>

#include <string>
#include <vector>

namespace twinmcs::detail
{
    /** The violations found so far, in the order the checks found them. */
    class ViolationList
    {
    public:
        /** Adds the violation `what` of `pair` (empty for the plan as a whole) at `time`, s. */
        void add(double time, const std::string &pair, std::string what);

        /** The violations sorted by time; those of the same time stay in the order they were added. */
        std::vector<Violation> sortedByTime() const;

    private:
        std::vector<Violation> found_;
    };

    /** `value` for a message, with up to `digits` significant digits. */
    std::string messageNumber(double value, int digits = 9);

    /** `p` (px) for a message: "[x, y]". */
    std::string messagePoint(const Vec2 &p);

    /** `text` in double quotes. */
    std::string quoted(const std::string &text);
}  // namespace twinmcs::detail
