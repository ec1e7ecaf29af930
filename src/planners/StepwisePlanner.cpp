// SPDX-License-Identifier: BSD-3-Clause
// The framework's outline: construction, problem reading, the solve() loop and the planner data.
// Parameters: StepwiseParameters.cpp; a step's search, decision and fitness: StepwiseStep.cpp; the guide, the
// carrot and the recovery: StepwiseGuidance.cpp; the anytime improvement: StepwiseAnytime.cpp.
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/optimizers/OptimizerParameters.h>
#include <twinmcs/planners/PairEncoding.h>
#include <twinmcs/planners/RealVectorEncoding.h>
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
        // The optimiser's own parameters, from its table.
        OptimizerParameters table(params(), getName());
        optimizer_->declareParameters(table);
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

    /** The loop state of one solve(): the state it stands at, the nearest to the goal, stuck detection. */
    struct StepwisePlanner::Run
    {
        Run(const ompl::base::SpaceInformationPtr &si, const ompl::base::Goal &goal, unsigned int recoverySteps)
          : goal(goal), scratch(si), stretch(recoverySteps)
        {
        }

        const ompl::base::Goal &goal;
        /** The state the step starts from (the path's last). */
        const ompl::base::State *current{nullptr};
        /** The decoded candidate of an evaluation. */
        ompl::base::ScopedState<> scratch;
        /** Evaluations of this step's search, and candidates kept from it. */
        std::size_t stepEvaluations{0};
        unsigned int recorded{0};
        /** The least goal distance so far and where on the path it is. */
        double bestDistance{std::numeric_limits<double>::infinity()};
        std::size_t bestIndex{0};
        unsigned int stallsInRow{0};
        // Stuck detection (recovery = guide): the least progress so far and the steps since it fell; the steps
        // left of a guide-following stretch, and the next stretch's length; bridges that failed.
        double bestProgress{0.0};
        unsigned int sinceProgress{0};
        unsigned int recoveryLeft{0};
        unsigned int stretch;
        unsigned int failedBridges{0};
        // The least progress when the last guide-following stretch began: a stuck search that has not passed it
        // since lets pairs make way (yield) before it follows the guides again.
        double progressAtRecovery{std::numeric_limits<double>::infinity()};
    };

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
        pairs_ = nullptr;
        encoding_.reset();
        if (goalState_ != nullptr)
            si_->freeState(goalState_);
        goalState_ = nullptr;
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
        recovery_.reset();
    }

    bool StepwisePlanner::prepare(const ompl::base::State *start)
    {
        const ompl::base::StateSpacePtr &timedOrNot = si_->getStateSpace();
        const auto *checker = dynamic_cast<const PairValidityChecker *>(si_->getStateValidityChecker().get());
        // Among moving obstacles the pairs live in a space-time space: the same decisions, and every step also
        // advances the time.
        const auto *spaceTime = dynamic_cast<const SpaceTimePairStateSpace *>(timedOrNot.get());
        const ompl::base::StateSpacePtr &space = spaceTime != nullptr ? spaceTime->pairSpace() : timedOrNot;
        const bool pairSpace = dynamic_cast<const StickPairStateSpace *>(space.get()) != nullptr ||
                               dynamic_cast<const MultiPairStateSpace *>(space.get()) != nullptr;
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
            auto pairs = std::make_unique<PairEncoding>(si_, *checker, goalState_, settings_, fitness_);
            pairs_ = pairs.get();
            encoding_ = std::move(pairs);
        }
        else if (spaceTime != nullptr)
            // Space-time states are only read as robot pairs (their real coordinates mix time in).
            OMPL_ERROR("%s: a space-time problem needs a PairValidityChecker and a goal that can be sampled",
                       getName().c_str());
        else
            encoding_ = std::make_unique<RealVectorEncoding>(si_, pdef_->getGoal(), goalState_, start, settings_,
                                                             fitness_);
        return encoding_ && encoding_->dimension() > 0;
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
        if (goalState_ != nullptr && (pairs_ == nullptr || !pairs_->view().timed()) && !si_->isValid(goalState_))
        {
            OMPL_ERROR("%s: the goal state is invalid", getName().c_str());
            return ompl::base::PlannerStatus::INVALID_GOAL;
        }
        if (requiresPairs() && pairs_ == nullptr)
        {
            OMPL_ERROR("%s: needs robot pairs (a pair state space with a PairValidityChecker and a goal state)",
                       getName().c_str());
            return ompl::base::PlannerStatus::ABORT;
        }
        OMPL_INFORM("%s: planning with %s, %s, %u decision variables, step %g", getName().c_str(), rule_.c_str(),
                    encoding_->name(), encoding_->dimension(), settings_.stepSize);
        if (!prepareGuides(ptc))
            return ompl::base::PlannerStatus::TIMEOUT;

        Run run(si_, *pdef_->getGoal(), recoverySteps_);
        exact_ = run.goal.isSatisfied(start, &run.bestDistance);
        bestDistance_ = run.bestDistance;
        run.bestProgress = settings_.recover ? encoding_->progress(start) : 0.0;
        // Scoped: freed however the loop ends (a fitness or an optimiser may throw).
        ompl::base::ScopedState<> nextState(si_->getStateSpace());
        ompl::base::State *next = nextState.get();
        StepProblem problem;
        problem.fitness = [this, &run](const std::vector<double> &x) { return evaluate(run, x); };
        // Algorithm 2, one step at a time: the goal once it is a valid step away; else the search from the habitat
        // C for the best next C' (or, recovering, a step along the guides). A feasible C' moves the pairs, none is
        // a wait (it counts as a step).
        while (!exact_ && !ptc && steps_ < maxSteps_)
        {
            run.current = path_.back();
            if (arrive(run))
                break;
            const bool following = run.recoveryLeft > 0;
            const bool moved = stepOnce(run, problem, next, ptc);
            const bool guideFailed = following && !moved;
            ++steps_;
            bool stuck = false;
            if (moved)
            {
                run.stallsInRow = 0;
                path_.push_back(si_->cloneState(next));
                noteLast(run);
            }
            else
            {
                ++stalls_;
                if (++run.stallsInRow >= maxStalls_ && !settings_.recover)
                    break;
                stuck = run.stallsInRow >= maxStalls_ && !guideFailed;
                // Among moving obstacles a wait is a step in time: the pairs stay where they are, time passes.
                if (!stuck && !guideFailed && pairs_ != nullptr && pairs_->waitInPlace(run.current, next))
                    path_.push_back(si_->cloneState(next));
            }
            if (settings_.recover && !exact_ && !recoverIfStuck(run, stuck, guideFailed, ptc))
                break;
        }
        bestDistance_ = run.bestDistance;

        if (!exact_ && run.bestIndex == 0)
        {
            OMPL_INFORM("%s: no progress after %lu steps (%lu waits, %lu fitness evaluations)", getName().c_str(),
                        steps_.load(), stalls_.load(), evaluations_.load());
            return ompl::base::PlannerStatus::TIMEOUT;
        }
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        const std::size_t last = exact_ ? path_.size() - 1 : run.bestIndex;
        for (std::size_t i = 0; i <= last; ++i)
            path->append(path_[i]);
        reportSolution(path, exact_, run.bestDistance);
        OMPL_INFORM("%s: %s after %lu steps (%lu waits, %lu fitness evaluations), distance to goal %g",
                    getName().c_str(), exact_ ? "reached the goal" : "stopped short of the goal", steps_.load(),
                    stalls_.load(), evaluations_.load(), run.bestDistance);
        // Anytime: the exact path is improved until the condition fires or nothing better comes.
        if (exact_ && anytime_)
            improvePath(*path, ptc);
        return exact_ ? ompl::base::PlannerStatus::EXACT_SOLUTION : ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
    }

    bool StepwisePlanner::arrive(Run &run)
    {
        if (goalState_ == nullptr || !encoding_->goalWithinStep(run.current))
            return false;
        if (pairs_ != nullptr)
            pairs_->timeStep(run.current, goalState_);
        if (!si_->isValid(goalState_) || !si_->checkMotion(run.current, goalState_))
            return false;
        path_.push_back(si_->cloneState(goalState_));
        ++steps_;
        exact_ = true;
        run.bestIndex = path_.size() - 1;
        run.goal.isSatisfied(goalState_, &run.bestDistance);
        return true;
    }

    void StepwisePlanner::noteLast(Run &run)
    {
        double distance = std::numeric_limits<double>::infinity();
        exact_ = run.goal.isSatisfied(path_.back(), &distance);
        if (exact_ || distance < run.bestDistance)
        {
            run.bestDistance = distance;
            run.bestIndex = path_.size() - 1;
        }
        bestDistance_ = run.bestDistance;
    }

    bool StepwisePlanner::stepOnce(Run &run, StepProblem &problem, ompl::base::State *next,
                                   const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (run.recoveryLeft > 0)
        {
            // Recovering: the pairs follow their guides; where they cannot, only a bridge can help.
            --run.recoveryLeft;
            const bool moved = recovery_->guideStep(run.current, next, settings_.stepSize);
            if (!moved)
                run.recoveryLeft = 0;
            return moved;
        }
        makeBox(run.current, problem);
        run.stepEvaluations = 0;
        run.recorded = 0;
        strictMotion_ = false;
        return takeStep(run.current, problem, next, ptc);
    }

    double StepwisePlanner::evaluate(Run &run, const std::vector<double> &x)
    {
        // Candidates are kept every kRecordStride evaluations, up to candidate_samples a step.
        constexpr std::size_t kRecordStride = 64;
        bool decoded = false;
        const double f = encoding_->evaluate(x, run.current, run.scratch.get(), strictMotion_, decoded);
        // Only a decision that decoded leaves its state in scratch.
        if (decoded && run.recorded < candidateSamples_ && run.stepEvaluations % kRecordStride == 0)
        {
            candidates_.emplace_back(path_.size() - 1, si_->cloneState(run.scratch.get()));
            ++run.recorded;
        }
        ++run.stepEvaluations;
        return f;
    }

    bool StepwisePlanner::recoverIfStuck(Run &run, bool stuck, bool guideFailed,
                                         const ompl::base::PlannerTerminationCondition &ptc)
    {
        const double now = encoding_->progress(path_.back());
        if (now < run.bestProgress - 1e-9)
        {
            run.bestProgress = now;
            run.sinceProgress = 0;
        }
        else
            ++run.sinceProgress;
        if (run.recoveryLeft > 0 || (!stuck && !guideFailed && run.sinceProgress < stuckSteps_))
            return true;
        // Stuck: make way, follow the guides for a stretch (twice as long as the last), or bridge to the goal when
        // the guides cannot help; a failed bridge ends the run.
        run.sinceProgress = 0;
        run.stallsInRow = 0;
        // Stuck with coarse guides: the fine ones first; their cost-to-go is the measure of progress from here.
        if (coarseGuides_)
        {
            if (!refineGuides(ptc))
                return false;
            run.bestProgress = encoding_->progress(path_.back());
            run.progressAtRecovery = std::numeric_limits<double>::infinity();
            return true;
        }
        const bool stale = !(run.bestProgress < run.progressAtRecovery - 1e-9);
        if ((guideFailed || stale) && yieldTo(path_.back()))
        {
            run.progressAtRecovery = std::numeric_limits<double>::infinity();
            noteLast(run);
            return true;
        }
        const bool guided = pairs_ != nullptr && pairs_->guidedEverywhere(path_.back());
        if (!guideFailed && guided)
        {
            run.progressAtRecovery = run.bestProgress;
            ++recoveries_;
            run.recoveryLeft = run.stretch;
            run.stretch = run.stretch > std::numeric_limits<unsigned int>::max() / 2 ? run.stretch : 2 * run.stretch;
            return true;
        }
        if (!bridgeToGoal(path_.back(), ptc))
            // Where the guides say the goal is reachable, the search resumes and may bridge again later from
            // elsewhere (kBridgeAttempts in all); otherwise the run ends.
            return !ptc && pairs_ != nullptr && pairs_->guidedEverywhere(path_.back()) &&
                   ++run.failedBridges < kBridgeAttempts;
        exact_ = true;
        run.bestIndex = path_.size() - 1;
        run.goal.isSatisfied(path_.back(), &run.bestDistance);
        return true;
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
