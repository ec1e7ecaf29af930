// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/PairPose.h>

#include <ompl/base/StateSpace.h>

#include <array>
#include <cstddef>

namespace twinmcs
{
    /**
     * Reads the poses of the robot pairs out of an OMPL state of a StickPairStateSpace (one pair) or a
     * MultiPairStateSpace (N pairs), and writes them back. Allocation-free; the poses live in a fixed array.
     */
    class PairStateView
    {
    public:
        /** The most pairs one state may hold. */
        static constexpr std::size_t kMaxPairs = 16;
        /** Fixed-capacity storage for the poses of one state. */
        using Poses = std::array<PairPose, kMaxPairs>;

        /**
         * @param space a StickPairStateSpace or a MultiPairStateSpace.
         * @throws ompl::Exception for any other space, or more than kMaxPairs pairs.
         */
        explicit PairStateView(const ompl::base::StateSpacePtr &space);

        /** Number of pairs in a state. */
        std::size_t pairCount() const { return pairCount_; }
        /** Largest allowed centre distance, px. */
        double maxSeparation() const { return maxSeparation_; }

        /** Fills poses[0 .. pairCount()) from `state`. */
        void read(const ompl::base::State *state, Poses &poses) const;
        /** Writes poses[0 .. pairCount()) into `state`. */
        void write(const Poses &poses, ompl::base::State *state) const;

    private:
        std::size_t pairCount_{0};
        bool multi_{false};
        double maxSeparation_{0.0};
    };
}  // namespace twinmcs
