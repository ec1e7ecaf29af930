// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/state_spaces/MultiPairStateSpace.h>
#include <twinmcs/state_spaces/SpaceTimePairStateSpace.h>
#include <twinmcs/state_spaces/StickPairStateSpace.h>
#include <twinmcs/validity/PairStateView.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>

#include <ompl/util/Exception.h>

namespace twinmcs
{
    namespace
    {
        PairPose poseOf(const StickPairStateSpace::StateType *s)
        {
            return {s->center(), s->heading(), s->separation()};
        }

        void setPose(const PairPose &pose, StickPairStateSpace::StateType *s)
        {
            s->setCenter(pose.center.x(), pose.center.y());
            // SO(2) holds headings in [-pi, pi]; a pose may carry any angle (remainder leaves those inside as they are).
            s->setHeading(std::remainder(pose.heading, 2.0 * boost::math::constants::pi<double>()));
            s->setSeparation(pose.separation);
        }
    }  // namespace

    PairStateView::PairStateView(const ompl::base::StateSpacePtr &timedOrNot)
    {
        const auto *spaceTime = dynamic_cast<const SpaceTimePairStateSpace *>(timedOrNot.get());
        timed_ = spaceTime != nullptr;
        const ompl::base::StateSpacePtr &space = timed_ ? spaceTime->pairSpace() : timedOrNot;
        if (const auto *one = dynamic_cast<const StickPairStateSpace *>(space.get()))
        {
            pairCount_ = 1;
            maxSeparation_ = one->length() + one->tolerance();
        }
        else if (const auto *many = dynamic_cast<const MultiPairStateSpace *>(space.get()))
        {
            multi_ = true;
            pairCount_ = many->pairCount();
            maxSeparation_ = many->pairSpace(0)->length() + many->pairSpace(0)->tolerance();
        }
        else
            throw ompl::Exception("PairStateView", "needs a StickPairStateSpace or a MultiPairStateSpace, got " +
                                                       (space ? space->getName() : std::string("null")));
        if (pairCount_ > kMaxPairs)
            throw ompl::Exception("PairStateView", "at most " + std::to_string(kMaxPairs) + " pairs, got " +
                                                       std::to_string(pairCount_));
    }

    double PairStateView::time(const ompl::base::State *state) const
    {
        return timed_ ? SpaceTimePairStateSpace::time(state) : 0.0;
    }

    void PairStateView::setTime(ompl::base::State *state, double t) const
    {
        if (timed_)
            SpaceTimePairStateSpace::setTime(state, t);
    }

    void PairStateView::read(const ompl::base::State *timedOrNot, Poses &poses) const
    {
        const ompl::base::State *state = timed_ ? SpaceTimePairStateSpace::pairState(timedOrNot) : timedOrNot;
        if (!multi_)
        {
            poses[0] = poseOf(state->as<StickPairStateSpace::StateType>());
            return;
        }
        const auto *joint = state->as<MultiPairStateSpace::StateType>();
        for (std::size_t k = 0; k < pairCount_; ++k)
            poses[k] = poseOf(joint->pair(static_cast<unsigned int>(k)));
    }

    void PairStateView::write(const Poses &poses, ompl::base::State *timedOrNot) const
    {
        ompl::base::State *state = timed_ ? SpaceTimePairStateSpace::pairState(timedOrNot) : timedOrNot;
        if (!multi_)
        {
            setPose(poses[0], state->as<StickPairStateSpace::StateType>());
            return;
        }
        auto *joint = state->as<MultiPairStateSpace::StateType>();
        for (std::size_t k = 0; k < pairCount_; ++k)
            setPose(poses[k], joint->pair(static_cast<unsigned int>(k)));
    }
}  // namespace twinmcs
