// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/ShortestDistancePlanner.h>
#include <twinmcs/planners/PairEncoding.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace twinmcs
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();

        // |b - a| on the circle, rad in [0, pi].
        double headingError(double a, double b)
        {
            const double d = std::fmod(std::abs(b - a), 2.0 * kPi);
            return d > kPi ? 2.0 * kPi - d : d;
        }
    }  // namespace

    ShortestDistancePlanner::ShortestDistancePlanner(const ompl::base::SpaceInformationPtr &si)
      : StepwisePlanner(si, "SDA", "shortest distance enumeration"), rotationStep_(5.0 * kPi / 180.0)
    {
        declareParam<unsigned int>("headings", this, &ShortestDistancePlanner::setHeadingCount,
                                   &ShortestDistancePlanner::getHeadingCount, "4:1:720");
        declareParam<unsigned int>("rotations", this, &ShortestDistancePlanner::setRotationCount,
                                   &ShortestDistancePlanner::getRotationCount, "0:1:20");
        declareParam<double>("rotation_step", this, &ShortestDistancePlanner::setRotationStep,
                             &ShortestDistancePlanner::getRotationStep, "0.01:0.01:1.57");
        declareParam<double>("rectangle_margin", this, &ShortestDistancePlanner::setRectangleMargin,
                             &ShortestDistancePlanner::getRectangleMargin, "0.:0.5:100.");
        declareParam<double>("heading_weight", this, &ShortestDistancePlanner::setHeadingWeight,
                             &ShortestDistancePlanner::getHeadingWeight, "0.:0.1:10.");
    }

    ShortestDistancePlanner::~ShortestDistancePlanner()
    {
        freeScratch();
    }

    void ShortestDistancePlanner::freeScratch()
    {
        if (scratch_ != nullptr)
            si_->freeState(scratch_);
        scratch_ = nullptr;
    }

    void ShortestDistancePlanner::clear()
    {
        StepwisePlanner::clear();
        freeScratch();
        detour_.reset();
        detourWorld_ = nullptr;
        ranked_.clear();
    }

    void ShortestDistancePlanner::setHeadingCount(unsigned int count)
    {
        if (count < 4)
            throw ompl::Exception(getName(), "headings must be >= 4, got " + std::to_string(count));
        headingCount_ = count;
    }

    void ShortestDistancePlanner::setRotationCount(unsigned int count)
    {
        if (count > 20)
            throw ompl::Exception(getName(), "rotations must be <= 20, got " + std::to_string(count));
        rotationCount_ = count;
    }

    void ShortestDistancePlanner::setRotationStep(double step)
    {
        if (!(step > 0.0 && step <= 0.5 * kPi))
            throw ompl::Exception(getName(), "rotation_step must be in (0, pi/2] rad, got " + std::to_string(step));
        rotationStep_ = step;
    }

    void ShortestDistancePlanner::setRectangleMargin(double margin)
    {
        if (!std::isfinite(margin) || margin < 0.0)
            throw ompl::Exception(getName(), "rectangle_margin must be finite and >= 0, got " + std::to_string(margin));
        rectangleMargin_ = margin;
    }

    void ShortestDistancePlanner::setHeadingWeight(double weight)
    {
        if (!std::isfinite(weight) || weight < 0.0)
            throw ompl::Exception(getName(), "heading_weight must be finite and >= 0, got " + std::to_string(weight));
        headingWeight_ = weight;
    }

    double ShortestDistancePlanner::score(std::size_t k, const PairPose &pose) const
    {
        // The guided goal term (goal_term = guide) replaces the detour model and the heading term: the
        // cost-to-go already knows the obstacles and the stick's heading.
        const double guided = pairs()->guideCost(k, pose);
        if (std::isfinite(guided))
            return guided;
        const PairPose &goal = pairs()->goalPose(k);
        return detour_->remainingDistance(pose.center, goal.center) +
               headingWeight_ * reach_ * headingError(pose.heading, goal.heading);
    }

    bool ShortestDistancePlanner::pairClear(std::size_t k, const PairPose &pose, const PairStateView::Poses &others,
                                            double t) const
    {
        const CollisionWorld &world = pairs()->checker().world();
        const double margin = pairs()->checker().safetyMargin();
        if (world.clearance(pose, t, 2.0 * margin) <= margin)
            return false;
        // Among moving obstacles, a pose nearer to a moving obstacle than it can travel in one step is a trap:
        // the pair might not even be able to wait there (SDA's own model has no time; this is our reading).
        if (world.hasMovingObstacles())
        {
            const double reach = world.maxObstacleSpeed() * getStepSize() / pairs()->maxSpeed() + margin;
            const double any = world.obstacleClearance(pose, t, 2.0 * reach);
            if (any <= reach && any < world.staticObstacleClearance(pose, 2.0 * reach))
                return false;
        }
        for (std::size_t m = 0; m < pairs()->view().pairCount(); ++m)
            if (m != k && world.pairClearance(pose, others[m], 2.0 * margin) <= margin)
                return false;
        return true;
    }

    void ShortestDistancePlanner::rankCandidates(std::size_t k, const ompl::base::State *current, const PairPose &from,
                                                 PairStateView::Poses &poses, ompl::base::State *scratch,
                                                 const ompl::base::PlannerTerminationCondition &ptc)
    {
        std::vector<Candidate> &ranked = ranked_[k];
        ranked.clear();
        const Vec2 toGoal = pairs()->goalPose(k).center - from.center;
        const double straight = toGoal.squaredNorm() > 0.0 ? std::atan2(toGoal.y(), toGoal.x()) : from.heading;
        const double half = 0.5 * from.separation;
        const int rotations = static_cast<int>(rotationCount_);
        unsigned long checked = 0;
        std::size_t index = 0;
        for (unsigned int m = 0; m < headingCount_ && !ptc; ++m)
        {
            const double direction = straight + 2.0 * kPi * m / headingCount_;
            const Vec2 center = from.center + Vec2(std::cos(direction), std::sin(direction));
            for (int r = -rotations; r <= rotations; ++r, ++index)
            {
                const double heading = from.heading + r * rotationStep_;
                const Vec2 axis(std::cos(heading), std::sin(heading));
                PairPose pose;
                if (!pairs()->proposeMove(from, center - half * axis, center + half * axis, pose))
                    continue;
                // Pair k's own clearance one step later: from the obstacles then, the bounds, and the other pairs
                // (the earlier ones at their chosen poses, the later ones where they are).
                poses[k] = pose;
                pairs()->view().write(poses, scratch);
                pairs()->timeStep(current, scratch);
                ++checked;
                if (pairClear(k, pose, poses, pairs()->view().time(scratch)))
                    ranked.push_back({score(k, pose), index, pose});
            }
        }
        poses[k] = from;
        countEvaluations(checked);
        std::sort(ranked.begin(), ranked.end(), [](const Candidate &a, const Candidate &b) {
            return a.score < b.score || (a.score == b.score && a.index < b.index);
        });
    }

    bool ShortestDistancePlanner::jointMove(const ompl::base::State *current, const PairStateView::Poses &chosen,
                                            ompl::base::State *next) const
    {
        const PairStateView &view = pairs()->view();
        view.write(chosen, next);
        view.setTime(next, view.time(current));
        if (!(si_->distance(current, next) > 0.0))
            return false;
        pairs()->timeStep(current, next);
        return si_->isValid(next) && si_->checkMotion(current, next);
    }

    bool ShortestDistancePlanner::takeStep(const ompl::base::State *current, StepProblem & /*problem*/,
                                           ompl::base::State *next, const ompl::base::PlannerTerminationCondition &ptc)
    {
        const PairStateView &view = pairs()->view();
        const CollisionWorld &world = pairs()->checker().world();
        const std::size_t n = view.pairCount();
        if (scratch_ == nullptr)
            scratch_ = si_->allocState();
        if (detourWorld_ != &world || world.hasMovingObstacles())
        {
            // Among moving obstacles the rectangles are rebuilt where the obstacles will be after this step.
            reach_ = world.pairGeometry().reach(view.maxSeparation());
            si_->copyState(scratch_, current);
            pairs()->timeStep(current, scratch_);
            detour_.emplace(world, reach_ + rectangleMargin_, view.time(scratch_));
            detourWorld_ = &world;
            ranked_.resize(n);
            for (auto &ranked : ranked_)
                ranked.reserve(static_cast<std::size_t>(headingCount_) * (2 * rotationCount_ + 1));
        }
        PairStateView::Poses from, chosen;
        view.read(current, from);
        chosen = from;
        // Pairs in priority order, each ranking its moves with the earlier pairs at their chosen poses; the
        // best move of every pair is tried first.
        for (std::size_t k = 0; k < n && !ptc; ++k)
        {
            ranked_[k].clear();
            if (pairs()->arrived(k))
            {
                chosen[k] = pairs()->goalPose(k);
                continue;
            }
            rankCandidates(k, current, from[k], chosen, scratch_, ptc);
            if (!ranked_[k].empty())
                chosen[k] = ranked_[k].front().pose;
        }
        if (ptc)
            return false;
        if (jointMove(current, chosen, next))
            return true;
        // Refused: from the lowest priority up, a pair tries its next-best moves (the others at their choices),
        // and waits if none is accepted.
        for (std::size_t k = n; k-- > 0;)
        {
            const std::vector<Candidate> &ranked = ranked_[k];
            for (std::size_t c = 1; c < ranked.size() && !ptc; ++c)
            {
                chosen[k] = ranked[c].pose;
                if (jointMove(current, chosen, next))
                    return true;
            }
            chosen[k] = from[k];
            if (ptc || jointMove(current, chosen, next))
                return !ptc;
        }
        return false;
    }
}  // namespace twinmcs
