// SPDX-License-Identifier: BSD-3-Clause
// StepwisePlanner: one step: its search (joint or prioritised), its decision (the box and habitat, decoding it
// into a state, the time it takes) and its fitness.
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/planners/StepRecovery.h>

#include "Arc.h"

#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/Goal.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace twinmcs
{
    namespace
    {
        Vec2 axisOf(double heading)
        {
            return {std::cos(heading), std::sin(heading)};
        }

        // Robot j's displacement from the pair's rotation and separation change alone (robot i's is minus it).
        Vec2 rigidPart(const PairPose &from, double heading, double separation)
        {
            return 0.5 * separation * axisOf(heading) - 0.5 * from.separation * from.axis();
        }
    }  // namespace

    bool StepwisePlanner::takeStep(const ompl::base::State *current, StepProblem &problem, ompl::base::State *next,
                                   const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (!optimizer_)
            throw ompl::Exception(getName(), "has neither a per-step optimiser nor its own step rule");
        if (view_ && prioritised_ && view_->pairCount() > 1)
            return prioritisedStep(current, problem, next, ptc);
        return searchWithMotion(current, problem, next, ptc);
    }

    bool StepwisePlanner::searchWithMotion(const ompl::base::State *current, StepProblem &problem,
                                           ompl::base::State *next, const ompl::base::PlannerTerminationCondition &ptc)
    {
        StepResult result = optimizer_->minimize(problem, rng_, ptc);
        evaluations_ += result.evaluations;
        const bool found = !fitness_.isPenalized(result.fitness) && decode(result.best, current, next);
        if (!found || si_->checkMotion(current, next))
            return found;
        // The chosen state is valid but the motion to it is not: search again with the motion checked for
        // every candidate.
        if (ptc)
            return false;
        strictMotion_ = true;
        result = optimizer_->minimize(problem, rng_, ptc);
        evaluations_ += result.evaluations;
        strictMotion_ = false;
        return !fitness_.isPenalized(result.fitness) && decode(result.best, current, next) &&
               si_->checkMotion(current, next);
    }

    bool StepwisePlanner::prioritisedStep(const ompl::base::State *current, StepProblem &problem,
                                          ompl::base::State *next, const ompl::base::PlannerTerminationCondition &ptc)
    {
        // Pairs in order: pair k searches its own 4 numbers with the pairs before it at their chosen next
        // poses and the pairs after it where they are; a pair with no feasible candidate stays.
        const std::size_t n = view_->pairCount();
        PairStateView::Poses from, chosen;
        view_->read(current, from);
        const std::array<bool, PairStateView::kMaxPairs> arrived = arrived_;
        const StepProblem joint = problem;
        std::size_t searching = 0;
        for (std::size_t k = 0; k < n; ++k)
        {
            chosen[k] = arrived[k] ? goalPoses_[k] : from[k];
            searching += arrived[k] ? 0 : 1;
        }
        // An evaluation budget is shared among the pairs that search.
        if (joint.maxEvaluations > 0 && searching > 0)
            problem.maxEvaluations = std::max<std::size_t>(1, joint.maxEvaluations / searching);
        for (std::size_t k = 0; k < n && !ptc; ++k)
        {
            if (arrived[k])
                continue;
            for (std::size_t m = 0; m < n; ++m)
            {
                fixed_[m] = m != k;
                fixedPoses_[m] = chosen[m];
                const Vec2 c[2] = {chosen[m].robotI(), chosen[m].robotJ()};
                for (std::size_t v = 0; v < 4; ++v)
                {
                    const std::size_t i = 4 * m + v;
                    const double fixedValue = c[v / 2][v % 2];
                    problem.lower[i] = m == k ? joint.lower[i] : fixedValue;
                    problem.upper[i] = m == k ? joint.upper[i] : fixedValue;
                    problem.initial[i] = m == k ? joint.initial[i] : fixedValue;
                }
            }
            // As in the joint step, a valid pose whose motion is refused is searched for again with the motion
            // checked (the pairs before k at their chosen poses, the others still).
            if (searchWithMotion(current, problem, next, ptc))
            {
                PairStateView::Poses decoded;
                view_->read(next, decoded);
                chosen[k] = decoded[k];
            }
        }
        view_->write(chosen, next);
        view_->setTime(next, view_->time(current));
        if (!(si_->distance(current, next) > 0.0))
            return false;
        timeStep(current, next);
        return si_->isValid(next) && si_->checkMotion(current, next);
    }

    void StepwisePlanner::makeBox(const ompl::base::State *current, StepProblem &problem)
    {
        problem.lower.resize(dimension_);
        problem.upper.resize(dimension_);
        problem.initial.resize(dimension_);
        problem.maxEvaluations = evaluationsPerStep_;
        // A budget is spent exactly (comparisons at equal cost): no patience beside it.
        problem.patience = evaluationsPerStep_ > 0 ? 0 : stepPatience_;
        problem.skipUnchanged = skipUnchanged_;
        const double s = stepSize_;
        if (view_)
        {
            PairStateView::Poses poses, before;
            view_->read(current, poses);
            // The last step's moves (the smoothness term's reference); a wait leaves the last real move.
            const bool moved = path_.size() >= 2 && path_.back() == current;
            if (moved)
                view_->read(path_[path_.size() - 2], before);
            for (std::size_t k = 0; k < view_->pairCount(); ++k)
            {
                previousMove_[k] = moved ? Vec2(poses[k].center - before[k].center) : Vec2(Vec2::Zero());
                const Vec2 c[2] = {poses[k].robotI(), poses[k].robotJ()};
                const Vec2 g[2] = {goalPoses_[k].robotI(), goalPoses_[k].robotJ()};
                arrived_[k] = (c[0] - g[0]).norm() <= s && (c[1] - g[1]).norm() <= s;
                // With the recovery (not in the paper's reading), a pair within a step of its goal goes straight
                // to it only when that motion is valid; else it searches its box like the others.
                if (arrived_[k] && recover_ && !straightToGoal(current, poses, k))
                    arrived_[k] = false;
                fixed_[k] = arrived_[k];
                fixedPoses_[k] = goalPoses_[k];
                chooseCarrot(k, current, poses);
                fromCost_[k] = guideCost(k, poses[k]);
                PairPose along;
                const bool guided = guideHabitat_ && !arrived_[k] && guideHabitat(k, poses[k], along);
                const Vec2 onGuide[2] = {along.robotI(), along.robotJ()};
                for (std::size_t r = 0; r < 2; ++r)
                {
                    // The habitat: the robot's place one step along the guide, or its step straight toward its
                    // goal (or its current centre).
                    const Vec2 toGoal = g[r] - c[r];
                    const double len = toGoal.norm();
                    const Vec2 habitat = guided         ? onGuide[r]
                                         : !goalHabitat_ ? c[r]
                                         : len <= s      ? g[r]
                                                         : Vec2(c[r] + (s / len) * toGoal);
                    for (std::size_t a = 0; a < 2; ++a)
                    {
                        const std::size_t v = 4 * k + 2 * r + a;
                        // A pair within one step of its goal goes straight to it: its box is the goal.
                        problem.lower[v] = arrived_[k] ? g[r][a] : c[r][a] - s;
                        problem.upper[v] = arrived_[k] ? g[r][a] : c[r][a] + s;
                        problem.initial[v] = arrived_[k] ? g[r][a] : habitat[a];
                    }
                }
            }
            return;
        }
        si_->getStateSpace()->copyToReals(currentReals_, current);
        if (goalHabitat_ && goalState_ != nullptr)
            si_->getStateSpace()->copyToReals(scratchReals_, goalState_);
        for (unsigned int v = 0; v < dimension_; ++v)
        {
            problem.lower[v] = currentReals_[v] - s;
            problem.upper[v] = currentReals_[v] + s;
            problem.initial[v] = goalHabitat_ && goalState_ != nullptr
                                     ? std::clamp(scratchReals_[v], problem.lower[v], problem.upper[v])
                                     : currentReals_[v];
        }
        pdef_->getGoal()->isSatisfied(current, &currentGoalDistance_);
        nearGoal_ = currentGoalDistance_ <= s;
    }

    bool StepwisePlanner::straightToGoal(const ompl::base::State *current, const PairStateView::Poses &poses,
                                         std::size_t k)
    {
        // Among moving obstacles the motion's validity depends on its timing: as in the paper, straight to it.
        if (view_->timed())
            return true;
        if (probe_ == nullptr)
            probe_ = si_->allocState();
        PairStateView::Poses moved = poses;
        moved[k] = goalPoses_[k];
        view_->write(moved, probe_);
        return si_->isValid(probe_) && si_->checkMotion(current, probe_);
    }

    bool StepwisePlanner::decode(const std::vector<double> &x, const ompl::base::State *current,
                                 ompl::base::State *out) const
    {
        const double s = stepSize_;
        if (!view_)
        {
            // Generic: the coordinates, scaled so that the state-space distance moved is s (at most s).
            const ompl::base::StateSpacePtr &space = si_->getStateSpace();
            space->copyFromReals(out, x);
            si_->enforceBounds(out);
            const double moved = si_->distance(current, out);
            // Full steps, unless the goal is nearer than one: then any step up to s may end in it.
            const bool full = fullStep_ && !nearGoal_;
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
            scratchReals_.resize(dimension_);
            const auto scaled = [&](double k) {
                for (unsigned int v = 0; v < dimension_; ++v)
                    scratchReals_[v] = currentReals_[v] + k * (x[v] - currentReals_[v]);
                space->copyFromReals(out, scratchReals_);
                si_->enforceBounds(out);
                return si_->distance(current, out);
            };
            double k = s / moved, d = moved;
            for (int it = 0; it < 4; ++it)
            {
                d = scaled(k);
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
                (scaled(mid) <= s ? lo : hi) = mid;
            }
            scaled(lo);
            return true;
        }
        PairStateView::Poses from, to;
        view_->read(current, from);
        for (std::size_t k = 0; k < view_->pairCount(); ++k)
        {
            if (fixed_[k])
            {
                to[k] = fixedPoses_[k];
                continue;
            }
            if (!proposePairMove(from[k], Vec2(x[4 * k], x[4 * k + 1]), Vec2(x[4 * k + 2], x[4 * k + 3]), to[k]))
                return false;
        }
        view_->write(to, out);
        timeStep(current, out);
        return true;
    }

    void StepwisePlanner::timeStep(const ompl::base::State *from, ompl::base::State *to) const
    {
        if (!view_ || !view_->timed())
            return;
        PairStateView::Poses a, b;
        view_->read(from, a);
        view_->read(to, b);
        // One step's time, or longer if a robot centre would otherwise exceed the speed limit.
        double duration = stepSize_ / maxSpeed_;
        for (std::size_t k = 0; k < view_->pairCount(); ++k)
            duration = std::max(duration, PairTrajectory::minimumDuration(a[k], b[k], maxSpeed_));
        view_->setTime(to, view_->time(from) + duration);
    }

    bool StepwisePlanner::waitInPlace(const ompl::base::State *current, ompl::base::State *next) const
    {
        if (!view_ || !view_->timed())
            return false;
        si_->copyState(next, current);
        timeStep(current, next);
        return si_->isValid(next) && si_->checkMotion(current, next);
    }

    bool StepwisePlanner::proposePairMove(const PairPose &p, const Vec2 &ci, const Vec2 &cj, PairPose &to) const
    {
        const double s = stepSize_;
        const Vec2 d = cj - ci;
        const double len = d.norm();
        if (!projectSeparation_ && std::abs(len - length_) > tolerance_)
            return false;
        double heading = len > 1e-9 ? std::atan2(d.y(), d.x()) : p.heading;
        double separation = std::clamp(len, length_ - tolerance_, length_ + tolerance_);
        const Vec2 dc = 0.5 * (ci + cj) - p.center;
        Vec2 r = rigidPart(p, heading, separation);
        if (r.norm() > s)
        {
            // The turn alone moves a robot more than s: shorten it (bisection on its fraction).
            const double turn = shorterArc(p.heading, heading);
            const double grow = separation - p.separation;
            double lo = 0.0, hi = 1.0;
            for (int it = 0; it < 40; ++it)
            {
                const double mid = 0.5 * (lo + hi);
                if (rigidPart(p, p.heading + mid * turn, p.separation + mid * grow).norm() <= s)
                    lo = mid;
                else
                    hi = mid;
            }
            heading = p.heading + lo * turn;
            separation = p.separation + lo * grow;
            r = rigidPart(p, heading, separation);
        }
        // Scale the centre's displacement so that the robot that moves most moves exactly s:
        // max over signs |k dc +- r| = s.
        const double a = dc.squaredNorm();
        double scale = 0.0;
        if (a > 1e-18)
        {
            const double b = std::abs(dc.dot(r));
            scale = (-b + std::sqrt(std::max(0.0, b * b + a * (s * s - r.squaredNorm())))) / a;
        }
        if (!fullStep_)
            scale = std::min(scale, 1.0);
        if (fullStep_ && std::sqrt(a) * scale + r.norm() <= 1e-9 * s)
            return false;
        to.center = p.center + scale * dc;
        to.heading = heading;
        to.separation = separation;
        return true;
    }

    double StepwisePlanner::evaluate(const std::vector<double> &x, const ompl::base::State *current,
                                     ompl::base::State *scratch, bool checkMotion, bool &decoded) const
    {
        const double infeasible = fitness_.getCollisionPenalty() + 1.0;
        decoded = decode(x, current, scratch);
        if (!decoded)
            return infeasible;
        const double s = stepSize_;
        bool valid = si_->isValid(scratch);
        if (valid && checkMotion)
            valid = si_->checkMotion(current, scratch);
        if (!view_)
        {
            double goalDistance = 0.0;
            pdef_->getGoal()->isSatisfied(scratch, &goalDistance);
            // Near the goal the moved distance would tie every point on the way to it: the goal distance alone.
            const double moved = nearGoal_ ? 0.0 : si_->distance(current, scratch);
            const double goalTerm = (moved + goalDistance) / (currentGoalDistance_ + 2.0 * s);
            const double obstacleTerm =
                clearanceAvailable_ && valid ? fitness_.clearanceTerm(si_->getStateValidityChecker()->clearance(scratch))
                                             : 0.0;
            return fitness_.combine(goalTerm, 0.0, obstacleTerm, valid);
        }
        PairStateView::Poses from, to;
        view_->read(current, from);
        view_->read(scratch, to);
        const std::size_t n = view_->pairCount();
        double numerator = 0.0, denominator = 0.0, stick = 0.0;
        for (std::size_t k = 0; k < n; ++k)
        {
            const Vec2 gi = goalPoses_[k].robotI(), gj = goalPoses_[k].robotJ();
            if (std::isfinite(fromCost_[k]))
            {
                // The guided goal term: the robots' move plus the pair's cost-to-go from where it arrives (a pose
                // the guide does not reach counts as worse than any one step away that it does).
                const double guided = guideCost(k, to[k]);
                numerator += 0.5 * ((to[k].robotI() - from[k].robotI()).norm() + (to[k].robotJ() - from[k].robotJ()).norm()) +
                             (std::isfinite(guided) ? guided : fromCost_[k] + 4.0 * s);
                denominator += fromCost_[k] + 2.0 * s;
            }
            else
            {
                numerator += StepFitness::goalPart(from[k].robotI(), to[k].robotI(), gi) +
                             StepFitness::goalPart(from[k].robotJ(), to[k].robotJ(), gj);
                denominator += (gi - from[k].robotI()).norm() + (gj - from[k].robotJ()).norm() + 2.0 * s;
            }
            if (!fixed_[k])
            {
                const Vec2 d(x[4 * k + 2] - x[4 * k], x[4 * k + 3] - x[4 * k + 1]);
                stick += StepFitness::stickTerm(d.norm(), length_);
                numerator += fitness_.smoothPart(previousMove_[k], to[k].center - from[k].center,
                                                 shorterArc(from[k].heading, to[k].heading), s);
            }
        }
        const double obstacleTerm = fitness_.obstacleTerm(pairChecker_->world(), to.data(), n, view_->time(scratch));
        return fitness_.combine(numerator / denominator, stick, obstacleTerm, valid);
    }

    bool StepwisePlanner::goalWithinStep(const ompl::base::State *current) const
    {
        if (goalState_ == nullptr)
            return false;
        if (!view_)
            return si_->distance(current, goalState_) <= stepSize_;
        PairStateView::Poses poses;
        view_->read(current, poses);
        for (std::size_t k = 0; k < view_->pairCount(); ++k)
            if ((poses[k].robotI() - goalPoses_[k].robotI()).norm() > stepSize_ ||
                (poses[k].robotJ() - goalPoses_[k].robotJ()).norm() > stepSize_)
                return false;
        return true;
    }

}  // namespace twinmcs
