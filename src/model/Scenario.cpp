// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/Scenario.h>

#include "Checks.h"

#include <cmath>
#include <set>
#include <utility>

namespace twinmcs
{
    bool isValidName(const std::string &name)
    {
        if (name.empty())
            return false;
        for (char c : name)
        {
            const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                            c == '.' || c == '-';
            if (!ok)
                return false;
        }
        return true;
    }

    namespace
    {
        void requireStickLength(const std::string &field, const PairPlacement &placement, const StickSpec &stick)
        {
            const double d = (placement.j - placement.i).norm();
            if (std::abs(d - stick.length()) > stick.tolerance())
                throw ModelError(field, "robot centres are " + formatNumber(d) + " apart, but the stick length is " +
                                            formatNumber(stick.length()) + " within " +
                                            formatNumber(stick.tolerance()));
        }
    }  // namespace

    Scenario::Scenario(std::string name, const WorldBounds &bounds, const RobotSpec &robot, const StickSpec &stick,
                       double goalTolerance, std::vector<Obstacle> obstacles, std::vector<PairSpec> pairs)
      : name_(std::move(name))
      , bounds_(bounds)
      , robot_(robot)
      , stick_(stick)
      , goalTolerance_(goalTolerance)
      , obstacles_(std::move(obstacles))
      , pairs_(std::move(pairs))
    {
        if (!isValidName(name_))
            throw ModelError("name", "must match [A-Za-z0-9_.-]+, got '" + name_ + "'");
        requirePositive("goal_tolerance", goalTolerance);
        if (pairs_.empty())
            throw ModelError("pairs", "must list at least one pair");
        std::set<std::string> names;
        for (std::size_t k = 0; k < pairs_.size(); ++k)
        {
            const std::string prefix = "pairs[" + std::to_string(k) + "]";
            if (!names.insert(pairs_[k].name()).second)
                throw ModelError(prefix + ".name", "duplicate pair name '" + pairs_[k].name() + "'");
            requireStickLength(prefix + ".start", pairs_[k].start(), stick_);
            requireStickLength(prefix + ".goal", pairs_[k].goal(), stick_);
        }
    }

    bool Scenario::hasMovingObstacles() const
    {
        for (const auto &o : obstacles_)
            if (!o.motion().isStatic())
                return true;
        return false;
    }
}  // namespace twinmcs
