// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/planners/STRRTstar.h>
#include <twinmcs/state_spaces/SpaceTimeGoalRegion.h>
#include <twinmcs/state_spaces/SpaceTimePairStateSpace.h>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>

namespace twinmcs
{
    struct STRRTstar::Motion
    {
        explicit Motion(const ompl::base::SpaceInformationPtr &si) : state(si->allocState()) {}
        ompl::base::State *state;
        Motion *parent{nullptr};
        std::vector<Motion *> children;
        /** Goal tree: the goal state this node's branch arrives at; start tree: the start. */
        Motion *root{nullptr};
    };

    namespace
    {
        constexpr double kSpeedSlack = 1e-9;
        // How many nearest nodes are looked at for one that the directed motion can join.
        constexpr unsigned int kJoinCandidates[] = {8, 64};
    }  // namespace

    STRRTstar::STRRTstar(const ompl::base::SpaceInformationPtr &si) : ompl::base::Planner(si, "STRRTstar")
    {
        specs_.optimizingPaths = true;
        specs_.canReportIntermediateSolutions = true;
        specs_.directed = true;
        declareParam<double>("range", this, &STRRTstar::setRange, &STRRTstar::getRange, "0.:1.:10000.");
        declareParam<double>("optimum_approx_factor", this, &STRRTstar::setOptimumApproxFactor,
                             &STRRTstar::getOptimumApproxFactor, "0.01:0.01:1.");
        declareParam<unsigned int>("batch_size", this, &STRRTstar::setBatchSize, &STRRTstar::getBatchSize,
                                   "1:1:100000");
        declareParam<double>("time_bound_factor_increase", this, &STRRTstar::setTimeBoundFactorIncrease,
                             &STRRTstar::getTimeBoundFactorIncrease, "1.01:0.01:10.");
        declareParam<double>("initial_time_bound_factor", this, &STRRTstar::setInitialTimeBoundFactor,
                             &STRRTstar::getInitialTimeBoundFactor, "1.:0.01:10.");
        declareParam<double>("goal_state_sample_ratio", this, &STRRTstar::setGoalStateSampleRatio,
                             &STRRTstar::getGoalStateSampleRatio, "1.:1.:1000.");
        declareParam<std::string>("rewiring", this, &STRRTstar::setRewiring, &STRRTstar::getRewiring,
                                  "off,radius,knearest");
        declareParam<double>("rewire_factor", this, &STRRTstar::setRewireFactor, &STRRTstar::getRewireFactor,
                             "1.:0.01:3.");
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
        addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestArrival_); });
        addPlannerProgressProperty("start tree states INTEGER",
                                   [this] { return std::to_string(startTree_ ? startTree_->size() : 0); });
        addPlannerProgressProperty("goal tree states INTEGER",
                                   [this] { return std::to_string(goalTree_ ? goalTree_->size() : 0); });
        addPlannerProgressProperty("time bound REAL", [this] { return std::to_string(timeBound_); });
    }

    STRRTstar::~STRRTstar()
    {
        freeMemory();
    }

    void STRRTstar::setRange(double range)
    {
        if (!std::isfinite(range) || range < 0.0)
            throw ompl::Exception("STRRTstar", "range must be finite and >= 0, got " + std::to_string(range));
        range_ = range;
    }

    void STRRTstar::setOptimumApproxFactor(double factor)
    {
        if (!(factor > 0.0 && factor <= 1.0))
            throw ompl::Exception("STRRTstar", "optimum_approx_factor must be in (0, 1], got " + std::to_string(factor));
        optimumApproxFactor_ = factor;
    }

    void STRRTstar::setBatchSize(unsigned int size)
    {
        if (size == 0)
            throw ompl::Exception("STRRTstar", "batch_size must be positive, got 0");
        batchSize_ = size;
    }

    void STRRTstar::setTimeBoundFactorIncrease(double factor)
    {
        if (!std::isfinite(factor) || factor <= 1.0)
            throw ompl::Exception("STRRTstar", "time_bound_factor_increase must be > 1, got " + std::to_string(factor));
        timeBoundFactorIncrease_ = factor;
    }

    void STRRTstar::setInitialTimeBoundFactor(double factor)
    {
        if (!std::isfinite(factor) || factor < 1.0)
            throw ompl::Exception("STRRTstar", "initial_time_bound_factor must be >= 1, got " + std::to_string(factor));
        initialTimeBoundFactor_ = factor;
    }

    void STRRTstar::setGoalStateSampleRatio(double ratio)
    {
        if (!std::isfinite(ratio) || ratio < 1.0)
            throw ompl::Exception("STRRTstar", "goal_state_sample_ratio must be >= 1, got " + std::to_string(ratio));
        goalStateSampleRatio_ = ratio;
    }

    void STRRTstar::setRewiring(const std::string &rewiring)
    {
        if (rewiring == "off")
            rewiring_ = Rewiring::Off;
        else if (rewiring == "radius")
            rewiring_ = Rewiring::Radius;
        else if (rewiring == "knearest")
            rewiring_ = Rewiring::KNearest;
        else
            throw ompl::Exception("STRRTstar", "rewiring must be off, radius or knearest, got '" + rewiring + "'");
    }

    std::string STRRTstar::getRewiring() const
    {
        return rewiring_ == Rewiring::Off ? "off" : rewiring_ == Rewiring::Radius ? "radius" : "knearest";
    }

    void STRRTstar::setRewireFactor(double factor)
    {
        if (!std::isfinite(factor) || factor < 1.0)
            throw ompl::Exception("STRRTstar", "rewire_factor must be >= 1, got " + std::to_string(factor));
        rewireFactor_ = factor;
    }

    void STRRTstar::setup()
    {
        Planner::setup();
        const auto *space = dynamic_cast<const SpaceTimePairStateSpace *>(si_->getStateSpace().get());
        if (space == nullptr)
        {
            OMPL_ERROR("%s: needs a space-time space (a scenario with moving obstacles), got %s", getName().c_str(),
                       si_->getStateSpace()->getName().c_str());
            setup_ = false;
            return;
        }
        view_ = std::make_unique<PairStateView>(si_->getStateSpace());
        maxSpeed_ = space->maxSpeed();
        horizon_ = space->horizon();
        // The default range is a fifth of the configuration space's extent: the time axis (horizon x max speed)
        // would make OMPL's choice, a fifth of the whole extent, span the world.
        if (range_ <= 0.0)
            range_ = 0.2 * space->pairSpace()->getMaximumExtent();
        const auto distance = [this](const Motion *a, const Motion *b) { return si_->distance(a->state, b->state); };
        for (Tree *tree : {&startTree_, &goalTree_})
        {
            if (!*tree)
                tree->reset(new ompl::NearestNeighborsGNAT<Motion *>());
            (*tree)->setDistanceFunction(distance);
        }
    }

    void STRRTstar::freeMemory()
    {
        std::vector<Motion *> motions;
        for (Tree *tree : {&startTree_, &goalTree_})
            if (*tree)
            {
                (*tree)->list(motions);
                for (Motion *m : motions)
                {
                    si_->freeState(m->state);
                    delete m;
                }
                (*tree)->clear();
            }
        if (goalTemplate_ != nullptr)
            si_->freeState(goalTemplate_);
        goalTemplate_ = nullptr;
        connections_.clear();
        start_ = nullptr;
    }

    void STRRTstar::clear()
    {
        Planner::clear();
        freeMemory();
        sampler_.reset();
        bestArrival_ = std::numeric_limits<double>::infinity();
        iterations_ = 0;
        goalRoots_ = 0;
        timeBound_ = minimumTime_ = 0.0;
    }

    double STRRTstar::timeOf(const ompl::base::State *state) const
    {
        return SpaceTimePairStateSpace::time(state);
    }

    double STRRTstar::travelTime(const ompl::base::State *a, const ompl::base::State *b) const
    {
        PairStateView::Poses pa, pb;
        view_->read(a, pa);
        view_->read(b, pb);
        double longest = 0.0;
        for (std::size_t k = 0; k < view_->pairCount(); ++k)
            longest = std::max(longest, (pb[k].center - pa[k].center).norm());
        return longest / maxSpeed_;
    }

    bool STRRTstar::reachable(const ompl::base::State *from, const ompl::base::State *to) const
    {
        const double dt = timeOf(to) - timeOf(from);
        if (!(dt > 0.0))
            return false;
        PairStateView::Poses pa, pb;
        view_->read(from, pa);
        view_->read(to, pb);
        for (std::size_t k = 0; k < view_->pairCount(); ++k)
            if (PairTrajectory::minimumDuration(pa[k], pb[k], maxSpeed_) > dt * (1.0 + kSpeedSlack))
                return false;
        return true;
    }

    bool STRRTstar::sampleConditional(ompl::base::State *state)
    {
        sampler_->sampleUniform(state);
        const double threshold = pdef_->getGoal()->as<ompl::base::GoalRegion>()->getThreshold();
        const double earliest = travelTime(start_->state, state);
        const double toGoal = std::max(0.0, travelTime(state, goalTemplate_) - threshold / maxSpeed_);
        const double latest = std::min(timeBound_, bestArrival_ * optimumApproxFactor_) - toGoal;
        if (!(latest > earliest))
            return false;
        SpaceTimePairStateSpace::setTime(state, rng_.uniformReal(earliest, latest));
        return si_->isValid(state);
    }

    STRRTstar::Motion *STRRTstar::sampleGoalRoot(const ompl::base::PlannerTerminationCondition &ptc, unsigned int tries)
    {
        const auto *goal = pdef_->getGoal()->as<ompl::base::GoalSampleableRegion>();
        auto *motion = new Motion(si_);
        const double latest = std::min(timeBound_, bestArrival_ * optimumApproxFactor_);
        for (unsigned int k = 0; k < tries && !ptc; ++k)
        {
            goal->sampleGoal(motion->state);
            const double earliest = travelTime(start_->state, motion->state);
            if (!(latest > earliest))
                break;
            SpaceTimePairStateSpace::setTime(motion->state, rng_.uniformReal(earliest, latest));
            if (goal->isSatisfied(motion->state) && si_->isValid(motion->state))
            {
                motion->root = motion;
                goalTree_->add(motion);
                ++goalRoots_;
                return motion;
            }
        }
        si_->freeState(motion->state);
        delete motion;
        return nullptr;
    }

    STRRTstar::Motion *STRRTstar::nearestJoinable(const Tree &tree, bool startTree, const ompl::base::State *target) const
    {
        Motion probe(si_);
        si_->copyState(probe.state, target);
        std::vector<Motion *> near;
        Motion *best = nullptr;
        for (unsigned int k : kJoinCandidates)
        {
            tree->nearestK(&probe, k, near);
            for (Motion *m : near)
                if (startTree ? reachable(m->state, target) : reachable(target, m->state))
                {
                    best = m;
                    break;
                }
            if (best != nullptr || near.size() < k)
                break;
        }
        si_->freeState(probe.state);
        return best;
    }

    STRRTstar::Motion *STRRTstar::extend(const Tree &tree, bool startTree, const ompl::base::State *target,
                                         bool &reached, Motion *&from)
    {
        reached = false;
        from = nearestJoinable(tree, startTree, target);
        if (from == nullptr)
            return nullptr;
        auto *motion = new Motion(si_);
        const double d = si_->distance(from->state, target);
        if (d > range_)
            si_->getStateSpace()->interpolate(from->state, target, range_ / d, motion->state);
        else
        {
            si_->copyState(motion->state, target);
            reached = true;
        }
        const bool valid = (reached || si_->isValid(motion->state)) &&
                           (startTree ? si_->checkMotion(from->state, motion->state)
                                      : si_->checkMotion(motion->state, from->state));
        if (!valid)
        {
            si_->freeState(motion->state);
            delete motion;
            reached = false;
            return nullptr;
        }
        motion->parent = from;
        motion->root = from->root;
        from->children.push_back(motion);
        tree->add(motion);
        return motion;
    }

    void STRRTstar::setRoot(Motion *motion, Motion *root)
    {
        motion->root = root;
        for (Motion *child : motion->children)
            setRoot(child, root);
    }

    void STRRTstar::rewireGoalTree(Motion *added)
    {
        if (rewiring_ == Rewiring::Off)
            return;
        std::vector<Motion *> near;
        const double n = static_cast<double>(goalTree_->size());
        const double dim = static_cast<double>(si_->getStateDimension());
        if (rewiring_ == Rewiring::KNearest)
        {
            const auto k = static_cast<std::size_t>(std::ceil(rewireFactor_ * std::exp(1.0) * (1.0 + 1.0 / dim) * std::log(n)));
            goalTree_->nearestK(added, k, near);
        }
        else
        {
            const double radius = std::min(range_, rewireFactor_ * 2.0 * range_ * std::pow(std::log(n) / n, 1.0 / dim));
            goalTree_->nearestR(added, radius, near);
        }
        // A better parent: the neighbour whose branch arrives earliest, if the motion to it is certified.
        for (Motion *m : near)
            if (m != added && m != added->parent && timeOf(m->root->state) < timeOf(added->root->state) &&
                reachable(added->state, m->state) && si_->checkMotion(added->state, m->state))
            {
                auto &siblings = added->parent->children;
                siblings.erase(std::remove(siblings.begin(), siblings.end(), added), siblings.end());
                added->parent = m;
                m->children.push_back(added);
                setRoot(added, m->root);
            }
        // Neighbours that arrive earlier through the new node.
        for (Motion *m : near)
            if (m != added && m->parent != nullptr && m != added->parent &&
                timeOf(added->root->state) < timeOf(m->root->state) && reachable(m->state, added->state) &&
                si_->checkMotion(m->state, added->state))
            {
                bool ancestor = false;  // m must not be an ancestor of the new node (no cycles)
                for (const Motion *a = added; a != nullptr && !ancestor; a = a->parent)
                    ancestor = a == m;
                if (ancestor)
                    continue;
                auto &siblings = m->parent->children;
                siblings.erase(std::remove(siblings.begin(), siblings.end(), m), siblings.end());
                m->parent = added;
                added->children.push_back(m);
                setRoot(m, added->root);
            }
    }

    void STRRTstar::updateBest()
    {
        const std::pair<Motion *, Motion *> *best = nullptr;
        for (const auto &c : connections_)
            if (best == nullptr || timeOf(c.second->root->state) < timeOf(best->second->root->state))
                best = &c;
        if (best == nullptr)
            return;
        const double arrival = timeOf(best->second->root->state);
        if (!(arrival < bestArrival_ * optimumApproxFactor_) && std::isfinite(bestArrival_))
            return;
        bestArrival_ = arrival;
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        std::vector<const Motion *> forward;
        for (const Motion *m = best->first; m != nullptr; m = m->parent)
            forward.push_back(m);
        for (auto it = forward.rbegin(); it != forward.rend(); ++it)
            path->append((*it)->state);
        for (const Motion *m = best->second; m != nullptr; m = m->parent)
            path->append(m->state);
        pdef_->clearSolutionPaths();
        ompl::base::PlannerSolution solution(path);
        solution.setPlannerName(getName());
        pdef_->addSolutionPath(solution);
        if (const auto &callback = pdef_->getIntermediateSolutionCallback())
        {
            std::vector<const ompl::base::State *> states(path->getStates().begin(), path->getStates().end());
            callback(this, states, ompl::base::Cost(arrival));
        }
        prune();
    }

    void STRRTstar::prune()
    {
        // A node stays if an arrival earlier than the bound is still possible through it.
        const double bound = bestArrival_ * optimumApproxFactor_;
        const double threshold = pdef_->getGoal()->as<ompl::base::GoalRegion>()->getThreshold();
        std::vector<Motion *> motions, keep, drop;
        startTree_->list(motions);
        std::vector<std::pair<Motion *, Motion *>> kept;
        for (const auto &c : connections_)
            if (timeOf(c.second->root->state) <= bestArrival_)
                kept.push_back(c);
        const auto needed = [&](const Motion *m) {
            for (const auto &c : kept)
                for (const Motion *a = c.first; a != nullptr; a = a->parent)
                    if (a == m)
                        return true;
            for (const auto &c : kept)
                for (const Motion *a = c.second; a != nullptr; a = a->parent)
                    if (a == m)
                        return true;
            return false;
        };
        const auto rebuild = [&](Tree &tree, const auto &stays) {
            tree->list(motions);
            keep.clear();
            drop.clear();
            // Parents come before children in a pre-order walk from the roots: a dropped node drops its subtree.
            std::vector<Motion *> stack;
            for (Motion *m : motions)
                if (m->parent == nullptr)
                    stack.push_back(m);
            while (!stack.empty())
            {
                Motion *m = stack.back();
                stack.pop_back();
                if (m->parent == nullptr || stays(m) || needed(m))
                {
                    keep.push_back(m);
                    for (Motion *c : m->children)
                        stack.push_back(c);
                }
                else
                {
                    std::vector<Motion *> subtree{m};
                    for (std::size_t q = 0; q < subtree.size(); ++q)
                        for (Motion *c : subtree[q]->children)
                            subtree.push_back(c);
                    drop.insert(drop.end(), subtree.begin(), subtree.end());
                    auto &siblings = m->parent->children;
                    siblings.erase(std::remove(siblings.begin(), siblings.end(), m), siblings.end());
                }
            }
            tree->clear();
            tree->add(keep);
            for (Motion *m : drop)
            {
                si_->freeState(m->state);
                delete m;
            }
        };
        rebuild(startTree_, [&](const Motion *m) {
            return timeOf(m->state) + std::max(0.0, travelTime(m->state, goalTemplate_) - threshold / maxSpeed_) < bound;
        });
        // Goal roots at or after the bound go with their branches (unless a kept connection uses them).
        rebuild(goalTree_, [&](const Motion *m) { return timeOf(m->root->state) < bound; });
        std::vector<Motion *> goalRootsLeft;
        goalTree_->list(goalRootsLeft);
        std::vector<Motion *> roots;
        for (Motion *m : goalRootsLeft)
            if (m->parent == nullptr && timeOf(m->state) >= bound && !needed(m) && m->children.empty())
                roots.push_back(m);
        for (Motion *m : roots)
        {
            goalTree_->remove(m);
            si_->freeState(m->state);
            delete m;
        }
        connections_ = kept;
        goalRoots_ = 0;
        goalTree_->list(motions);
        for (const Motion *m : motions)
            goalRoots_ += m->parent == nullptr ? 1 : 0;
    }

    ompl::base::PlannerStatus STRRTstar::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (!view_)
            setup();
        if (!view_)
            return ompl::base::PlannerStatus::ABORT;
        checkValidity();
        auto *goal = dynamic_cast<ompl::base::GoalSampleableRegion *>(pdef_->getGoal().get());
        const auto *spaceTimeGoal = dynamic_cast<const SpaceTimeGoalRegion *>(pdef_->getGoal().get());
        if (goal == nullptr || spaceTimeGoal == nullptr)
        {
            OMPL_ERROR("%s: needs a SpaceTimeGoalRegion", getName().c_str());
            return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        if (start_ == nullptr)
        {
            const ompl::base::State *st = pis_.nextStart();
            if (st == nullptr)
                return ompl::base::PlannerStatus::INVALID_START;
            start_ = new Motion(si_);
            si_->copyState(start_->state, st);
            start_->root = start_;
            startTree_->add(start_);
            goalTemplate_ = si_->allocState();
            si_->getStateSpace()->as<SpaceTimePairStateSpace>()->pairSpace()->copyState(
                SpaceTimePairStateSpace::pairState(goalTemplate_), spaceTimeGoal->goalConfiguration());
            minimumTime_ = std::max(travelTime(start_->state, goalTemplate_) - goal->getThreshold() / maxSpeed_,
                                    spaceTimeGoal->getEarliestTime());
            timeBound_ = std::min(horizon_, std::max(initialTimeBoundFactor_ * minimumTime_, minimumTime_ + 1.0));
        }
        if (!sampler_)
            sampler_ = si_->allocStateSampler();
        auto *target = si_->allocState();
        unsigned int batchSamples = 0;
        bool startSide = true;
        while (!ptc)
        {
            ++iterations_;
            if (!std::isfinite(bestArrival_) && batchSamples >= batchSize_ && timeBound_ < horizon_)
            {
                timeBound_ = std::min(horizon_, timeBound_ * timeBoundFactorIncrease_);
                batchSamples = 0;
            }
            if (goalTree_->size() == 0 ||
                static_cast<double>(goalRoots_) < static_cast<double>(goalTree_->size()) / goalStateSampleRatio_)
                if (sampleGoalRoot(ptc, goalTree_->size() == 0 ? 100 : 1) != nullptr)
                    ++batchSamples;
            if (goalTree_->size() == 0)
            {
                // The goal is not reachable within the bound (or blocked): widen it.
                batchSamples = batchSize_;
                continue;
            }
            // Every sample drawn counts towards the batch, also one outside the bound or in collision: a bound
            // too tight for any valid sample grows after a batch as well.
            ++batchSamples;
            if (!sampleConditional(target))
                continue;
            const bool grow = startSide;
            startSide = !startSide;
            const Tree &tree = grow ? startTree_ : goalTree_;
            const Tree &other = grow ? goalTree_ : startTree_;
            bool reached = false;
            Motion *from = nullptr;
            Motion *added = extend(tree, grow, target, reached, from);
            if (added == nullptr)
                continue;
            if (!grow)
                rewireGoalTree(added);
            // Connect: grow the other tree towards the new node until it reaches it or is trapped.
            for (bool trapped = false; !trapped && !ptc;)
            {
                Motion *joined = nullptr;
                Motion *step = extend(other, !grow, added->state, reached, joined);
                if (step == nullptr)
                    trapped = true;
                else if (reached)
                {
                    // The step's end is the new node itself: join the trees there, without the duplicate.
                    Motion *otherEnd = step->parent;
                    auto &siblings = otherEnd->children;
                    siblings.erase(std::remove(siblings.begin(), siblings.end(), step), siblings.end());
                    other->remove(step);
                    si_->freeState(step->state);
                    delete step;
                    connections_.emplace_back(grow ? added : otherEnd, grow ? otherEnd : added);
                    updateBest();
                    trapped = true;
                }
                else
                    ++batchSamples;
            }
            if (!grow && !connections_.empty())
                updateBest();
            // Optimal, or good enough for the objective (planScenario's threshold: any path for a first solution).
            if (std::isfinite(bestArrival_) &&
                (bestArrival_ <= minimumTime_ * (1.0 + 1e-9) ||
                 (pdef_->hasOptimizationObjective() &&
                  pdef_->getOptimizationObjective()->isSatisfied(ompl::base::Cost(bestArrival_)))))
                break;
        }
        si_->freeState(target);
        return std::isfinite(bestArrival_) ? ompl::base::PlannerStatus::EXACT_SOLUTION
                                           : ompl::base::PlannerStatus::TIMEOUT;
    }

    void STRRTstar::getPlannerData(ompl::base::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        std::vector<Motion *> motions;
        if (startTree_)
        {
            startTree_->list(motions);
            for (const Motion *m : motions)
                if (m->parent == nullptr)
                    data.addStartVertex(ompl::base::PlannerDataVertex(m->state, 1));
                else
                    data.addEdge(ompl::base::PlannerDataVertex(m->parent->state, 1), ompl::base::PlannerDataVertex(m->state, 1));
        }
        if (goalTree_)
        {
            goalTree_->list(motions);
            for (const Motion *m : motions)
                if (m->parent == nullptr)
                    data.addGoalVertex(ompl::base::PlannerDataVertex(m->state, 2));
                else
                    data.addEdge(ompl::base::PlannerDataVertex(m->state, 2), ompl::base::PlannerDataVertex(m->parent->state, 2));
        }
        for (const auto &c : connections_)
            data.addEdge(ompl::base::PlannerDataVertex(c.first->state, 1), ompl::base::PlannerDataVertex(c.second->state, 2));
    }
}  // namespace twinmcs
