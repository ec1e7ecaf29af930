// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/guide/GuideCache.h>
#include <twinmcs/planners/StepRecovery.h>
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/state_spaces/MultiPairStateSpace.h>
#include <twinmcs/state_spaces/SpaceTimePairStateSpace.h>
#include <twinmcs/state_spaces/StickPairStateSpace.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace twinmcs
{
    namespace
    {
        // The shorter signed arc from a to b, rad in (-pi, pi].
        double arc(double a, double b)
        {
            constexpr double kPi = boost::math::constants::pi<double>();
            constexpr double kTwoPi = 2.0 * kPi;
            double d = std::fmod(b - a, kTwoPi);
            if (d > kPi)
                d -= kTwoPi;
            else if (d <= -kPi)
                d += kTwoPi;
            return d;
        }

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

    StepwisePlanner::StepwisePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                                     StepOptimizerPtr optimizer)
      : ompl::base::Planner(si, name), optimizer_(std::move(optimizer))
    {
        if (!si)
            throw ompl::Exception(name, "needs space information, got null");
        if (!optimizer_)
            throw ompl::Exception(name, "needs a per-step optimiser, got null");
        rule_ = optimizer_->name();
        declareFramework();
    }

    StepwisePlanner::StepwisePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                                     const char *rule)
      : ompl::base::Planner(si, name), rule_(rule)
    {
        if (!si)
            throw ompl::Exception(name, "needs space information, got null");
        declareFramework();
    }

    void StepwisePlanner::declareFramework()
    {
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = false;
        specs_.directed = true;
        specs_.multithreaded = false;
        specs_.canReportIntermediateSolutions = false;

        declareParam<double>("step_size", this, &StepwisePlanner::setStepSize, &StepwisePlanner::getStepSize,
                             "0.1:0.1:1000.");
        declareParam<unsigned int>("max_stalls", this, &StepwisePlanner::setMaxStalls, &StepwisePlanner::getMaxStalls,
                                   "1:1:1000");
        declareParam<unsigned int>("max_steps", this, &StepwisePlanner::setMaxSteps, &StepwisePlanner::getMaxSteps,
                                   "1:1:100000");
        declareParam<bool>("project_separation", this, &StepwisePlanner::setProjectSeparation,
                           &StepwisePlanner::getProjectSeparation, "0,1");
        declareParam<bool>("full_step", this, &StepwisePlanner::setFullStep, &StepwisePlanner::getFullStep, "0,1");
        declareParam<std::string>("stepping", this, &StepwisePlanner::setStepping, &StepwisePlanner::getStepping,
                                  "joint,prioritised");
        declareParam<std::string>("habitat", this, &StepwisePlanner::setHabitat, &StepwisePlanner::getHabitat,
                                  "guide,goal,current");
        declareParam<std::string>("goal_term", this, &StepwisePlanner::setGoalTerm, &StepwisePlanner::getGoalTerm,
                                  "guide,straight");
        declareParam<std::string>("recovery", this, &StepwisePlanner::setRecovery, &StepwisePlanner::getRecovery,
                                  "guide,none");
        declareParam<unsigned int>("stuck_steps", this, &StepwisePlanner::setStuckSteps,
                                   &StepwisePlanner::getStuckSteps, "1:1:1000");
        declareParam<unsigned int>("recovery_steps", this, &StepwisePlanner::setRecoverySteps,
                                   &StepwisePlanner::getRecoverySteps, "1:1:1000");
        declareParam<unsigned int>("bridge_iterations", this, &StepwisePlanner::setBridgeIterations,
                                   &StepwisePlanner::getBridgeIterations, "0:1000:10000000");
        declareParam<double>("guide_resolution", this, &StepwisePlanner::setGuideResolution,
                             &StepwisePlanner::getGuideResolution, "0.:0.5:100.");
        declareParam<unsigned int>("guide_headings", this, &StepwisePlanner::setGuideHeadings,
                                   &StepwisePlanner::getGuideHeadings, "4:4:360");
        declareParam<unsigned int>("guide_cells", this, &StepwisePlanner::setGuideCells,
                                   &StepwisePlanner::getGuideCells, "1000:1000:100000000");
        declareParam<unsigned int>("evaluations_per_step", this, &StepwisePlanner::setEvaluationsPerStep,
                                   &StepwisePlanner::getEvaluationsPerStep, "0:1:1000000");
        declareParam<unsigned int>("candidate_samples", this, &StepwisePlanner::setCandidateSamples,
                                   &StepwisePlanner::getCandidateSamples, "0:1:1000");
        declareParam<double>("goal_weight", this, &StepwisePlanner::setGoalWeight, &StepwisePlanner::getGoalWeight,
                             "0.:0.1:10.");
        declareParam<double>("stick_weight", this, &StepwisePlanner::setStickWeight, &StepwisePlanner::getStickWeight,
                             "0.:0.1:10.");
        declareParam<double>("obstacle_weight", this, &StepwisePlanner::setObstacleWeight,
                             &StepwisePlanner::getObstacleWeight, "0.:0.1:10.");
        declareParam<double>("clearance_threshold", this, &StepwisePlanner::setClearanceThreshold,
                             &StepwisePlanner::getClearanceThreshold, "0.1:0.1:100.");
        declareParam<double>("collision_penalty", this, &StepwisePlanner::setCollisionPenalty,
                             &StepwisePlanner::getCollisionPenalty, "1.:1.:1e9");

        addPlannerProgressProperty("steps INTEGER", [this] { return std::to_string(steps_.load()); });
        addPlannerProgressProperty("fitness evaluations INTEGER",
                                   [this] { return std::to_string(evaluations_.load()); });
        addPlannerProgressProperty("fitness evaluations per step REAL", [this] {
            const unsigned long steps = steps_.load();
            return std::to_string(steps == 0 ? 0.0 : static_cast<double>(evaluations_.load()) / steps);
        });
        addPlannerProgressProperty("stalls INTEGER", [this] { return std::to_string(stalls_.load()); });
        addPlannerProgressProperty("best distance to goal REAL",
                                   [this] { return std::to_string(bestDistance_.load()); });
        addPlannerProgressProperty("recoveries INTEGER", [this] { return std::to_string(recoveries_.load()); });
        addPlannerProgressProperty("bridges INTEGER", [this] { return std::to_string(bridges_.load()); });
        addPlannerProgressProperty("guide time REAL", [this] { return std::to_string(guideSeconds_.load()); });
        addPlannerProgressProperty("guide memory bytes INTEGER",
                                   [this] { return std::to_string(guideBytes_.load()); });
    }

    StepwisePlanner::~StepwisePlanner()
    {
        freeMemory();
    }

    void StepwisePlanner::setStepSize(double step)
    {
        if (!std::isfinite(step) || step <= 0.0)
            throw ompl::Exception(getName(), "step_size must be finite and > 0, got " + std::to_string(step));
        stepSize_ = step;
    }

    void StepwisePlanner::setMaxStalls(unsigned int stalls)
    {
        if (stalls < 1)
            throw ompl::Exception(getName(), "max_stalls must be >= 1, got " + std::to_string(stalls));
        maxStalls_ = stalls;
    }

    void StepwisePlanner::setMaxSteps(unsigned int steps)
    {
        if (steps < 1)
            throw ompl::Exception(getName(), "max_steps must be >= 1, got " + std::to_string(steps));
        maxSteps_ = steps;
    }

    void StepwisePlanner::setHabitat(const std::string &habitat)
    {
        if (habitat != "guide" && habitat != "goal" && habitat != "current")
            throw ompl::Exception(getName(), "habitat must be guide, goal or current, got '" + habitat + "'");
        guideHabitat_ = habitat == "guide";
        goalHabitat_ = habitat != "current";
    }

    void StepwisePlanner::setGoalTerm(const std::string &term)
    {
        if (term != "guide" && term != "straight")
            throw ompl::Exception(getName(), "goal_term must be guide or straight, got '" + term + "'");
        guidedGoal_ = term == "guide";
    }

    void StepwisePlanner::setRecovery(const std::string &recovery)
    {
        if (recovery != "guide" && recovery != "none")
            throw ompl::Exception(getName(), "recovery must be guide or none, got '" + recovery + "'");
        recover_ = recovery == "guide";
    }

    void StepwisePlanner::setStuckSteps(unsigned int steps)
    {
        if (steps < 1)
            throw ompl::Exception(getName(), "stuck_steps must be >= 1, got " + std::to_string(steps));
        stuckSteps_ = steps;
    }

    void StepwisePlanner::setRecoverySteps(unsigned int steps)
    {
        if (steps < 1)
            throw ompl::Exception(getName(), "recovery_steps must be >= 1, got " + std::to_string(steps));
        recoverySteps_ = steps;
    }

    void StepwisePlanner::setGuideResolution(double resolution)
    {
        if (!std::isfinite(resolution) || resolution < 0.0)
            throw ompl::Exception(getName(), "guide_resolution must be finite and >= 0 px, got " + std::to_string(resolution));
        guideOptions_ = PairGuideOptions(resolution, guideOptions_.headings(), guideOptions_.maxCells());
    }

    void StepwisePlanner::setGuideHeadings(unsigned int headings)
    {
        if (headings < 4 || headings % 4 != 0)
            throw ompl::Exception(getName(), "guide_headings must be a multiple of 4 and >= 4, got " +
                                                 std::to_string(headings));
        guideOptions_ = PairGuideOptions(guideOptions_.resolution(), headings, guideOptions_.maxCells());
    }

    void StepwisePlanner::setGuideCells(unsigned int cells)
    {
        if (cells < 1000)
            throw ompl::Exception(getName(), "guide_cells must be >= 1000, got " + std::to_string(cells));
        guideOptions_ = PairGuideOptions(guideOptions_.resolution(), guideOptions_.headings(), cells);
    }

    void StepwisePlanner::setStepping(const std::string &stepping)
    {
        if (stepping != "joint" && stepping != "prioritised")
            throw ompl::Exception(getName(), "stepping must be joint or prioritised, got '" + stepping + "'");
        prioritised_ = stepping == "prioritised";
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

    void StepwisePlanner::clear()
    {
        ompl::base::Planner::clear();
        freeMemory();
        exact_ = false;
        steps_ = 0;
        evaluations_ = 0;
        stalls_ = 0;
        bestDistance_ = 0.0;
        recoveries_ = 0;
        bridges_ = 0;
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

    void StepwisePlanner::prepareGuides()
    {
        guides_.clear();
        hasCarrot_.fill(false);
        guideSeconds_ = 0.0;
        guideBytes_ = 0;
        recovery_ = std::make_unique<StepRecovery>(si_, stepSize_);
        if (!view_ || !(guidedGoal_ || guideHabitat_ || recover_))
            return;
        const PairGuideOptions options(guideOptions_.resolution(), guideOptions_.headings(), guideOptions_.maxCells(),
                                       pairChecker_->safetyMargin());
        const auto started = std::chrono::steady_clock::now();
        unsigned long bytes = 0;
        for (std::size_t k = 0; k < view_->pairCount(); ++k)
        {
            guides_.push_back(GuideCache::get(pairChecker_->sharedWorld(), goalPoses_[k], options));
            bytes += guides_.back()->memoryBytes();
        }
        guideSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        guideBytes_ = bytes;
        std::size_t longest = 8;
        for (const auto &g : guides_)
            longest = std::max(longest, static_cast<std::size_t>(std::ceil(2.0 * stepSize_ / g->resolution())) + 4);
        chain_.resize(std::min<std::size_t>(longest, 256));
        carrotChain_.resize(kCarrotHorizon);
        recovery_->setPairs(view_.get(), guides_, [this](const ompl::base::State *from, ompl::base::State *to) {
            timeStep(from, to);
        });
        OMPL_INFORM("%s: guides of %zu pairs in %.3f s (%.1f MB), lattice %.2f px x %u headings", getName().c_str(),
                    guides_.size(), guideSeconds_.load(), bytes / 1e6, guides_.front()->resolution(),
                    guides_.front()->headings());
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
            out.heading = from.heading + f * arc(from.heading, to.heading);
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

    void StepwisePlanner::makeBox(const ompl::base::State *current, StepProblem &problem)
    {
        problem.lower.resize(dimension_);
        problem.upper.resize(dimension_);
        problem.initial.resize(dimension_);
        problem.maxEvaluations = evaluationsPerStep_;
        const double s = stepSize_;
        if (view_)
        {
            PairStateView::Poses poses;
            view_->read(current, poses);
            for (std::size_t k = 0; k < view_->pairCount(); ++k)
            {
                const Vec2 c[2] = {poses[k].robotI(), poses[k].robotJ()};
                const Vec2 g[2] = {goalPoses_[k].robotI(), goalPoses_[k].robotJ()};
                arrived_[k] = (c[0] - g[0]).norm() <= s && (c[1] - g[1]).norm() <= s;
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
            double k = s / moved;
            scratchReals_.resize(dimension_);
            for (int it = 0; it < 4; ++it)
            {
                for (unsigned int v = 0; v < dimension_; ++v)
                    scratchReals_[v] = currentReals_[v] + k * (x[v] - currentReals_[v]);
                space->copyFromReals(out, scratchReals_);
                si_->enforceBounds(out);
                const double d = si_->distance(current, out);
                if (!(d > 0.0) || std::abs(d - s) <= 1e-6 * s)
                    break;
                k *= s / d;
            }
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
            const double turn = arc(p.heading, heading);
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
                                     ompl::base::State *scratch, bool checkMotion) const
    {
        const double infeasible = fitness_.getCollisionPenalty() + 1.0;
        if (!decode(x, current, scratch))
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

    ompl::base::PlannerStatus StepwisePlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        configureOptimizer();
        freeMemory();
        exact_ = false;
        steps_ = 0;
        evaluations_ = 0;
        stalls_ = 0;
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
        prepareGuides();

        const ompl::base::Goal &goal = *pdef_->getGoal();
        double bestDistance = std::numeric_limits<double>::infinity();
        exact_ = goal.isSatisfied(start, &bestDistance);
        bestDistance_ = bestDistance;
        std::size_t bestIndex = 0;
        ompl::base::State *scratch = si_->allocState();
        ompl::base::State *next = si_->allocState();
        StepProblem problem;
        std::size_t stepEvaluations = 0;
        unsigned int recorded = 0;
        const ompl::base::State *current = nullptr;
        // Candidates are kept every kRecordStride evaluations, up to candidate_samples a step.
        constexpr std::size_t kRecordStride = 64;
        problem.fitness = [&](const std::vector<double> &x) {
            const double f = evaluate(x, current, scratch, strictMotion_);
            if (recorded < candidateSamples_ && stepEvaluations % kRecordStride == 0)
            {
                candidates_.emplace_back(path_.size() - 1, si_->cloneState(scratch));
                ++recorded;
            }
            ++stepEvaluations;
            return f;
        };
        // Stuck detection (recovery = guide): the least sum of goal distances so far and the steps since it fell.
        double bestProgress = recover_ ? progress(start) : 0.0;
        unsigned int sinceProgress = 0;
        unsigned int recoveryLeft = 0;
        unsigned int stretch = recoverySteps_;
        unsigned int failedBridges = 0;
        unsigned int stallsInRow = 0;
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
                double distance = std::numeric_limits<double>::infinity();
                exact_ = goal.isSatisfied(next, &distance);
                if (exact_ || distance < bestDistance)
                {
                    bestDistance = distance;
                    bestIndex = path_.size() - 1;
                }
                bestDistance_ = bestDistance;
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
            if (!guideFailed && guidedEverywhere(path_.back()))
            {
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
        si_->freeState(scratch);
        si_->freeState(next);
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
        pdef_->addSolutionPath(path, !exact_, exact_ ? 0.0 : bestDistance, getName());
        OMPL_INFORM("%s: %s after %lu steps (%lu waits, %lu fitness evaluations), distance to goal %g",
                    getName().c_str(), exact_ ? "reached the goal" : "stopped short of the goal", steps_.load(),
                    stalls_.load(), evaluations_.load(), bestDistance);
        return exact_ ? ompl::base::PlannerStatus::EXACT_SOLUTION : ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
    }

    bool StepwisePlanner::takeStep(const ompl::base::State *current, StepProblem &problem, ompl::base::State *next,
                                   const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (!optimizer_)
            throw ompl::Exception(getName(), "has neither a per-step optimiser nor its own step rule");
        if (view_ && prioritised_ && view_->pairCount() > 1)
            return prioritisedStep(current, problem, next, ptc);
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
            const StepResult result = optimizer_->minimize(problem, rng_, ptc);
            evaluations_ += result.evaluations;
            if (!fitness_.isPenalized(result.fitness) && decode(result.best, current, next))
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

    void StepwisePlanner::getPlannerData(ompl::base::PlannerData &data) const
    {
        ompl::base::Planner::getPlannerData(data);
        for (std::size_t i = 0; i < path_.size(); ++i)
        {
            const ompl::base::PlannerDataVertex vertex(path_[i], 0);
            if (i == 0)
                data.addStartVertex(vertex);
            else if (exact_ && i + 1 == path_.size())
                data.addGoalVertex(vertex);
            else
                data.addVertex(vertex);
            if (i > 0)
                data.addEdge(ompl::base::PlannerDataVertex(path_[i - 1], 0), vertex);
        }
        for (const auto &[from, state] : candidates_)
            data.addEdge(ompl::base::PlannerDataVertex(path_[from], 0), ompl::base::PlannerDataVertex(state, 1));
    }
}  // namespace twinmcs
