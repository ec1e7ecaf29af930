// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/state_spaces/SpaceTimeGoalRegion.h>
#include <twinmcs/state_spaces/SpaceTimePairStateSpace.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace twinmcs
{
    namespace
    {
        const SpaceTimePairStateSpace *spaceTimeOf(const ompl::base::SpaceInformationPtr &si)
        {
            const auto *space = dynamic_cast<const SpaceTimePairStateSpace *>(si->getStateSpace().get());
            if (space == nullptr)
                throw ompl::Exception("SpaceTimeGoalRegion", "needs a SpaceTimePairStateSpace, got " +
                                                                 si->getStateSpace()->getName());
            return space;
        }
    }  // namespace

    SpaceTimeGoalRegion::SpaceTimeGoalRegion(const ompl::base::SpaceInformationPtr &si, const ompl::base::State *goal,
                                             double threshold)
      : ompl::base::GoalSampleableRegion(si), space_(spaceTimeOf(si)), goal_(space_->pairSpace())
    {
        if (!std::isfinite(threshold) || threshold < 0.0)
            throw ompl::Exception("SpaceTimeGoalRegion", "threshold must be finite and >= 0, got " + std::to_string(threshold));
        setThreshold(threshold);
        space_->pairSpace()->copyState(goal_.get(), goal);
    }

    double SpaceTimeGoalRegion::distanceGoal(const ompl::base::State *state) const
    {
        const double d = space_->pairSpace()->distance(SpaceTimePairStateSpace::pairState(state), goal_.get());
        const double wait = earliestTime_ - SpaceTimePairStateSpace::time(state);
        if (wait > 0.0)
            return std::nextafter(d + getThreshold() + space_->maxSpeed() * wait, std::numeric_limits<double>::infinity());
        return d;
    }

    void SpaceTimeGoalRegion::setEarliestTime(double t)
    {
        if (!std::isfinite(t) || t < 0.0)
            throw ompl::Exception("SpaceTimeGoalRegion", "earliest time must be finite and >= 0, got " + std::to_string(t));
        earliestTime_ = t;
    }

    void SpaceTimeGoalRegion::sampleGoal(ompl::base::State *state) const
    {
        space_->pairSpace()->copyState(SpaceTimePairStateSpace::pairState(state), goal_.get());
        const double earliest =
            std::min(std::max(space_->earliestArrival(goal_.get()), earliestTime_), space_->horizon());
        SpaceTimePairStateSpace::setTime(state, rng_.uniformReal(earliest, space_->horizon()));
    }
}  // namespace twinmcs
