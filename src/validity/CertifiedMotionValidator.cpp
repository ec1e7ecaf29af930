// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/state_spaces/SpaceTimePairStateSpace.h>
#include <twinmcs/validity/CertifiedMotionValidator.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace twinmcs
{
    namespace
    {
        // Relative slack on the speed limit for floating-point error in the times.
        constexpr double kSpeedSlack = 1e-9;
    }  // namespace

    CertifiedMotionValidator::CertifiedMotionValidator(const ompl::base::SpaceInformationPtr &si)
      : ompl::base::MotionValidator(si)
      , checker_(std::dynamic_pointer_cast<const PairValidityChecker>(si->getStateValidityChecker()))
    {
        if (!checker_)
            throw ompl::Exception("CertifiedMotionValidator",
                                  "the space information's validity checker must be a PairValidityChecker");
        if (const auto *spaceTime = dynamic_cast<const SpaceTimePairStateSpace *>(si->getStateSpace().get()))
            maxSpeed_ = spaceTime->maxSpeed();
    }

    void CertifiedMotionValidator::setMaxSteps(unsigned int steps)
    {
        if (steps == 0)
            throw ompl::Exception("CertifiedMotionValidator", "max steps must be positive, got 0");
        maxSteps_ = steps;
    }

    double CertifiedMotionValidator::certifiedFraction(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const PairStateView &view = checker_->view();
        const CollisionWorld &world = checker_->world();
        const double margin = checker_->safetyMargin();
        const std::size_t n = view.pairCount();
        PairStateView::Poses from, to, at;
        view.read(s1, from);
        view.read(s2, to);
        // In space-time, motions go forward in time, and no robot centre may exceed the speed limit.
        const double t0 = view.time(s1), t1 = view.time(s2);
        if (view.timed())
        {
            if (!(t1 > t0))
                return 0.0;
            for (std::size_t k = 0; k < n; ++k)
                if (PairTrajectory::minimumDuration(from[k], to[k], maxSpeed_) > (t1 - t0) * (1.0 + kSpeedSlack))
                    return 0.0;
        }
        // D[k]: a bound on how far any point of pair k moves over the whole motion; relative to a moving
        // obstacle, whose points move at most maxObstacleSpeed * (t1 - t0), the bound grows by that much.
        std::array<double, PairStateView::kMaxPairs> bound{};
        const double reach = world.pairGeometry().reach(view.maxSeparation());
        const double obstacleTravel = world.maxObstacleSpeed() * (t1 - t0);
        for (std::size_t k = 0; k < n; ++k)
            bound[k] = (to[k].center - from[k].center).norm() +
                       reach * std::abs(PairTrajectory::headingDelta(from[k].heading, to[k].heading)) +
                       0.5 * std::abs(to[k].separation - from[k].separation);

        // Steps aim at half the margin, while a clearance at or below the margin fails: approaching an
        // obstacle, the clearance at the step points falls geometrically towards margin / 2 and so crosses
        // the margin after finitely many steps (aiming at the margin itself would only approach it). Every
        // instant of an accepted motion is therefore at least margin / 2 clear.
        const double target = 0.5 * margin;
        double u = 0.0;
        double certified = 0.0;  // the last fraction whose clearances were all above the margin
        for (unsigned int step = 0; step < maxSteps_; ++step)
        {
            for (std::size_t k = 0; k < n; ++k)
                at[k] = u >= 1.0 ? to[k] : PairTrajectory::interpolate(from[k], to[k], u);
            const double t = u >= 1.0 ? t1 : t0 + u * (t1 - t0);
            double advance = std::numeric_limits<double>::infinity();
            const double remaining = 1.0 - u;
            // A lower bound on the clearances of the end state.
            double atEnd = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < n; ++k)
            {
                // Clearance beyond what finishing the motion needs does not matter: cap the query there.
                const double relative = bound[k] + obstacleTravel;
                const double c = world.clearance(at[k], t, 2.0 * (margin + relative * remaining));
                if (c <= margin)
                    return certified;
                if (relative > 0.0)
                    advance = std::min(advance, (c - target) / relative);
                atEnd = std::min(atEnd, c - relative * remaining);
                for (std::size_t m = k + 1; m < n; ++m)
                {
                    const double between = bound[k] + bound[m];
                    const double cp = world.pairClearance(at[k], at[m], 2.0 * (margin + between * remaining));
                    if (cp <= margin)
                        return certified;
                    if (between > 0.0)
                        advance = std::min(advance, (cp - target) / between);
                    atEnd = std::min(atEnd, cp - between * remaining);
                }
            }
            certified = u;
            if (advance >= remaining)
            {
                // The rest of the motion is certified, but the end state must also be valid (above the
                // margin): OMPL's planners add the end of an accepted motion to their trees unchecked. When
                // the bound does not show it, check the end state itself in one more step.
                if (atEnd > margin)
                    return 1.0;
                u = 1.0;
            }
            else
                u += advance;
        }
        return certified;
    }

    bool CertifiedMotionValidator::tally(bool valid) const
    {
        // OMPL's counters are plain unsigned ints of its base class, so std::atomic cannot hold them; the
        // compilers' atomic built-ins make each increment one lock-free atomic operation (ThreadSanitizer found
        // the plain increments racing).
        __atomic_fetch_add(valid ? &valid_ : &invalid_, 1U, __ATOMIC_RELAXED);
        return valid;
    }

    bool CertifiedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const bool ok = certifiedFraction(s1, s2) >= 1.0;
        return tally(ok);
    }

    bool CertifiedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                               std::pair<ompl::base::State *, double> &lastValid) const
    {
        const double u = certifiedFraction(s1, s2);
        if (tally(u >= 1.0))
            return true;
        lastValid.second = u;
        if (lastValid.first != nullptr)
        {
            const PairStateView &view = checker_->view();
            PairStateView::Poses from, to, at;
            view.read(s1, from);
            view.read(s2, to);
            for (std::size_t k = 0; k < view.pairCount(); ++k)
                at[k] = PairTrajectory::interpolate(from[k], to[k], u);
            view.write(at, lastValid.first);
            const double t0 = view.time(s1);
            view.setTime(lastValid.first, t0 + u * (view.time(s2) - t0));
        }
        return false;
    }
}  // namespace twinmcs
