// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/MotionValidator.h>

#include <memory>
#include <utility>

namespace twinmcs
{
    /**
     * A motion validator that never accepts a motion that collides at any instant: conservative advancement
     * on exact clearance.
     *
     * Along a motion between two states the pairs follow FORMATS.md section 2 (centre and separation linear,
     * heading along the shorter arc). For pair k, no point of its discs or stick moves farther than
     * D_k = |dc| + reach * |dheading| + |dseparation| / 2 over the whole motion, at a constant bound on the
     * rate. At fraction u the exact clearance c of pair k from bounds and obstacles therefore stays above
     * m / 2 (m the checker's safety margin) for every fraction up to u + (c - m / 2) / D_k, and its clearance
     * from pair l for (c_kl - m / 2) / (D_k + D_l). The validator advances by the smallest such step until it
     * reaches the end, or finds a clearance at or below m (a collision, or too close to certify). Aiming the
     * steps below the failure threshold makes an approach to an obstacle end after finitely many steps
     * instead of creeping towards it. There is no resolution parameter to get wrong: the step comes from the
     * geometry, and every instant of an accepted motion is at least m / 2 clear. The end state of an accepted
     * motion is also valid (clearance above m), as OMPL's planners expect: when the step bound does not show
     * that, the end state is checked in one more step.
     *
     * On a SpaceTimePairStateSpace a motion goes from (s1, t1) to (s2, t2): it is refused unless t2 > t1 and
     * no robot centre needs more than the space's max speed (PairTrajectory::minimumDuration), and the
     * obstacles move meanwhile. Against obstacles whose points move at most V px/s (the world's
     * maxObstacleSpeed), the relative displacement bound of pair k is D_k + V (t2 - t1), and the clearances
     * are taken where the obstacles are at the instant t1 + u (t2 - t1); so a motion that is clear of the
     * obstacles at both ends but meets one in between is refused, and waiting in place (D_k = 0) is checked
     * too. The motions are directed (s2 before s1 in time is never valid).
     *
     * const and thread-safe, OMPL's valid/invalid motion counters included (they are plain members of OMPL's
     * base class: they are incremented atomically, so concurrent checks lose no counts and do not race); no
     * allocation, no locking, no logging.
     */
    class CertifiedMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /**
         * @param si whose validity checker is a PairValidityChecker (set it first).
         * @throws ompl::Exception otherwise.
         */
        explicit CertifiedMotionValidator(const ompl::base::SpaceInformationPtr &si);

        /** True if the motion from s1 to s2 is valid at every instant (s1 is assumed valid, as in OMPL). */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /**
         * As above; on failure lastValid.first (if not null) receives the last certified state and
         * lastValid.second its fraction of the motion in [0, 1).
         */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /**
         * The largest number of advancement steps one check may take before it gives up and calls the motion
         * invalid (conservatively); default 100000.
         */
        void setMaxSteps(unsigned int steps);
        /** See setMaxSteps(). */
        unsigned int getMaxSteps() const { return maxSteps_; }

    private:
        /** Returns the certified fraction: 1 if the whole motion is valid, else the last certified one. */
        double certifiedFraction(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** Counts one checked motion in OMPL's valid_ or invalid_ (an atomic increment); returns `valid`. */
        bool tally(bool valid) const;

        std::shared_ptr<const PairValidityChecker> checker_;
        /** The robot centres' speed limit on a space-time space (px/s); unused otherwise. */
        double maxSpeed_{0.0};
        unsigned int maxSteps_{100000};
    };
}  // namespace twinmcs
