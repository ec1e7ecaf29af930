// SPDX-License-Identifier: BSD-3-Clause
// PairEncoding: the pairs' guides (PairGuide through GuideCache), the carrot, and the guided measures of
// progress (docs/algorithms.md, "Beyond the paper").
#include <twinmcs/planners/PairEncoding.h>

#include "Arc.h"

#include <twinmcs/guide/GuideCache.h>
#include <twinmcs/planners/StepRecovery.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

namespace twinmcs
{
    bool PairEncoding::buildGuides(const PairGuideOptions &lattice, unsigned int threads,
                                   const ompl::base::PlannerTerminationCondition &ptc)
    {
        guides_.clear();
        hasCarrot_.fill(false);
        if (!(settings_.guidedGoal || settings_.guideHabitat || settings_.recover))
            return true;
        const PairGuideOptions options(lattice.resolution(), lattice.headings(), lattice.maxCells(),
                                       checker_.safetyMargin());
        const std::size_t n = view_.pairCount();
        guides_.assign(n, nullptr);
        // The pairs' guides are independent: up to `threads` of them are built at once. Only this thread polls
        // the termination condition; the others watch `stop`, which it sets when the condition fires. It polls
        // once for each time a helper asks (`asked`), not on the clock, so that the number of polls is the same
        // however the threads are scheduled: a budget of polls (PlanRequest::maxIterations) stays reproducible.
        std::atomic<bool> stop{false};
        std::atomic<unsigned long> asked{0};
        std::vector<std::exception_ptr> failures(n);
        const auto guarded = [&](std::size_t k, bool polling) {
            try
            {
                guides_[k] = GuideCache::get(checker_.sharedWorld(), goalPoses_[k], options, nullptr, [&] {
                    if (!polling)
                        ++asked;
                    else if (!stop && ptc())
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
        for (std::size_t first = 0; first < n; first += threads)
        {
            const std::size_t end = std::min<std::size_t>(n, first + threads);
            std::atomic<std::size_t> running{end - first - 1};
            std::vector<std::thread> helpers;
            for (std::size_t k = first + 1; k < end; ++k)
                helpers.emplace_back([&, k] {
                    guarded(k, false);
                    --running;
                });
            guarded(first, true);
            // This thread polls the condition for the others until they finish.
            for (unsigned long polled = 0; running > 0 || polled < asked;)
            {
                if (polled < asked)
                {
                    ++polled;
                    if (!stop && ptc())
                        stop = true;
                }
                else
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            for (std::thread &helper : helpers)
                helper.join();
        }
        for (const std::exception_ptr &failure : failures)
            if (failure)
                std::rethrow_exception(failure);
        for (const auto &guide : guides_)
            if (!guide->complete())
            {
                guides_.clear();
                return false;
            }
        chain_.resize(StepRecovery::oneStepLength(guides_, settings_.stepSize));
        return true;
    }

    unsigned long PairEncoding::guideBytes() const
    {
        unsigned long bytes = 0;
        for (const auto &guide : guides_)
            bytes += guide->memoryBytes();
        return bytes;
    }

    double PairEncoding::guideCost(std::size_t k, const PairPose &pose) const
    {
        if (!settings_.guidedGoal || k >= guides_.size())
            return std::numeric_limits<double>::infinity();
        if (hasCarrot_[k])
            return PairGuide::travel(pose, carrot_[k]) + carrotCost_[k];
        return guides_[k]->costToGo(pose);
    }

    void PairEncoding::chooseCarrot(std::size_t k, const ompl::base::State *current, const PairStateView::Poses &poses)
    {
        hasCarrot_[k] = false;
        // Among moving obstacles a straight motion's validity depends on its timing: no carrot there.
        if (k >= guides_.size() || view_.timed())
            return;
        const std::size_t n = guides_[k]->descent(poses[k], carrotChain_.data(), carrotChain_.size());
        if (n == 0)
            return;
        PairStateView::Poses moved = poses;
        const auto visible = [&](std::size_t i) {
            moved[k] = carrotChain_[i];
            view_.write(moved, probe_);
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

    bool PairEncoding::guideHabitat(std::size_t k, const PairPose &from, PairPose &out) const
    {
        if (k >= guides_.size())
            return false;
        const double s = settings_.stepSize;
        if (hasCarrot_[k])
        {
            // One step of the straight motion to the carrot.
            const PairPose &to = carrot_[k];
            const double shift = std::max((to.robotI() - from.robotI()).norm(), (to.robotJ() - from.robotJ()).norm());
            const double f = shift <= s ? 1.0 : s / shift;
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
            if ((p.robotI() - from.robotI()).norm() <= s && (p.robotJ() - from.robotJ()).norm() <= s)
            {
                out = p;
                return true;
            }
        }
        return false;
    }

    double PairEncoding::progress(const ompl::base::State *state) const
    {
        PairStateView::Poses poses;
        view_.read(state, poses);
        double sum = 0.0;
        for (std::size_t k = 0; k < view_.pairCount(); ++k)
        {
            const double guided =
                k < guides_.size() ? guides_[k]->costToGo(poses[k]) : std::numeric_limits<double>::infinity();
            sum += std::isfinite(guided) ? guided
                                         : (poses[k].robotI() - goalPoses_[k].robotI()).norm() +
                                               (poses[k].robotJ() - goalPoses_[k].robotJ()).norm();
        }
        return sum;
    }

    bool PairEncoding::guidedEverywhere(const ompl::base::State *state) const
    {
        if (guides_.empty())
            return false;
        PairStateView::Poses poses;
        view_.read(state, poses);
        for (std::size_t k = 0; k < view_.pairCount(); ++k)
            if (!withinStepOfGoal(k, poses[k]) && !std::isfinite(guides_[k]->costToGo(poses[k])))
                return false;
        return true;
    }
}  // namespace twinmcs
