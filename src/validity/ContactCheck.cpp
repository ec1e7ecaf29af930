// SPDX-License-Identifier: BSD-3-Clause
#include "ContactCheck.h"

#include "PlanarFcl.h"
#include "SegmentRates.h"
#include "TimedCentres.h"

#include <algorithm>
#include <string>
#include <utility>

namespace twinmcs::detail
{
    namespace
    {
        using Target = ReportedContacts::Target;
        using Kind = ContactFinding::Kind;

        std::string obstacleName(std::size_t o)
        {
            return "obstacles[" + std::to_string(o) + "]";
        }
    }  // namespace

    ContactCheck::ContactCheck(const Scenario &scenario, const std::vector<ObstaclePiece> &pieces,
                               const std::vector<Track> &tracks, ViolationList &found, WorkBudget &budget)
      : scenario_(scenario)
      , pieces_(pieces)
      , tracks_(tracks)
      , found_(found)
      , budget_(budget)
      , radius_(scenario.robot().radius())
      , width_(scenario.stick().width())
      , reported_(tracks.size(), scenario.obstacles().size())
      , rate_(tracks.size())
      , firstWithObstacle_(scenario.obstacles().size())
    {
    }

    void ContactCheck::run()
    {
        const std::vector<double> grid = timeGrid();
        for (std::size_t g = 0; g + 1 < grid.size(); ++g)
        {
            const double t0 = grid[g], t1 = grid[g + 1], mid = t0 + 0.5 * (t1 - t0);
            for (std::size_t p = 0; p < tracks_.size(); ++p)
            {
                const PairTrajectory &trajectory = tracks_[p].trajectory;
                rate_[p] = SegmentRates::ofSegment(trajectory, segmentAt(trajectory, mid)).sweepRate(radius_, width_);
            }
            for (std::size_t p = 0; p < tracks_.size(); ++p)
                if (!checkBounds(p, t0, t1) || !checkObstacles(p, t0, t1) || !checkLaterTracks(p, t0, t1))
                    return;
        }
    }

    bool ContactCheck::checkBounds(std::size_t p, double t0, double t1)
    {
        if (reported_.contains(p, Target::bounds()))
            return true;
        const auto outside = [&](double t, double grow) {
            return !solidAt(p, t, grow).bounds().strictlyInside(scenario_.bounds());
        };
        const auto finding = firstContact(t0, t1, rate_[p], outside, budget_);
        if (!finding)
            return true;
        const std::string &name = tracks_[p].name;
        if (finding->kind == Kind::Unverified)
        {
            found_.add(finding->time, name, budget_.spentText(name, "against the world bounds", finding->time));
            return false;
        }
        found_.add(finding->time, name,
                   finding->kind == Kind::Overlap
                       ? name + " is not strictly inside the world bounds at t=" + messageNumber(finding->time)
                       : contactText(p, "the world bounds", *finding));
        reported_.insert(p, Target::bounds());
        return true;
    }

    bool ContactCheck::checkObstacles(std::size_t p, double t0, double t1)
    {
        std::fill(firstWithObstacle_.begin(), firstWithObstacle_.end(), std::nullopt);
        std::optional<std::pair<std::size_t, double>> unverified;  // obstacle, time
        for (const ObstaclePiece &piece : pieces_)
        {
            if (reported_.contains(p, Target::obstacle(piece.obstacle)))
                continue;
            const ObstacleMotion &motion = scenario_.obstacles()[piece.obstacle].motion();
            const auto touches = [&](double t, double grow) {
                const Vec2 shift = motion.displacementAt(t);
                const PairSolid solid = solidAt(p, t, grow);
                return solid.bounds().meets(piece.bounds.shifted(shift)) &&
                       solid.collides(*piece.geometry, planarTransform(piece.position + shift, piece.angle));
            };
            const auto finding = firstContact(t0, t1, rate_[p] + motion.maxSpeed(), touches, budget_);
            if (finding && finding->kind == Kind::Unverified)
            {
                unverified.emplace(piece.obstacle, finding->time);
                break;
            }
            auto &first = firstWithObstacle_[piece.obstacle];
            if (finding && (!first || finding->time < first->time))
                first = finding;
        }
        const std::string &name = tracks_[p].name;
        for (std::size_t o = 0; o < firstWithObstacle_.size(); ++o)
            if (const auto &first = firstWithObstacle_[o])
            {
                found_.add(first->time, name, contactText(p, obstacleName(o), *first));
                reported_.insert(p, Target::obstacle(o));
            }
        if (!unverified)
            return true;
        const auto [obstacle, time] = *unverified;
        found_.add(time, name, budget_.spentText(name, "against " + obstacleName(obstacle), time));
        return false;
    }

    bool ContactCheck::checkLaterTracks(std::size_t p, double t0, double t1)
    {
        const std::string &name = tracks_[p].name;
        for (std::size_t q = p + 1; q < tracks_.size(); ++q)
        {
            if (reported_.contains(p, Target::track(q)))
                continue;
            const auto touches = [&](double t, double grow) { return solidAt(p, t, grow).collides(solidAt(q, t, 0.0)); };
            const auto finding = firstContact(t0, t1, rate_[p] + rate_[q], touches, budget_);
            if (!finding)
                continue;
            if (finding->kind == Kind::Unverified)
            {
                found_.add(finding->time, name, budget_.spentText(name, "against " + tracks_[q].name, finding->time));
                return false;
            }
            found_.add(finding->time, name, contactText(p, tracks_[q].name, *finding));
            reported_.insert(p, Target::track(q));
        }
        return true;
    }

    std::vector<double> ContactCheck::timeGrid() const
    {
        std::vector<double> grid;
        for (const Track &track : tracks_)
            for (const Waypoint &w : track.trajectory.waypoints())
                grid.push_back(TimedCentres::of(w).time);
        std::sort(grid.begin(), grid.end());
        grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
        if (grid.size() == 1)
            grid.push_back(grid.front());
        return grid;
    }

    PairSolid ContactCheck::solidAt(std::size_t p, double t, double grow) const
    {
        return PairSolid(tracks_[p].trajectory.poseAt(t), radius_, width_, grow);
    }

    std::string ContactCheck::contactText(std::size_t p, const std::string &other, const ContactFinding &finding) const
    {
        const std::string &name = tracks_[p].name;
        if (finding.kind == Kind::Overlap)
            return name + " overlaps " + other + " at t=" + messageNumber(finding.time);
        return name + " comes within 1e-5 px of " + other + " at t=" + messageNumber(finding.time) +
               " (clearance below 1e-5 px)";
    }
}  // namespace twinmcs::detail
