// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/state_spaces/MultiPairStateSpace.h>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/tools/config/MagicConstants.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <string>

namespace twinmcs
{
    namespace
    {
        /** Projects a joint state onto the stick centres of its first one or two pairs, px. */
        class MultiPairCenterProjection : public ompl::base::ProjectionEvaluator
        {
        public:
            explicit MultiPairCenterProjection(const MultiPairStateSpace *space)
              : ProjectionEvaluator(space), projectedPairs_(std::min(space->pairCount(), 2u))
            {
            }

            unsigned int getDimension() const override
            {
                return 2 * projectedPairs_;
            }

            void defaultCellSizes() override
            {
                const auto *space = space_->as<MultiPairStateSpace>();
                bounds_.resize(getDimension());
                cellSizes_.resize(getDimension());
                for (unsigned int k = 0; k < projectedPairs_; ++k)
                {
                    const ompl::base::RealVectorBounds &center =
                        space->pairSpace(k)->as<ompl::base::RealVectorStateSpace>(StickPairStateSpace::kCenter)
                            ->getBounds();
                    for (unsigned int d = 0; d < 2; ++d)
                    {
                        bounds_.low[2 * k + d] = center.low[d];
                        bounds_.high[2 * k + d] = center.high[d];
                        cellSizes_[2 * k + d] =
                            (center.high[d] - center.low[d]) / ompl::magic::PROJECTION_DIMENSION_SPLITS;
                    }
                }
            }

            void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                const auto *joint = state->as<MultiPairStateSpace::StateType>();
                for (unsigned int k = 0; k < projectedPairs_; ++k)
                {
                    projection(2 * k) = joint->pair(k)->centerX();
                    projection(2 * k + 1) = joint->pair(k)->centerY();
                }
            }

        private:
            unsigned int projectedPairs_;
        };
    }  // namespace

    MultiPairStateSpace::MultiPairStateSpace(unsigned int pairCount, double length, double tolerance, double reach)
    {
        if (pairCount == 0)
        {
            throw ompl::Exception("MultiPairStateSpace", "pairCount must be at least 1, given 0");
        }
        setName("MultiPair" + getName());
        pairSpaces_.reserve(pairCount);
        for (unsigned int k = 0; k < pairCount; ++k)
        {
            auto space = std::make_shared<StickPairStateSpace>(length, tolerance, reach);
            pairSpaces_.push_back(space);
            addSubspace(space, 1.0);
        }
        lock();
    }

    const StickPairStateSpacePtr &MultiPairStateSpace::pairSpace(unsigned int k) const
    {
        if (k >= pairSpaces_.size())
        {
            throw ompl::Exception("MultiPairStateSpace", "pair index must be below " +
                                                             std::to_string(pairSpaces_.size()) + ", given " +
                                                             std::to_string(k));
        }
        return pairSpaces_[k];
    }

    void MultiPairStateSpace::setCenterBounds(double xmin, double ymin, double xmax, double ymax)
    {
        for (const StickPairStateSpacePtr &space : pairSpaces_)
        {
            space->setCenterBounds(xmin, ymin, xmax, ymax);
        }
    }

    ompl::base::State *MultiPairStateSpace::allocState() const
    {
        auto *state = new StateType();
        allocStateComponents(state);
        return state;
    }

    void MultiPairStateSpace::freeState(ompl::base::State *state) const
    {
        CompoundStateSpace::freeState(state);
    }

    void MultiPairStateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<MultiPairCenterProjection>(this));
    }
}  // namespace twinmcs
