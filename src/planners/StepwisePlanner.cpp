// SPDX-License-Identifier: BSD-3-Clause
// The framework's outline: construction, problem reading, the solve() loop and the planner data.
// Parameters: StepwiseParameters.cpp; a step's search, decision and fitness: StepwiseStep.cpp; the guide, the
// carrot and the recovery: StepwiseGuidance.cpp; the anytime improvement: StepwiseAnytime.cpp.
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/planners/StepRecovery.h>
#include <twinmcs/state_spaces/MultiPairStateSpace.h>
#include <twinmcs/state_spaces/SpaceTimePairStateSpace.h>
#include <twinmcs/state_spaces/StickPairStateSpace.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace twinmcs
{
    StepwisePlanner::StepwisePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                                     StepOptimizerPtr optimizer)
      : ompl::base::Planner(si, name), optimizer_(std::move(optimizer))
    {
        if (!si)
            throw ompl::Exception(name, "needs space information, got null");
        if (!optimizer_)
            throw ompl::Exception(name, "needs a per-step optimiser, got null");
        rule_ = optimizer_->name();
        fitness_.setSmoothWeight(kDefaultSmoothWeight);
        declareFramework();
    }

    StepwisePlanner::StepwisePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                                     const char *rule)
      : ompl::base::Planner(si, name), rule_(rule)
    {
        if (!si)
            throw ompl::Exception(name, "needs space information, got null");
        fitness_.setSmoothWeight(kDefaultSmoothWeight);
        declareFramework();
    }

    void StepwisePlanner::setup()
    {
        ompl::base::Planner::setup();
    }

    void StepwisePlanner::freeMemory()
    {
        for (ompl::base::State *s : path_)
            si_->freeState(s);
        path_.clear();
        for (ompl::base::State *s : improved_)
            si_->freeState(s);
        improved_.clear();
        for (auto &c : candidates_)
            si_->freeState(c.second);
        candidates_.clear();
        if (goalState_ != nullptr)
            si_->freeState(goalState_);
        goalState_ = nullptr;
        if (probe_ != nullptr)
            si_->freeState(probe_);
        probe_ = nullptr;
    }

    void StepwisePlanner::resetCounts()
    {
        steps_ = 0;
        evaluations_ = 0;
        stalls_ = 0;
        recoveries_ = 0;
        bridges_ = 0;
        yields_ = 0;
        improvements_ = 0;
        bestCost_ = std::numeric_limits<double>::infinity();
    }

    void StepwisePlanner::clear()
    {
        ompl::base::Planner::clear();
        freeMemory();
        rng_.setLocalSeed(seed_);
        exact_ = false;
        resetCounts();
        bestDistance_ = 0.0;
        guides_.clear();
        recovery_.reset();
    }

    bool StepwisePlanner::prepare(const ompl::base::State *start)
    {
        pairChecker_ = nullptr;
        view_.reset();
        const ompl::base::StateSpacePtr &timedOrNot = si_->getStateSpace();
        const auto *checker = dynamic_cast<const PairValidityChecker *>(si_->getStateValidityChecker().get());
        // Among moving obstacles the pairs live in a space-time space: the same decisions, and every step
        // also advances the time.
        const auto *spaceTime = dynamic_cast<const SpaceTimePairStateSpace *>(timedOrNot.get());
        maxSpeed_ = spaceTime != nullptr ? spaceTime->maxSpeed() : 0.0;
        const ompl::base::StateSpacePtr &space = spaceTime != nullptr ? spaceTime->pairSpace() : timedOrNot;
        const bool pairSpace = dynamic_cast<const StickPairStateSpace *>(space.get()) != nullptr ||
                               dynamic_cast<const MultiPairStateSpace *>(space.get()) != nullptr;
        if (goalState_ != nullptr)
        {
            si_->freeState(goalState_);
            goalState_ = nullptr;
        }
        // A goal state to go straight to, if the goal can give one.
        if (auto *sampleable = dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get());
            sampleable != nullptr && sampleable->canSample())
        {
            goalState_ = si_->allocState();
            sampleable->sampleGoal(goalState_);
            si_->enforceBounds(goalState_);
        }
        if (pairSpace && checker != nullptr && goalState_ != nullptr)
        {
            pairChecker_ = checker;
            view_ = std::make_unique<PairStateView>(timedOrNot);
            if (const auto *one = dynamic_cast<const StickPairStateSpace *>(space.get()))
            {
                length_ = one->length();
                tolerance_ = one->tolerance();
            }
            else
            {
                const auto *many = static_cast<const MultiPairStateSpace *>(space.get());
                length_ = many->pairSpace(0)->length();
                tolerance_ = many->pairSpace(0)->tolerance();
            }
            view_->read(goalState_, goalPoses_);
            dimension_ = static_cast<unsigned int>(4 * view_->pairCount());
        }
        else if (spaceTime != nullptr)
        {
            // Space-time states are only read as robot pairs (their real coordinates mix time in).
            OMPL_ERROR("%s: a space-time problem needs a PairValidityChecker and a goal that can be sampled",
                       getName().c_str());
            maxSpeed_ = 0.0;
            dimension_ = 0;
        }
        else
        {
            maxSpeed_ = 0.0;
            space->copyToReals(currentReals_, start);
            dimension_ = static_cast<unsigned int>(currentReals_.size());
            clearanceAvailable_ = si_->getStateValidityChecker()->getSpecs().clearanceComputationType !=
                                  ompl::base::StateValidityCheckerSpecs::NONE;
        }
        return dimension_ > 0;
    }

    ompl::base::PlannerStatus StepwisePlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        configureOptimizer();
        freeMemory();
        exact_ = false;
        resetCounts();
        // Every solve() starts again from the first valid start state.
        pis_.restart();
        const ompl::base::State *start = pis_.nextStart();
        if (start == nullptr)
        {
            OMPL_ERROR("%s: there is no valid start state", getName().c_str());
            return ompl::base::PlannerStatus::INVALID_START;
        }
        path_.push_back(si_->cloneState(start));
        if (!prepare(start))
        {
            OMPL_ERROR("%s: the state space has no real coordinates to optimise", getName().c_str());
            return ompl::base::PlannerStatus::ABORT;
        }
        // Among moving obstacles a goal is reached at any time: its sample's time means nothing here (the goal
        // is checked at the real arrival time when it is taken).
        if (goalState_ != nullptr && (!view_ || !view_->timed()) && !si_->isValid(goalState_))
        {
            OMPL_ERROR("%s: the goal state is invalid", getName().c_str());
            return ompl::base::PlannerStatus::INVALID_GOAL;
        }
        if (requiresPairs() && !view_)
        {
            OMPL_ERROR("%s: needs robot pairs (a pair state space with a PairValidityChecker and a goal state)",
                       getName().c_str());
            return ompl::base::PlannerStatus::ABORT;
        }
        OMPL_INFORM("%s: planning with %s, %s, %u decision variables, step %g", getName().c_str(), rule_.c_str(),
                    view_ ? "robot pairs" : "generic real coordinates", dimension_, stepSize_);
        if (!prepareGuides(ptc))
            return ompl::base::PlannerStatus::TIMEOUT;

        const ompl::base::Goal &goal = *pdef_->getGoal();
        double bestDistance = std::numeric_limits<double>::infinity();
        exact_ = goal.isSatisfied(start, &bestDistance);
        bestDistance_ = bestDistance;
        std::size_t bestIndex = 0;
        // Scoped: freed however the loop ends (a fitness or an optimiser may throw).
        ompl::base::ScopedState<> scratchState(si_->getStateSpace());
        ompl::base::ScopedState<> nextState(si_->getStateSpace());
        ompl::base::State *scratch = scratchState.get();
        ompl::base::State *next = nextState.get();
        StepProblem problem;
        std::size_t stepEvaluations = 0;
        unsigned int recorded = 0;
        const ompl::base::State *current = nullptr;
        // Candidates are kept every kRecordStride evaluations, up to candidate_samples a step.
        constexpr std::size_t kRecordStride = 64;
        problem.fitness = [&](const std::vector<double> &x) {
            bool decoded = false;
            const double f = evaluate(x, current, scratch, strictMotion_, decoded);
            // Only a decision that decoded leaves its state in scratch.
            if (decoded && recorded < candidateSamples_ && stepEvaluations % kRecordStride == 0)
            {
                candidates_.emplace_back(path_.size() - 1, si_->cloneState(scratch));
                ++recorded;
            }
            ++stepEvaluations;
            return f;
        };
        // The path's last state: is it the goal, or the nearest to it yet?
        const auto noteLast = [&] {
            double distance = std::numeric_limits<double>::infinity();
            exact_ = goal.isSatisfied(path_.back(), &distance);
            if (exact_ || distance < bestDistance)
            {
                bestDistance = distance;
                bestIndex = path_.size() - 1;
            }
            bestDistance_ = bestDistance;
        };
        // Stuck detection (recovery = guide): the least sum of goal distances so far and the steps since it fell.
        double bestProgress = recover_ ? progress(start) : 0.0;
        unsigned int sinceProgress = 0;
        unsigned int recoveryLeft = 0;
        unsigned int stretch = recoverySteps_;
        unsigned int failedBridges = 0;
        unsigned int stallsInRow = 0;
        // The least progress when the last guide-following stretch began: a stuck search that has not passed it
        // since lets pairs make way (yield) before it follows the guides again.
        double progressAtRecovery = std::numeric_limits<double>::infinity();
        while (!exact_ && !ptc && steps_ < maxSteps_)
        {
            current = path_.back();
            if (goalState_ != nullptr && goalWithinStep(current))
                timeStep(current, goalState_);
            if (goalState_ != nullptr && goalWithinStep(current) && si_->isValid(goalState_) &&
                si_->checkMotion(current, goalState_))
            {
                path_.push_back(si_->cloneState(goalState_));
                ++steps_;
                exact_ = true;
                bestIndex = path_.size() - 1;
                goal.isSatisfied(goalState_, &bestDistance);
                break;
            }
            bool stuck = false;
            bool guideFailed = false;
            bool moved = false;
            if (recoveryLeft > 0)
            {
                // Recovering: the pairs follow their guides; where they cannot, only a bridge can help.
                --recoveryLeft;
                moved = recovery_->guideStep(current, next, stepSize_);
                guideFailed = !moved;
                if (!moved)
                    recoveryLeft = 0;
            }
            else
            {
                makeBox(current, problem);
                stepEvaluations = 0;
                recorded = 0;
                strictMotion_ = false;
                moved = takeStep(current, problem, next, ptc);
            }
            // A step that finds no feasible move is a wait; it still counts as a step.
            ++steps_;
            if (!moved)
            {
                ++stalls_;
                if (++stallsInRow >= maxStalls_ && !recover_)
                    break;
                stuck = stallsInRow >= maxStalls_ && !guideFailed;
                // Among moving obstacles a wait is a step in time: the pairs stay where they are, time passes.
                if (!stuck && !guideFailed && waitInPlace(current, next))
                    path_.push_back(si_->cloneState(next));
            }
            else
            {
                stallsInRow = 0;
                path_.push_back(si_->cloneState(next));
                noteLast();
            }
            if (!recover_ || exact_)
                continue;
            const double now = progress(path_.back());
            if (now < bestProgress - 1e-9)
            {
                bestProgress = now;
                sinceProgress = 0;
            }
            else
                ++sinceProgress;
            if (recoveryLeft > 0 || (!stuck && !guideFailed && sinceProgress < stuckSteps_))
                continue;
            // Stuck: follow the guides for a stretch (twice as long as the last), or bridge to the goal when the
            // guides cannot help; a failed bridge ends the run.
            sinceProgress = 0;
            stallsInRow = 0;
            const bool stale = !(bestProgress < progressAtRecovery - 1e-9);
            if ((guideFailed || stale) && yieldTo(path_.back()))
            {
                progressAtRecovery = std::numeric_limits<double>::infinity();
                noteLast();
                continue;
            }
            if (!guideFailed && guidedEverywhere(path_.back()))
            {
                progressAtRecovery = bestProgress;
                ++recoveries_;
                recoveryLeft = stretch;
                stretch = stretch > std::numeric_limits<unsigned int>::max() / 2 ? stretch : 2 * stretch;
                continue;
            }
            if (!bridgeToGoal(path_.back(), ptc))
            {
                // Where the guides say the goal is reachable, the search resumes and may bridge again later
                // from elsewhere (kBridgeAttempts in all); otherwise the run ends.
                if (ptc || !guidedEverywhere(path_.back()) || ++failedBridges >= kBridgeAttempts)
                    break;
                continue;
            }
            exact_ = true;
            bestIndex = path_.size() - 1;
            goal.isSatisfied(path_.back(), &bestDistance);
        }
        bestDistance_ = bestDistance;

        if (!exact_ && bestIndex == 0)
        {
            OMPL_INFORM("%s: no progress after %lu steps (%lu waits, %lu fitness evaluations)", getName().c_str(),
                        steps_.load(), stalls_.load(), evaluations_.load());
            return ompl::base::PlannerStatus::TIMEOUT;
        }
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        const std::size_t last = exact_ ? path_.size() - 1 : bestIndex;
        for (std::size_t i = 0; i <= last; ++i)
            path->append(path_[i]);
        reportSolution(path, exact_, bestDistance);
        OMPL_INFORM("%s: %s after %lu steps (%lu waits, %lu fitness evaluations), distance to goal %g",
                    getName().c_str(), exact_ ? "reached the goal" : "stopped short of the goal", steps_.load(),
                    stalls_.load(), evaluations_.load(), bestDistance);
        // Anytime: the exact path is improved until the condition fires or nothing better comes.
        if (exact_ && anytime_)
            improvePath(*path, ptc);
        return exact_ ? ompl::base::PlannerStatus::EXACT_SOLUTION : ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
    }

    void StepwisePlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        ompl::base::Planner::getPlannerData(data);
        for (std::size_t i = 0; i < path_.size(); ++i)
        {
            const ompl::base::PlannerDataVertex vertex(path_[i], 0);
            if (i == 0)
                data.addStartVertex(vertex);
            else if (exact_ && i + 1 == path_.size() && improved_.empty())
                data.addGoalVertex(vertex);
            else
                data.addVertex(vertex);
            if (i > 0)
                data.addEdge(ompl::base::PlannerDataVertex(path_[i - 1], 0), vertex);
        }
        for (const auto &[from, state] : candidates_)
            data.addEdge(ompl::base::PlannerDataVertex(path_[from], 0), ompl::base::PlannerDataVertex(state, 1));
        // The improved path (tag 2) from the start to its own goal state.
        for (std::size_t i = 1; i < improved_.size(); ++i)
        {
            const ompl::base::PlannerDataVertex vertex(improved_[i], 2);
            if (i + 1 == improved_.size())
                data.addGoalVertex(vertex);
            data.addEdge(ompl::base::PlannerDataVertex(i == 1 ? path_.front() : improved_[i - 1], i == 1 ? 0 : 2),
                         vertex);
        }
    }
}  // namespace twinmcs
