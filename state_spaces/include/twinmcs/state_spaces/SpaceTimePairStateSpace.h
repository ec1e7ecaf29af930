// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>

#include <memory>

namespace twinmcs
{
    /**
     * Robot pairs among moving obstacles: a pair space (StickPairStateSpace or MultiPairStateSpace) times a
     * time axis [0, horizon] (s). OMPL 1.5.2 has no space-time state space (OMPL 1.6's SpaceTimeStateSpace
     * and STRRT* came later); this one follows the same idea for our pairs.
     *
     * - Distance: d_pairs + maxSpeed * |dt|, so that time and configuration are both measured in px.
     * - Interpolation: the pair space's, with time linear.
     * - Motions are directed in time: a motion is feasible only forward in time and only if no robot centre
     *   exceeds maxSpeed (checked by CertifiedMotionValidator, which treats a state of this space as a
     *   timed state). The space itself stays symmetric, as OMPL's planners expect of distance().
     * - The default sampler respects reachable time: a configuration is sampled as by the pair space, and its
     *   time uniformly in [earliestArrival(configuration), horizon], where earliestArrival is a lower bound on
     *   the time any plan needs to get there from the origin (the start, see setOrigin()).
     */
    class SpaceTimePairStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        ///@{
        /** Subspace indices. */
        static constexpr unsigned int kPairs = 0;
        static constexpr unsigned int kTime = 1;
        ///@}

        /**
         * @param pairSpace a StickPairStateSpace or MultiPairStateSpace (its bounds set);
         * @param maxSpeed the speed limit of every robot centre, px/s; @param horizon the latest time, s.
         * @throws ompl::Exception for another space, or unless maxSpeed and horizon are finite and > 0.
         */
        SpaceTimePairStateSpace(ompl::base::StateSpacePtr pairSpace, double maxSpeed, double horizon);
        ~SpaceTimePairStateSpace() override = default;

        /** The pair space (component kPairs). */
        const ompl::base::StateSpacePtr &pairSpace() const { return getSubspace(kPairs); }
        /** px/s. */
        double maxSpeed() const { return maxSpeed_; }
        /** s. */
        double horizon() const { return horizon_; }

        ///@{
        /** The configuration part of a state of this space. */
        static const ompl::base::State *pairState(const ompl::base::State *state)
        {
            return state->as<ompl::base::CompoundState>()->components[kPairs];
        }
        static ompl::base::State *pairState(ompl::base::State *state)
        {
            return state->as<ompl::base::CompoundState>()->components[kPairs];
        }
        ///@}
        /** The time of a state of this space, s. */
        static double time(const ompl::base::State *state)
        {
            return state->as<ompl::base::CompoundState>()->as<ompl::base::TimeStateSpace::StateType>(kTime)->position;
        }
        /** Sets the time of a state of this space, s. */
        static void setTime(ompl::base::State *state, double t)
        {
            state->as<ompl::base::CompoundState>()->as<ompl::base::TimeStateSpace::StateType>(kTime)->position = t;
        }

        /**
         * The configuration (a state of pairSpace()) from which reachable times are counted, normally the start
         * at t = 0. Until it is set, every time in [0, horizon] counts as reachable.
         */
        void setOrigin(const ompl::base::State *pairConfiguration);

        /**
         * A lower bound on the time (s) at which `pairConfiguration` can be reached from the origin at t = 0:
         * the largest displacement of any pair's stick centre (a lower bound on its faster robot's) over
         * maxSpeed. 0 without an origin.
         */
        double earliestArrival(const ompl::base::State *pairConfiguration) const;

        /** The sampler described above. */
        ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;

        /** Registers the pair space's default projection, applied to the configuration part (KPIECE, ...). */
        void registerProjections() override;

    private:
        double maxSpeed_;
        double horizon_;
        std::shared_ptr<ompl::base::State> origin_;
    };

    using SpaceTimePairStateSpacePtr = std::shared_ptr<SpaceTimePairStateSpace>;
}  // namespace twinmcs
