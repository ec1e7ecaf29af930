// SPDX-License-Identifier: BSD-3-Clause
// StepwisePlanner: the guide (PairGuide through GuideCache), the carrot, and what stuck detection and the
// recovery (StepRecovery) need (docs/algorithms.md, "Beyond the paper").
#include <twinmcs/planners/StepwisePlanner.h>

#include "Arc.h"

#include <twinmcs/guide/GuideCache.h>
#include <twinmcs/planners/StepRecovery.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/Goal.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>
#include <vector>
#include <cmath>
#include <limits>

namespace twinmcs
{
    bool StepwisePlanner::prepareGuides(const ompl::base::PlannerTerminationCondition &ptc)
    {
        guides_.clear();
        hasCarrot_.fill(false);
        guideSeconds_ = 0.0;
        guideBytes_ = 0;
        recovery_ = std::make_unique<StepRecovery>(si_, stepSize_);
        if (!view_ || !(guidedGoal_ || guideHabitat_ || recover_))
            return true;
        const PairGuideOptions options(guideOptions_.resolution(), guideOptions_.headings(), guideOptions_.maxCells(),
                                       pairChecker_->safetyMargin());
        const auto started = std::chrono::steady_clock::now();
        const std::size_t n = view_->pairCount();
        guides_.assign(n, nullptr);
        // The pairs' guides are independent: up to guide_threads of them are built at once. Only this thread
        // polls the termination condition; the others watch `stop`, which it sets when the condition fires.
        std::atomic<bool> stop{false};
        std::vector<std::exception_ptr> failures(n);
        const auto guarded = [&](std::size_t k, bool polling) {
            try
            {
                guides_[k] = GuideCache::get(pairChecker_->sharedWorld(), goalPoses_[k], options, nullptr, [&] {
                    if (polling && !stop && ptc())
                        stop = true;
                    return stop.load();
                });
            }
            catch (...)
            {
                failures[k] = std::current_exception();
                stop = true;
            }
        };
        for (std::size_t first = 0; first < n; first += guideThreads_)
        {
            const std::size_t end = std::min(n, first + guideThreads_);
            std::atomic<std::size_t> running{end - first - 1};
            std::vector<std::thread> helpers;
            for (std::size_t k = first + 1; k < end; ++k)
                helpers.emplace_back([&, k] {
                    guarded(k, false);
                    --running;
                });
            guarded(first, true);
            // This thread keeps polling the condition while the others finish.
            while (running > 0)
            {
                if (!stop && ptc())
                    stop = true;
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            for (std::thread &helper : helpers)
                helper.join();
        }
        for (const std::exception_ptr &failure : failures)
            if (failure)
                std::rethrow_exception(failure);
        unsigned long bytes = 0;
        for (std::size_t k = 0; k < n; ++k)
        {
            bytes += guides_[k]->memoryBytes();
            if (!guides_[k]->complete())
            {
                OMPL_INFORM("%s: stopped while building the guide of pair %zu", getName().c_str(), k);
                guides_.clear();
                return false;
            }
        }
        guideSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        guideBytes_ = bytes;
        chain_.resize(StepRecovery::oneStepLength(guides_, stepSize_));
        carrotChain_.resize(kCarrotHorizon);
        recovery_->setPairs(view_.get(), guides_, [this](const ompl::base::State *from, ompl::base::State *to) {
            timeStep(from, to);
        });
        recovery_->setWorld(pairChecker_->sharedWorld(), pairChecker_->safetyMargin());
        OMPL_INFORM("%s: guides of %zu pairs in %.3f s (%.1f MB), lattice %.2f px x %u headings", getName().c_str(),
                    guides_.size(), guideSeconds_.load(), bytes / 1e6, guides_.front()->resolution(),
                    guides_.front()->headings());
        return true;
    }

    double StepwisePlanner::guideCost(std::size_t k, const PairPose &pose) const
    {
        if (!guidedGoal_ || k >= guides_.size())
            return std::numeric_limits<double>::infinity();
        if (hasCarrot_[k])
            return PairGuide::travel(pose, carrot_[k]) + carrotCost_[k];
        return guides_[k]->costToGo(pose);
    }

    void StepwisePlanner::chooseCarrot(std::size_t k, const ompl::base::State *current, const PairStateView::Poses &poses)
    {
        hasCarrot_[k] = false;
        // Among moving obstacles a straight motion's validity depends on its timing: no carrot there.
        if (k >= guides_.size() || view_->timed())
            return;
        const std::size_t n = guides_[k]->descent(poses[k], carrotChain_.data(), carrotChain_.size());
        if (n == 0)
            return;
        if (probe_ == nullptr)
            probe_ = si_->allocState();
        PairStateView::Poses moved = poses;
        const auto visible = [&](std::size_t i) {
            moved[k] = carrotChain_[i];
            view_->write(moved, probe_);
            return si_->isValid(probe_) && si_->checkMotion(current, probe_);
        };
        // The farthest pose of the guide's path that a straight certified motion reaches (the goal itself, or a
        // binary search along the path, which is a heuristic: what is visible need not be a prefix).
        std::size_t best = n;
        if (visible(n - 1))
            best = n - 1;
        else if (n > 1 && visible(0))
        {
            std::size_t lo = 0, hi = n - 1;
            while (hi - lo > 1)
            {
                const std::size_t mid = lo + (hi - lo) / 2;
                (visible(mid) ? lo : hi) = mid;
            }
            best = lo;
        }
        if (best == n)
            return;
        carrot_[k] = carrotChain_[best];
        carrotCost_[k] = guides_[k]->costToGo(carrot_[k]);
        hasCarrot_[k] = std::isfinite(carrotCost_[k]);
    }

    bool StepwisePlanner::guideHabitat(std::size_t k, const PairPose &from, PairPose &out) const
    {
        if (k >= guides_.size())
            return false;
        if (hasCarrot_[k])
        {
            // One step of the straight motion to the carrot.
            const PairPose &to = carrot_[k];
            const double shift = std::max((to.robotI() - from.robotI()).norm(), (to.robotJ() - from.robotJ()).norm());
            const double f = shift <= stepSize_ ? 1.0 : stepSize_ / shift;
            out.center = from.center + f * (to.center - from.center);
            out.heading = from.heading + f * shorterArc(from.heading, to.heading);
            out.separation = from.separation + f * (to.separation - from.separation);
            return true;
        }
        const std::size_t n = guides_[k]->descent(from, chain_.data(), chain_.size());
        // The farthest pose of the guide's path that no robot is more than a step away from.
        for (std::size_t i = n; i-- > 0;)
        {
            const PairPose &p = chain_[i];
            if ((p.robotI() - from.robotI()).norm() <= stepSize_ && (p.robotJ() - from.robotJ()).norm() <= stepSize_)
            {
                out = p;
                return true;
            }
        }
        return false;
    }

    double StepwisePlanner::progress(const ompl::base::State *state) const
    {
        if (!view_)
        {
            double d = 0.0;
            pdef_->getGoal()->isSatisfied(state, &d);
            return d;
        }
        PairStateView::Poses poses;
        view_->read(state, poses);
        double sum = 0.0;
        for (std::size_t k = 0; k < view_->pairCount(); ++k)
        {
            const double guided = k < guides_.size() ? guides_[k]->costToGo(poses[k]) : std::numeric_limits<double>::infinity();
            sum += std::isfinite(guided) ? guided
                                         : (poses[k].robotI() - goalPoses_[k].robotI()).norm() +
                                               (poses[k].robotJ() - goalPoses_[k].robotJ()).norm();
        }
        return sum;
    }

    bool StepwisePlanner::guidedEverywhere(const ompl::base::State *state) const
    {
        if (!view_ || guides_.empty())
            return false;
        PairStateView::Poses poses;
        view_->read(state, poses);
        for (std::size_t k = 0; k < view_->pairCount(); ++k)
        {
            const bool arrived = (poses[k].robotI() - goalPoses_[k].robotI()).norm() <= stepSize_ &&
                                 (poses[k].robotJ() - goalPoses_[k].robotJ()).norm() <= stepSize_;
            if (!arrived && !recovery_->guides(k, poses[k]))
                return false;
        }
        return true;
    }

    bool StepwisePlanner::yieldTo(const ompl::base::State *current)
    {
        if (yieldCells_ == 0 || !view_ || view_->pairCount() < 2 || guides_.empty() ||
            yields_ >= kYieldsPerPair * view_->pairCount())
            return false;
        std::vector<ompl::base::State *> states;
        if (!recovery_->yield(current, stepSize_, yieldCells_, states))
            return false;
        ++yields_;
        for (ompl::base::State *state : states)
        {
            path_.push_back(state);
            ++steps_;
        }
        return true;
    }

    bool StepwisePlanner::bridgeToGoal(const ompl::base::State *current, const ompl::base::PlannerTerminationCondition &ptc)
    {
        // Space-time states would need a bridge that plans in time; there the run ends as the paper's does.
        if (bridgeIterations_ == 0 || (view_ && view_->timed()) || ptc)
            return false;
        ++bridges_;
        // Where a guide does not reach its pair the goal is most likely sealed off (the bridge only covers what
        // is finer than the lattice): a tenth of the budget, so that such a run ends promptly.
        const unsigned int budget =
            guides_.empty() || guidedEverywhere(current) ? bridgeIterations_ : std::max(1u, bridgeIterations_ / 10);
        std::vector<ompl::base::State *> states;
        if (!recovery_->bridge(current, pdef_->getGoal(), ptc, budget, states))
            return false;
        for (ompl::base::State *state : states)
        {
            path_.push_back(state);
            ++steps_;
        }
        return true;
    }

}  // namespace twinmcs
