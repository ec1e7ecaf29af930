// SPDX-License-Identifier: BSD-3-Clause
// The time bisection behind the contact checks (private to src/validity).
#pragma once

#include "WorkBudget.h"

#include <optional>

namespace twinmcs::detail
{
    /** The bisection stops when the growth delta falls below this, px. */
    inline constexpr double kResolution = 1e-5;
    /** Added to every grown shape: FCL's boolean answer is not reliable at exact contact, px. */
    inline constexpr double kContactPadding = 1e-6;

    /** What the bisection found on an interval. */
    struct ContactFinding
    {
        /** How close it came. */
        enum class Kind
        {
            /** The exact shapes touch or overlap. */
            Overlap,
            /** The shapes grown by less than kResolution touch. */
            TooClose,
            /** The work budget was spent before the interval was certified or a contact found. */
            Unverified
        };

        /** Where, s: the first instant found, or where the budget ran out. */
        double time;
        /** What. */
        Kind kind;
    };

    /**
     * The first contact on [t0, t1] (s) of a moving set whose points move at most `rate` px/s, by bisection
     * in time order. touches(t, g) says whether the set at t, grown by g px, touches what it is checked
     * against; touches(t, 0) is the exact test. Each split of an interval takes one unit of `budget`; once it
     * is spent, the interval is an Unverified finding.
     */
    template <typename Touches>
    std::optional<ContactFinding> firstContact(double t0, double t1, double rate, const Touches &touches,
                                               WorkBudget &budget)
    {
        using Kind = ContactFinding::Kind;
        const double tm = t0 + 0.5 * (t1 - t0);
        const double delta = 0.5 * (t1 - t0) * rate;
        if (!touches(tm, delta + kContactPadding))
            return std::nullopt;
        if (delta < kResolution || !(t0 < tm && tm < t1))
            return ContactFinding{tm, touches(tm, 0.0) ? Kind::Overlap : Kind::TooClose};
        if (!budget.take())
            return ContactFinding{t0, Kind::Unverified};
        if (auto left = firstContact(t0, tm, rate, touches, budget))
            return left;
        if (touches(tm, 0.0))
            return ContactFinding{tm, Kind::Overlap};
        return firstContact(tm, t1, rate, touches, budget);
    }
}  // namespace twinmcs::detail
