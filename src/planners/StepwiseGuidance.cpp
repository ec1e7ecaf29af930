// SPDX-License-Identifier: BSD-3-Clause
// StepwisePlanner: the guides (PairEncoding::buildGuides) and the recovery of a stuck search (StepRecovery: making
// way, and the bridge) (docs/algorithms.md, "Beyond the paper").
#include <twinmcs/planners/PairEncoding.h>
#include <twinmcs/planners/StepRecovery.h>
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace twinmcs
{
    bool StepwisePlanner::prepareGuides(const ompl::base::PlannerTerminationCondition &ptc)
    {
        guideSeconds_ = 0.0;
        guideBytes_ = 0;
        refinements_ = 0;
        coarseGuides_ = false;
        recovery_ = std::make_unique<StepRecovery>(si_, settings_.stepSize);
        if (pairs_ == nullptr)
            return true;
        // Coarse guides first, where they reach every pair from the start; else the fine ones at once. Not among
        // moving obstacles, where no bridge can make up for a stretch planned on the coarse ones.
        const bool coarse = guideCoarseCells_ > 0 && guideCoarseCells_ < guideOptions_.maxCells() &&
                            guideOptions_.resolution() == 0.0 && !pairs_->view().timed();
        if (coarse)
        {
            if (!buildGuides(PairGuideOptions(0.0, guideOptions_.headings(), guideCoarseCells_), ptc))
                return false;
            coarseGuides_ = !pairs_->guides().empty();
            if (!coarseGuides_ || pairs_->guidedEverywhere(path_.front()))
                return true;
        }
        coarseGuides_ = false;
        return buildGuides(guideOptions_, ptc);
    }

    bool StepwisePlanner::refineGuides(const ompl::base::PlannerTerminationCondition &ptc)
    {
        coarseGuides_ = false;
        ++refinements_;
        OMPL_INFORM("%s: stuck with coarse guides; building the fine ones", getName().c_str());
        return buildGuides(guideOptions_, ptc);
    }

    bool StepwisePlanner::buildGuides(const PairGuideOptions &lattice, const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto started = std::chrono::steady_clock::now();
        const bool complete = pairs_->buildGuides(lattice, guideThreads_, ptc);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (!complete)
        {
            OMPL_INFORM("%s: stopped while building the guides", getName().c_str());
            return false;
        }
        const auto &guides = pairs_->guides();
        if (guides.empty())
            return true;
        guideSeconds_ = guideSeconds_ + seconds;
        guideBytes_ = guideBytes_ + pairs_->guideBytes();
        recovery_->setPairs(&pairs_->view(), guides, [this](const ompl::base::State *from, ompl::base::State *to) {
            pairs_->timeStep(from, to);
        });
        recovery_->setWorld(pairs_->checker().sharedWorld(), pairs_->checker().safetyMargin());
        OMPL_INFORM("%s: guides of %zu pairs in %.3f s (%.1f MB), lattice %.2f px x %u headings", getName().c_str(),
                    guides.size(), seconds, pairs_->guideBytes() / 1e6, guides.front()->resolution(),
                    guides.front()->headings());
        return true;
    }

    bool StepwisePlanner::yieldTo(const ompl::base::State *current)
    {
        if (yieldCells_ == 0 || pairs_ == nullptr || pairs_->view().pairCount() < 2 || pairs_->guides().empty() ||
            yields_ >= kYieldsPerPair * pairs_->view().pairCount())
            return false;
        std::vector<ompl::base::State *> states;
        if (!recovery_->yield(current, settings_.stepSize, yieldCells_, states))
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
        if (bridgeIterations_ == 0 || (pairs_ != nullptr && pairs_->view().timed()) || ptc)
            return false;
        ++bridges_;
        // Where a guide does not reach its pair the goal is most likely sealed off (the bridge only covers what
        // is finer than the lattice): a tenth of the budget, so that such a run ends promptly.
        const unsigned int budget =
            pairs_ == nullptr || pairs_->guides().empty() || pairs_->guidedEverywhere(current)
                ? bridgeIterations_
                : std::max(1u, bridgeIterations_ / 10);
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
