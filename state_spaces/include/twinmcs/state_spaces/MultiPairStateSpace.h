// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/state_spaces/StickPairStateSpace.h>

#include <memory>
#include <vector>

namespace twinmcs
{
    /**
     * N robot pairs planned jointly: the compound of N StickPairStateSpace subspaces, each with weight 1, so
     * that the distance bounds the sum over pairs of how far any point of each pair moves.
     */
    class MultiPairStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        /** A joint state of all pairs. */
        class StateType : public ompl::base::CompoundStateSpace::StateType
        {
        public:
            ///@{
            /** The state of pair k. */
            StickPairStateSpace::StateType *pair(unsigned int k)
            {
                return as<StickPairStateSpace::StateType>(k);
            }
            const StickPairStateSpace::StateType *pair(unsigned int k) const
            {
                return as<StickPairStateSpace::StateType>(k);
            }
            ///@}
        };

        /**
         * @param pairCount N >= 1.
         * @param length,tolerance,reach as for StickPairStateSpace (all pairs alike).
         * @throws ompl::Exception if pairCount is 0 or a geometry argument is invalid.
         */
        MultiPairStateSpace(unsigned int pairCount, double length, double tolerance, double reach);
        ~MultiPairStateSpace() override = default;

        /** N, the number of pairs. */
        unsigned int pairCount() const { return getSubspaceCount(); }
        /** The subspace of pair k. @throws ompl::Exception if k >= pairCount(). */
        const StickPairStateSpacePtr &pairSpace(unsigned int k) const;
        /** Sets the centre bounds of every pair, px. */
        void setCenterBounds(double xmin, double ymin, double xmax, double ymax);

        /** Allocates a StateType (as OMPL's SE2StateSpace does), so that `as<StateType>()` is well defined. */
        ompl::base::State *allocState() const override;
        /** Frees a state allocState() made. */
        void freeState(ompl::base::State *state) const override;

        /** Registers the stick centres of the first two pairs (or the one pair) as the default projection. */
        void registerProjections() override;

    private:
        std::vector<StickPairStateSpacePtr> pairSpaces_;
    };

    using MultiPairStateSpacePtr = std::shared_ptr<MultiPairStateSpace>;
}  // namespace twinmcs
