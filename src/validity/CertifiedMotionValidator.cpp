// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/validity/CertifiedMotionValidator.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace twinmcs
{
    CertifiedMotionValidator::CertifiedMotionValidator(const ompl::base::SpaceInformationPtr &si)
      : ompl::base::MotionValidator(si)
      , checker_(std::dynamic_pointer_cast<const PairValidityChecker>(si->getStateValidityChecker()))
    {
        if (!checker_)
            throw ompl::Exception("CertifiedMotionValidator",
                                  "the space information's validity checker must be a PairValidityChecker");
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

        // D[k]: a bound on how far any point of pair k moves over the whole motion.
        std::array<double, PairStateView::kMaxPairs> bound{};
        const double reach = world.pairGeometry().reach(view.maxSeparation());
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
            double advance = std::numeric_limits<double>::infinity();
            const double remaining = 1.0 - u;
            // A lower bound on the clearances of the end state.
            double atEnd = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < n; ++k)
            {
                // Clearance beyond what finishing the motion needs does not matter: cap the query there.
                const double c = world.clearance(at[k], 0.0, 2.0 * (margin + bound[k] * remaining));
                if (c <= margin)
                    return certified;
                if (bound[k] > 0.0)
                    advance = std::min(advance, (c - target) / bound[k]);
                atEnd = std::min(atEnd, c - bound[k] * remaining);
                for (std::size_t m = k + 1; m < n; ++m)
                {
                    const double relative = bound[k] + bound[m];
                    const double cp = world.pairClearance(at[k], at[m], 2.0 * (margin + relative * remaining));
                    if (cp <= margin)
                        return certified;
                    if (relative > 0.0)
                        advance = std::min(advance, (cp - target) / relative);
                    atEnd = std::min(atEnd, cp - relative * remaining);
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

    bool CertifiedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const bool ok = certifiedFraction(s1, s2) >= 1.0;
        if (ok)
            ++valid_;
        else
            ++invalid_;
        return ok;
    }

    bool CertifiedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                               std::pair<ompl::base::State *, double> &lastValid) const
    {
        const double u = certifiedFraction(s1, s2);
        if (u >= 1.0)
        {
            ++valid_;
            return true;
        }
        ++invalid_;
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
        }
        return false;
    }
}  // namespace twinmcs
