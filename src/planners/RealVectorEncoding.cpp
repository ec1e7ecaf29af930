// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/RealVectorEncoding.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace twinmcs
{
    RealVectorEncoding::RealVectorEncoding(ompl::base::SpaceInformationPtr si, ompl::base::GoalPtr goal,
                                           const ompl::base::State *goalState, const ompl::base::State *start,
                                           const StepSettings &settings, const StepFitness &fitness)
      : si_(std::move(si))
      , goal_(std::move(goal))
      , goalState_(goalState)
      , settings_(settings)
      , fitness_(fitness)
      , clearanceAvailable_(si_->getStateValidityChecker()->getSpecs().clearanceComputationType !=
                            ompl::base::StateValidityCheckerSpecs::NONE)
    {
        si_->getStateSpace()->copyToReals(current_, start);
        scratch_.resize(current_.size());
    }

    void RealVectorEncoding::makeBox(const ompl::base::State *current, const ompl::base::State * /*previous*/,
                                     StepProblem &problem)
    {
        const double s = settings_.stepSize;
        const unsigned int n = dimension();
        problem.lower.resize(n);
        problem.upper.resize(n);
        problem.initial.resize(n);
        si_->getStateSpace()->copyToReals(current_, current);
        const bool towardGoal = settings_.goalHabitat && goalState_ != nullptr;
        if (towardGoal)
            si_->getStateSpace()->copyToReals(scratch_, goalState_);
        for (unsigned int v = 0; v < n; ++v)
        {
            problem.lower[v] = current_[v] - s;
            problem.upper[v] = current_[v] + s;
            problem.initial[v] = towardGoal ? std::clamp(scratch_[v], problem.lower[v], problem.upper[v]) : current_[v];
        }
        goal_->isSatisfied(current, &currentGoalDistance_);
        nearGoal_ = currentGoalDistance_ <= s;
    }

    double RealVectorEncoding::scaled(const std::vector<double> &x, const ompl::base::State *current, double k,
                                      ompl::base::State *out) const
    {
        for (std::size_t v = 0; v < current_.size(); ++v)
            scratch_[v] = current_[v] + k * (x[v] - current_[v]);
        si_->getStateSpace()->copyFromReals(out, scratch_);
        si_->enforceBounds(out);
        return si_->distance(current, out);
    }

    bool RealVectorEncoding::decode(const std::vector<double> &x, const ompl::base::State *current,
                                    ompl::base::State *out) const
    {
        const double s = settings_.stepSize;
        // The coordinates, scaled so that the state-space distance moved is s (at most s).
        si_->getStateSpace()->copyFromReals(out, x);
        si_->enforceBounds(out);
        const double moved = si_->distance(current, out);
        // Full steps, unless the goal is nearer than one: then any step up to s may end in it.
        const bool full = settings_.fullStep && !nearGoal_;
        if (!(moved > 1e-12 * s))
        {
            if (full)
                return false;
            si_->copyState(out, current);
            return true;
        }
        if (!full && moved <= s)
            return true;
        // Scale the coordinate offsets until the distance moved is s: a few fixed-point iterations, as the
        // distance need not be linear in them (angles wrap, bounds clip).
        double k = s / moved, d = moved;
        for (int it = 0; it < 4; ++it)
        {
            d = scaled(x, current, k, out);
            if (!(d > 0.0) || std::abs(d - s) <= 1e-6 * s)
                break;
            k *= s / d;
        }
        if (!(d > s * (1.0 + 1e-6)))
            return true;
        // Across an angle wrap the distance need not grow with the scale, and the iteration can end past s:
        // bisect for the largest scale below k that moves at most s.
        double lo = 0.0, hi = k;
        for (int it = 0; it < 40; ++it)
        {
            const double mid = 0.5 * (lo + hi);
            (scaled(x, current, mid, out) <= s ? lo : hi) = mid;
        }
        scaled(x, current, lo, out);
        return true;
    }

    double RealVectorEncoding::evaluate(const std::vector<double> &x, const ompl::base::State *current,
                                        ompl::base::State *scratch, bool checkMotion, bool &decoded) const
    {
        decoded = decode(x, current, scratch);
        if (!decoded)
            return fitness_.getCollisionPenalty() + 1.0;
        bool valid = si_->isValid(scratch);
        if (valid && checkMotion)
            valid = si_->checkMotion(current, scratch);
        double goalDistance = 0.0;
        goal_->isSatisfied(scratch, &goalDistance);
        // Near the goal the moved distance would tie every point on the way to it: the goal distance alone.
        const double moved = nearGoal_ ? 0.0 : si_->distance(current, scratch);
        const double goalTerm = (moved + goalDistance) / (currentGoalDistance_ + 2.0 * settings_.stepSize);
        const double obstacleTerm =
            clearanceAvailable_ && valid ? fitness_.clearanceTerm(si_->getStateValidityChecker()->clearance(scratch))
                                         : 0.0;
        return fitness_.combine(goalTerm, 0.0, obstacleTerm, valid);
    }

    bool RealVectorEncoding::goalWithinStep(const ompl::base::State *current) const
    {
        return goalState_ != nullptr && si_->distance(current, goalState_) <= settings_.stepSize;
    }

    double RealVectorEncoding::progress(const ompl::base::State *state) const
    {
        double d = 0.0;
        goal_->isSatisfied(state, &d);
        return d;
    }
}  // namespace twinmcs
