// SPDX-License-Identifier: BSD-3-Clause
// PairEncoding: the step's box and habitat, decoding a decision into pair poses, the time a step takes and the
// fitness. The guides and the carrot: PairEncodingGuides.cpp.
#include <twinmcs/planners/PairEncoding.h>

#include "Arc.h"

#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/state_spaces/MultiPairStateSpace.h>
#include <twinmcs/state_spaces/SpaceTimePairStateSpace.h>
#include <twinmcs/state_spaces/StickPairStateSpace.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <algorithm>
#include <cmath>
#include <utility>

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

        // The first pair's stick space of a pair space (possibly under time).
        const StickPairStateSpace &firstPair(const ompl::base::StateSpacePtr &timedOrNot)
        {
            const auto *spaceTime = dynamic_cast<const SpaceTimePairStateSpace *>(timedOrNot.get());
            const ompl::base::StateSpace *space = spaceTime != nullptr ? spaceTime->pairSpace().get() : timedOrNot.get();
            if (const auto *one = dynamic_cast<const StickPairStateSpace *>(space))
                return *one;
            return *static_cast<const MultiPairStateSpace *>(space)->pairSpace(0);
        }
    }  // namespace

    PairEncoding::PairEncoding(ompl::base::SpaceInformationPtr si, const PairValidityChecker &checker,
                               const ompl::base::State *goalState, const StepSettings &settings,
                               const StepFitness &fitness)
      : si_(std::move(si))
      , checker_(checker)
      , view_(si_->getStateSpace())
      , settings_(settings)
      , fitness_(fitness)
      , probe_(si_->allocState())
    {
        const StickPairStateSpace &pair = firstPair(si_->getStateSpace());
        length_ = pair.length();
        tolerance_ = pair.tolerance();
        const auto *spaceTime = dynamic_cast<const SpaceTimePairStateSpace *>(si_->getStateSpace().get());
        maxSpeed_ = spaceTime != nullptr ? spaceTime->maxSpeed() : 0.0;
        view_.read(goalState, goalPoses_);
        carrotChain_.resize(kCarrotHorizon);
    }

    PairEncoding::~PairEncoding()
    {
        si_->freeState(probe_);
    }

    void PairEncoding::fixPair(std::size_t k, bool fixed, const PairPose &pose)
    {
        fixed_[k] = fixed;
        fixedPoses_[k] = pose;
    }

    bool PairEncoding::withinStepOfGoal(std::size_t k, const PairPose &pose) const
    {
        const double s = settings_.stepSize;
        return (pose.robotI() - goalPoses_[k].robotI()).norm() <= s && (pose.robotJ() - goalPoses_[k].robotJ()).norm() <= s;
    }

    void PairEncoding::makeBox(const ompl::base::State *current, const ompl::base::State *previous,
                               StepProblem &problem)
    {
        const unsigned int n = dimension();
        problem.lower.resize(n);
        problem.upper.resize(n);
        problem.initial.resize(n);
        const double s = settings_.stepSize;
        PairStateView::Poses poses, before;
        view_.read(current, poses);
        // The last step's moves (the smoothness term's reference; none at the start).
        if (previous != nullptr)
            view_.read(previous, before);
        for (std::size_t k = 0; k < view_.pairCount(); ++k)
        {
            previousMove_[k] = previous != nullptr ? Vec2(poses[k].center - before[k].center) : Vec2(Vec2::Zero());
            const Vec2 c[2] = {poses[k].robotI(), poses[k].robotJ()};
            const Vec2 g[2] = {goalPoses_[k].robotI(), goalPoses_[k].robotJ()};
            arrived_[k] = withinStepOfGoal(k, poses[k]);
            // With the recovery (not in the paper's reading), a pair within a step of its goal goes straight to it
            // only when that motion is valid; else it searches its box like the others.
            if (arrived_[k] && settings_.recover && !straightToGoal(current, poses, k))
                arrived_[k] = false;
            fixPair(k, arrived_[k], goalPoses_[k]);
            chooseCarrot(k, current, poses);
            fromCost_[k] = guideCost(k, poses[k]);
            PairPose along;
            const bool guided = settings_.guideHabitat && !arrived_[k] && guideHabitat(k, poses[k], along);
            const Vec2 onGuide[2] = {along.robotI(), along.robotJ()};
            for (std::size_t r = 0; r < 2; ++r)
            {
                // The habitat: the robot's place one step along the guide, or its step straight toward its goal
                // (or its current centre).
                const Vec2 toGoal = g[r] - c[r];
                const double len = toGoal.norm();
                const Vec2 habitat = guided                 ? onGuide[r]
                                     : !settings_.goalHabitat ? c[r]
                                     : len <= s               ? g[r]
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
    }

    bool PairEncoding::straightToGoal(const ompl::base::State *current, const PairStateView::Poses &poses,
                                      std::size_t k)
    {
        // Among moving obstacles the motion's validity depends on its timing: as in the paper, straight to it.
        if (view_.timed())
            return true;
        PairStateView::Poses moved = poses;
        moved[k] = goalPoses_[k];
        view_.write(moved, probe_);
        return si_->isValid(probe_) && si_->checkMotion(current, probe_);
    }

    bool PairEncoding::decode(const std::vector<double> &x, const ompl::base::State *current,
                              ompl::base::State *out) const
    {
        PairStateView::Poses from, to;
        view_.read(current, from);
        for (std::size_t k = 0; k < view_.pairCount(); ++k)
        {
            if (fixed_[k])
            {
                to[k] = fixedPoses_[k];
                continue;
            }
            if (!proposeMove(from[k], Vec2(x[4 * k], x[4 * k + 1]), Vec2(x[4 * k + 2], x[4 * k + 3]), to[k]))
                return false;
        }
        view_.write(to, out);
        timeStep(current, out);
        return true;
    }

    void PairEncoding::timeStep(const ompl::base::State *from, ompl::base::State *to) const
    {
        if (!view_.timed())
            return;
        PairStateView::Poses a, b;
        view_.read(from, a);
        view_.read(to, b);
        // One step's time, or longer if a robot centre would otherwise exceed the speed limit.
        double duration = settings_.stepSize / maxSpeed_;
        for (std::size_t k = 0; k < view_.pairCount(); ++k)
            duration = std::max(duration, PairTrajectory::minimumDuration(a[k], b[k], maxSpeed_));
        view_.setTime(to, view_.time(from) + duration);
    }

    bool PairEncoding::waitInPlace(const ompl::base::State *current, ompl::base::State *next) const
    {
        if (!view_.timed())
            return false;
        si_->copyState(next, current);
        timeStep(current, next);
        return si_->isValid(next) && si_->checkMotion(current, next);
    }

    bool PairEncoding::proposeMove(const PairPose &p, const Vec2 &ci, const Vec2 &cj, PairPose &to) const
    {
        const double s = settings_.stepSize;
        const Vec2 d = cj - ci;
        const double len = d.norm();
        if (!settings_.projectSeparation && std::abs(len - length_) > tolerance_)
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
        if (!settings_.fullStep)
            scale = std::min(scale, 1.0);
        if (settings_.fullStep && std::sqrt(a) * scale + r.norm() <= 1e-9 * s)
            return false;
        to.center = p.center + scale * dc;
        to.heading = heading;
        to.separation = separation;
        return true;
    }

    double PairEncoding::evaluate(const std::vector<double> &x, const ompl::base::State *current,
                                  ompl::base::State *scratch, bool checkMotion, bool &decoded) const
    {
        decoded = decode(x, current, scratch);
        if (!decoded)
            return fitness_.getCollisionPenalty() + 1.0;
        const double s = settings_.stepSize;
        bool valid = si_->isValid(scratch);
        if (valid && checkMotion)
            valid = si_->checkMotion(current, scratch);
        PairStateView::Poses from, to;
        view_.read(current, from);
        view_.read(scratch, to);
        const std::size_t n = view_.pairCount();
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
        const double obstacleTerm = fitness_.obstacleTerm(checker_.world(), to.data(), n, view_.time(scratch));
        return fitness_.combine(numerator / denominator, stick, obstacleTerm, valid);
    }

    bool PairEncoding::goalWithinStep(const ompl::base::State *current) const
    {
        PairStateView::Poses poses;
        view_.read(current, poses);
        for (std::size_t k = 0; k < view_.pairCount(); ++k)
            if (!withinStepOfGoal(k, poses[k]))
                return false;
        return true;
    }
}  // namespace twinmcs
