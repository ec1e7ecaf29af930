// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/StepRecovery.h>

#include <twinmcs/planners/PathImprover.h>
#include <twinmcs/planners/PlanSeeding.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

namespace twinmcs
{
    StepRecovery::StepRecovery(ompl::base::SpaceInformationPtr si, double stepSize)
      : si_(std::move(si)), stepSize_(stepSize)
    {
        if (!si_)
            throw ompl::Exception("StepRecovery", "needs space information, got null");
        if (!std::isfinite(stepSize) || stepSize <= 0.0)
            throw ompl::Exception("StepRecovery", "the step must be finite and > 0, got " + std::to_string(stepSize));
    }

    void StepRecovery::setPairs(const PairStateView *view, std::vector<std::shared_ptr<const PairGuide>> guides,
                                std::function<void(const ompl::base::State *, ompl::base::State *)> timeStep)
    {
        view_ = view;
        guides_ = std::move(guides);
        timeStep_ = std::move(timeStep);
        chain_.resize(oneStepLength(guides_, stepSize_));
    }

    std::size_t StepRecovery::oneStepLength(const std::vector<std::shared_ptr<const PairGuide>> &guides,
                                            double stepSize)
    {
        // A step's length over the finest lattice spacing, and some to spare.
        std::size_t longest = 8;
        for (const auto &g : guides)
            if (g)
                longest = std::max(longest, static_cast<std::size_t>(std::ceil(2.0 * stepSize / g->resolution())) + 4);
        return std::min<std::size_t>(longest, 256);
    }

    void StepRecovery::setWorld(std::shared_ptr<const CollisionWorld> world, double safetyMargin)
    {
        world_ = std::move(world);
        margin_ = safetyMargin;
    }

    bool StepRecovery::stepAlong(const ompl::base::State *current, PairStateView::Poses &poses, std::size_t k,
                                 const PairPose *chain, std::size_t length, std::size_t &index,
                                 ompl::base::State *next) const
    {
        PairStateView::Poses to = poses;
        for (std::size_t i = length; i-- > index;)
        {
            const double shift = robotShift(poses[k], chain[i]);
            if (shift > stepSize_ || shift <= 1e-9)
                continue;
            to[k] = chain[i];
            if (tryMove(current, to, next))
            {
                poses[k] = chain[i];
                index = i + 1;
                return true;
            }
        }
        return false;
    }

    double StepRecovery::robotShift(const PairPose &a, const PairPose &b)
    {
        return std::max((b.robotI() - a.robotI()).norm(), (b.robotJ() - a.robotJ()).norm());
    }

    bool StepRecovery::tryMove(const ompl::base::State *current, const PairStateView::Poses &to,
                               ompl::base::State *next) const
    {
        view_->write(to, next);
        view_->setTime(next, view_->time(current));
        if (timeStep_)
            timeStep_(current, next);
        return si_->isValid(next) && si_->checkMotion(current, next);
    }

    bool StepRecovery::guideStep(const ompl::base::State *current, ompl::base::State *next, double arrivedDistance)
    {
        if (view_ == nullptr)
            return false;
        const std::size_t n = view_->pairCount();
        PairStateView::Poses from, to;
        view_->read(current, from);
        // Each pair's farthest pose along its guide within one step that it can reach alone.
        PairStateView::Poses target = from;
        std::array<bool, PairStateView::kMaxPairs> moves{};
        bool any = false;
        for (std::size_t k = 0; k < n; ++k)
        {
            if (k >= guides_.size() || !guides_[k] || robotShift(from[k], guides_[k]->goal()) <= arrivedDistance)
                continue;
            const std::size_t length = guides_[k]->descent(from[k], chain_.data(), chain_.size());
            to = from;
            std::size_t index = 0;
            if (stepAlong(current, to, k, chain_.data(), length, index, next))
            {
                target[k] = to[k];
                moves[k] = true;
                any = true;
            }
        }
        if (!any)
            return false;
        // All together when the joint motion is valid; else the first pair that could move alone does.
        if (tryMove(current, target, next))
            return true;
        for (std::size_t k = 0; k < n; ++k)
        {
            if (!moves[k])
                continue;
            to = from;
            to[k] = target[k];
            if (tryMove(current, to, next))
                return true;
        }
        return false;
    }

    bool StepRecovery::bridge(const ompl::base::State *current, const ompl::base::GoalPtr &goal,
                              const ompl::base::PlannerTerminationCondition &ptc, unsigned int iterations,
                              std::vector<ompl::base::State *> &out) const
    {
        if (iterations == 0)
            return false;
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si_);
        pdef->addStartState(current);
        pdef->setGoal(goal);
        // The bridge's RNGs (its own, its trees' and its samplers') take the seeds of the plan running.
        std::optional<ompl::geometric::RRTConnect> rrt;
        PlanSeeding::seeded([&] {
            rrt.emplace(si_);
            rrt->setProblemDefinition(pdef);
            rrt->setup();
        });
        unsigned int polls = 0;
        // RRT-Connect polls its condition once an iteration: counting the polls makes the budget deterministic.
        const ompl::base::PlannerTerminationCondition budget = ompl::base::plannerOrTerminationCondition(
            ptc, ompl::base::PlannerTerminationCondition([&polls, iterations] { return ++polls > iterations; }));
        const ompl::base::PlannerStatus status = rrt->solve(budget);
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            rrt->clear();
            return false;
        }
        auto &path = *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        std::optional<ompl::geometric::PathSimplifier> simplifier;
        PlanSeeding::seeded([&] { simplifier.emplace(si_); });
        simplifier->reduceVertices(path);
        simplifier->shortcutPath(path);
        // Every segment cut into steps of at most one step's length (the space's distance bounds how far any
        // point moves, so it bounds the robots' displacement), each piece checked again.
        PathImprover::cutIntoSteps(si_, path, stepSize_);
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            out.push_back(si_->cloneState(path.getState(i)));
        rrt->clear();
        return true;
    }
}  // namespace twinmcs
