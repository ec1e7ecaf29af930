// SPDX-License-Identifier: BSD-3-Clause
// Contacts of the plan's pairs with the world bounds, the obstacles and each other (private to src/validity).
#pragma once

#include "FirstContact.h"
#include "ObstaclePiece.h"
#include "PairSolid.h"
#include "ReportedContacts.h"
#include "Track.h"
#include "ViolationList.h"
#include "WorkBudget.h"

#include <twinmcs/model/Scenario.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace twinmcs::detail
{
    /**
     * The contact check of PlanValidator: the tracks are simulated together on the union of their waypoint
     * times, and on each interval of it every track is tested (firstContact()) against the world bounds, each
     * obstacle and each later track. Reports the first contact of each track with each of them.
     */
    class ContactCheck
    {
    public:
        /**
         * The check of `tracks` among the obstacles of `scenario`, whose `pieces` are given (ObstaclePiece::of());
         * all are kept by reference, as are `found` (where violations go) and `budget`.
         */
        ContactCheck(const Scenario &scenario, const std::vector<ObstaclePiece> &pieces,
                     const std::vector<Track> &tracks, ViolationList &found, WorkBudget &budget);

        /** Runs the check; stops, after reporting it, once the budget is spent. */
        void run();

    private:
        // Each check of track p on [t0, t1]: false, after reporting it, once the budget is spent.
        bool checkBounds(std::size_t p, double t0, double t1);
        bool checkObstacles(std::size_t p, double t0, double t1);
        bool checkLaterTracks(std::size_t p, double t0, double t1);

        // The union of the tracks' waypoint times, s (at least two entries).
        std::vector<double> timeGrid() const;
        // Track p at time t (s), grown by `grow` px.
        PairSolid solidAt(std::size_t p, double t, double grow) const;
        // "<track p> overlaps <other> at t=..." or "... comes within 1e-5 px of <other> ...".
        std::string contactText(std::size_t p, const std::string &other, const ContactFinding &finding) const;

        const Scenario &scenario_;
        const std::vector<ObstaclePiece> &pieces_;
        const std::vector<Track> &tracks_;
        ViolationList &found_;
        WorkBudget &budget_;
        double radius_;
        double width_;
        ReportedContacts reported_;
        // On the current interval: each track's sweep rate (px/s) and first contact with each obstacle.
        std::vector<double> rate_;
        std::vector<std::optional<ContactFinding>> firstWithObstacle_;
    };
}  // namespace twinmcs::detail
