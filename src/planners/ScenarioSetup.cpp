// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/metrics/PathMetrics.h>
#include <twinmcs/model/Version.h>
#include <twinmcs/planners/PlanSeeding.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/state_spaces/MultiPairStateSpace.h>
#include <twinmcs/state_spaces/SpaceTimeGoalRegion.h>
#include <twinmcs/state_spaces/SpaceTimePairStateSpace.h>
#include <twinmcs/state_spaces/StickPairStateSpace.h>
#include <twinmcs/validity/CertifiedMotionValidator.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <utility>

namespace twinmcs
{
    namespace
    {
        double horizonOf(const Scenario &scenario, const CollisionWorld &world, bool spaceTime)
        {
            if (!world.hasMovingObstacles() && !spaceTime)
                return 0.0;
            double latestEnd = 0.0;
            for (const PairTrajectory &other : world.movingPairs())
                latestEnd = std::max(latestEnd, other.endTime());
            double longest = 0.0;
            for (const PairSpec &pair : scenario.pairs())
                longest = std::max(longest, PairTrajectory::minimumDuration(PairPose::fromPlacement(pair.start()),
                                                                            PairPose::fromPlacement(pair.goal()),
                                                                            scenario.robot().maxSpeed()));
            return 30.0 + 6.0 * longest + latestEnd;
        }

        ompl::base::StateSpacePtr makePairSpace(const Scenario &scenario, const CollisionWorld &world)
        {
            const StickSpec &stick = scenario.stick();
            const double reach = world.pairGeometry().reach(stick.maxSeparation());
            const WorldBounds &b = scenario.bounds();
            if (scenario.pairs().size() == 1)
            {
                auto space = std::make_shared<StickPairStateSpace>(stick.length(), stick.tolerance(), reach);
                space->setCenterBounds(b.xmin(), b.ymin(), b.xmax(), b.ymax());
                return space;
            }
            auto space = std::make_shared<MultiPairStateSpace>(static_cast<unsigned int>(scenario.pairs().size()),
                                                               stick.length(), stick.tolerance(), reach);
            space->setCenterBounds(b.xmin(), b.ymin(), b.xmax(), b.ymax());
            return space;
        }

        ompl::base::StateSpacePtr makeSpace(const Scenario &scenario, const CollisionWorld &world, double horizon)
        {
            ompl::base::StateSpacePtr pairs = makePairSpace(scenario, world);
            if (horizon <= 0.0)
                return pairs;
            return std::make_shared<SpaceTimePairStateSpace>(pairs, scenario.robot().maxSpeed(), horizon);
        }

        // True if a turns by about half a turn to b: written as robot placements, whose headings are
        // recomputed with rounding, the shorter arc could then come out the other way round than the one
        // the motion was certified on (OMPL's, on the state's own headings).
        bool isHalfTurn(const PairPose &a, const PairPose &b)
        {
            constexpr double kPi = boost::math::constants::pi<double>();
            return std::abs(PairTrajectory::headingDelta(a.heading, b.heading)) > kPi - 1e-6;
        }
    }  // namespace

    ScenarioSetup::ScenarioSetup(const Scenario &scenario, std::vector<PairTrajectory> movingPairs, bool spaceTime)
      : scenario_(scenario)
      , world_(std::make_shared<CollisionWorld>(scenario.bounds(), scenario.obstacles(),
                                                PairGeometry(scenario.robot().radius(), scenario.stick().width()),
                                                std::move(movingPairs)))
      , horizon_(horizonOf(scenario_, *world_, spaceTime))
      , space_(makeSpace(scenario_, *world_, horizon_))
      , si_(std::make_shared<ompl::base::SpaceInformation>(space_))
      , view_(space_)
    {
        // Samplers allocated while a plan runs (OMPL's planners allocate theirs in solve()) take the plan's seeds.
        space_->setStateSamplerAllocator([](const ompl::base::StateSpace *space) {
            ompl::base::StateSamplerPtr sampler;
            PlanSeeding::seeded([&] { sampler = space->allocDefaultStateSampler(); });
            return sampler;
        });
        si_->setStateValidityChecker(std::make_shared<PairValidityChecker>(si_, world_));
        si_->setMotionValidator(std::make_shared<CertifiedMotionValidator>(si_));
        // Setting up samples the space (OMPL's sanity checks): with the seeds of the plan running, if any.
        PlanSeeding::seeded([this] { si_->setup(); });
        if (auto *spaceTime = dynamic_cast<SpaceTimePairStateSpace *>(space_.get()))
            spaceTime->setOrigin(SpaceTimePairStateSpace::pairState(startState().get()));
        for (const PairSpec &pair : scenario_.pairs())
            goalFreeFrom_ = std::max(goalFreeFrom_, world_->movingPairsClearFrom(
                                                        PairPose::fromPlacement(pair.goal()),
                                                        PairValidityChecker::kDefaultSafetyMargin + scenario_.goalTolerance()));
    }

    ompl::base::ScopedState<> ScenarioSetup::jointState(bool start) const
    {
        ompl::base::ScopedState<> state(si_);
        PairStateView::Poses poses;
        for (std::size_t k = 0; k < scenario_.pairs().size(); ++k)
        {
            const PairSpec &pair = scenario_.pairs()[k];
            poses[k] = PairPose::fromPlacement(start ? pair.start() : pair.goal());
        }
        view_.write(poses, state.get());
        view_.setTime(state.get(), 0.0);
        return state;
    }

    ompl::base::ScopedState<> ScenarioSetup::startState() const
    {
        return jointState(true);
    }

    ompl::base::ScopedState<> ScenarioSetup::goalState() const
    {
        return jointState(false);
    }

    ompl::base::ProblemDefinitionPtr ScenarioSetup::makeProblemDefinition() const
    {
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si_);
        if (!timed())
        {
            pdef->setStartAndGoalStates(startState(), goalState(), scenario_.goalTolerance());
            return pdef;
        }
        pdef->addStartState(startState());
        auto goal = std::make_shared<SpaceTimeGoalRegion>(si_, SpaceTimePairStateSpace::pairState(goalState().get()),
                                                          scenario_.goalTolerance());
        // A goal that a moving pair parks on is never reached: later than every state.
        goal->setEarliestTime(std::min(goalFreeFrom_, horizon_ + 1.0));
        pdef->setGoal(goal);
        return pdef;
    }

    std::string ScenarioSetup::describeInvalidEndpoint(bool start) const
    {
        const double margin = PairValidityChecker::kDefaultSafetyMargin;
        const char *which = start ? "start" : "goal";
        const auto &pairs = scenario_.pairs();
        std::vector<PairPose> poses;
        for (const PairSpec &p : pairs)
            poses.push_back(PairPose::fromPlacement(start ? p.start() : p.goal()));
        std::string why;
        auto add = [&why](const std::string &text) { why += (why.empty() ? "" : "; ") + text; };
        for (std::size_t k = 0; k < pairs.size(); ++k)
        {
            const std::string name = "pair '" + pairs[k].name() + "' " + which;
            if (world_->boundsClearance(poses[k]) <= margin)
                add(name + " is not inside the world bounds");
            else if ((start ? world_->obstacleClearance(poses[k], 0.0) : world_->staticObstacleClearance(poses[k])) <=
                     margin)
                add(name + (start ? " overlaps or touches an obstacle" : " overlaps or touches a static obstacle"));
            for (std::size_t m = k + 1; m < pairs.size(); ++m)
                if (world_->pairClearance(poses[k], poses[m]) <= margin)
                    add(name + " overlaps or touches pair '" + pairs[m].name() + "'");
        }
        return why;
    }

    bool ScenarioSetup::reachesGoal(const ompl::base::State *state) const
    {
        PairStateView::Poses poses;
        view_.read(state, poses);
        for (std::size_t k = 0; k < scenario_.pairs().size(); ++k)
        {
            const PairPlacement &goal = scenario_.pairs()[k].goal();
            if ((poses[k].robotI() - goal.i).norm() > scenario_.goalTolerance() ||
                (poses[k].robotJ() - goal.j).norm() > scenario_.goalTolerance())
                return false;
        }
        return true;
    }

    std::vector<PlanPair> ScenarioSetup::toPlanPairs(const ompl::geometric::PathGeometric &path) const
    {
        const std::size_t n = scenario_.pairs().size();
        std::vector<PlanPair> pairs(n);
        for (std::size_t k = 0; k < n; ++k)
            pairs[k].name = scenario_.pairs()[k].name();
        const double maxSpeed = scenario_.robot().maxSpeed();
        PairStateView::Poses previous, current, middle;
        const auto write = [&](double time, const PairStateView::Poses &poses) {
            for (std::size_t k = 0; k < n; ++k)
            {
                const Vec2 i = poses[k].robotI(), j = poses[k].robotJ();
                pairs[k].waypoints.push_back({time, i.x(), i.y(), j.x(), j.y()});
            }
        };
        double t = 0.0;
        for (std::size_t s = 0; s < path.getStateCount(); ++s)
        {
            view_.read(path.getState(s), current);
            if (s > 0)
            {
                // Space-time states carry their times (a wait keeps the pose and moves on in time); static
                // paths are timed at the speed limit.
                double duration = timed() ? view_.time(path.getState(s)) - t : 0.0;
                bool halfTurn = false;
                for (std::size_t k = 0; k < n; ++k)
                {
                    if (!timed())
                        duration = std::max(duration, PairTrajectory::minimumDuration(previous[k], current[k], maxSpeed));
                    halfTurn = halfTurn || isHalfTurn(previous[k], current[k]);
                }
                if (duration <= 0.0)
                {
                    // Space-time paths go forward in time (every motion is certified so): a state at or before
                    // the previous one would leave an uncertified segment.
                    if (timed())
                        throw ompl::Exception("ScenarioSetup", "a space-time path goes back in time at state " +
                                                                   std::to_string(s));
                    continue;
                }
                // A half turn gets the waypoint halfway along the motion, which pins the way round.
                if (halfTurn)
                {
                    for (std::size_t k = 0; k < n; ++k)
                        middle[k] = PairTrajectory::interpolate(previous[k], current[k], 0.5);
                    write(t + 0.5 * duration, middle);
                }
                t += duration;
            }
            write(t, current);
            previous = current;
        }
        return pairs;
    }

    void ScenarioSetup::addMetrics(const Scenario &scenario, Plan &plan)
    {
        for (const PlanPair &pair : plan.pairs)
        {
            const auto spec = std::find_if(scenario.pairs().begin(), scenario.pairs().end(),
                                           [&](const PairSpec &p) { return p.name() == pair.name; });
            if (spec == scenario.pairs().end() || pair.waypoints.empty())
                continue;
            const PairMetrics m = computePairMetrics(PairTrajectory(pair.waypoints),
                                                     PairPose::fromPlacement(spec->goal()).center);
            plan.metrics[pair.name] = {{"path_length", m.pathLength},
                                       {"steps", static_cast<double>(m.steps)},
                                       {"turns", static_cast<double>(m.turns)},
                                       {"turns_10", static_cast<double>(m.turns10)},
                                       {"turns_15", static_cast<double>(m.turns15)},
                                       {"deviation", m.deviation},
                                       {"mean_perpendicular_deviation", m.meanPerpendicularDeviation},
                                       {"performance", m.performance}};
        }
    }

    Plan ScenarioSetup::makePlan(const ompl::geometric::PathGeometric &path, const std::string &planner,
                                 std::uint64_t seed, double planningTime) const
    {
        Plan plan;
        plan.version = version();
        plan.scenario = scenario_.name();
        plan.planner = planner;
        plan.seed = seed;
        plan.status = path.getStateCount() > 0 && reachesGoal(path.getState(path.getStateCount() - 1)) ? PlanStatus::Exact
                                                                                          : PlanStatus::Approximate;
        plan.planningTime = planningTime;
        plan.pairs = toPlanPairs(path);
        addMetrics(plan);
        return plan;
    }
}  // namespace twinmcs
