// SPDX-License-Identifier: BSD-3-Clause
// The work bound of one PlanValidator::validate() call (private to src/validity).
#pragma once

#include "ViolationList.h"

#include <cstddef>
#include <string>

namespace twinmcs::detail
{
    /** The interval splits left to one validate() call (PlanValidator's class comment). */
    class WorkBudget
    {
    public:
        /** A budget of `splits` interval splits. */
        explicit WorkBudget(std::size_t splits) : size_(splits), left_(splits)
        {
        }

        /** The splits the budget started with. */
        std::size_t size() const
        {
            return size_;
        }

        /** Takes one split; false (and nothing taken) once the budget is spent. */
        bool take()
        {
            if (left_ == 0)
            {
                exhausted_ = true;
                return false;
            }
            --left_;
            return true;
        }

        /** True once a split was refused. */
        bool exhausted() const
        {
            return exhausted_;
        }

        /** The message of a check of `pair` `what` (e.g. "for its speed") that the budget stopped at `time`, s. */
        std::string spentText(const std::string &pair, const std::string &what, double time) const
        {
            return "checking " + pair + " " + what + " was stopped at t=" + messageNumber(time) +
                   ": the work budget of " + std::to_string(size_) +
                   " interval splits is spent (the plan stays very close to something for long stretches), so "
                   "the rest of the plan is not certified";
        }

    private:
        std::size_t size_;
        std::size_t left_;
        bool exhausted_{false};
    };
}  // namespace twinmcs::detail
