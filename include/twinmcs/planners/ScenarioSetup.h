// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/collision/CollisionWorld.h>
#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/validity/PairStateView.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * A scenario made ready for OMPL: its collision world, the state space (a StickPairStateSpace for one
     * pair, a MultiPairStateSpace for several, planned jointly; among moving obstacles a
     * SpaceTimePairStateSpace over it, with time in [0, horizon()]), space information with the exact
     * PairValidityChecker and the CertifiedMotionValidator, and the start and goal.
     */
    class ScenarioSetup
    {
    public:
        /**
         * @param scenario the world and its pairs; planned in space-time if it has moving obstacles.
         * @param movingPairs other pairs moving along timed trajectories, obstacles to this scenario's pairs
         *        (CollisionWorld; prioritised planning). With any, the scenario is planned in space-time as if an
         *        obstacle moved, the horizon grows by the latest end of a trajectory, and a goal counts as reached
         *        only from goalFreeFrom() on.
         * @param spaceTime plan in space-time even if nothing moves (prioritised planning's pairs, for planners
         *        that need time, such as strrtstar).
         * @throws ModelError if an obstacle cannot be decomposed; ompl::Exception on more pairs than supported.
         */
        explicit ScenarioSetup(const Scenario &scenario, std::vector<PairTrajectory> movingPairs = {},
                               bool spaceTime = false);

        /** The scenario (a copy). */
        const Scenario &scenario() const { return scenario_; }
        /** Its collision world. */
        const std::shared_ptr<const CollisionWorld> &world() const { return world_; }
        /** The space information, set up with the validity checker and motion validator. */
        const ompl::base::SpaceInformationPtr &spaceInformation() const { return si_; }
        /** Reads the pairs' poses (and time) out of a state of the space. */
        const PairStateView &view() const { return view_; }
        /** True if the scenario has moving obstacles: states then carry time (SpaceTimePairStateSpace). */
        bool timed() const { return view_.timed(); }
        /**
         * The latest time a space-time plan may reach (s): 30 s plus 6 times the longest time any pair needs
         * to go straight from start to goal at robot.max_speed. 0 for a static scenario.
         */
        double horizon() const { return horizon_; }
        /**
         * The earliest time (s) from which the moving pairs stay clear, for ever, of every pose within
         * goal_tolerance of the goal of every pair (CollisionWorld::movingPairsClearFrom with the safety margin
         * plus goal_tolerance): a pair that parks at its goal earlier could be run over. 0 without moving pairs;
         * +infinity if one parks too close to a goal.
         */
        double goalFreeFrom() const { return goalFreeFrom_; }

        /**
         * A problem definition with the start state (at t = 0) and the goal: a GoalState at the scenario's goal
         * (static) or a SpaceTimeGoalRegion at it (moving obstacles: reached at any time from goalFreeFrom()
         * on), with threshold
         * goal_tolerance. The pair-space distance bounds each robot's displacement, so any state within the
         * threshold has both robots of every pair within goal_tolerance of their goals.
         */
        ompl::base::ProblemDefinitionPtr makeProblemDefinition() const;

        /** The joint start state of all pairs (at t = 0 when timed). */
        ompl::base::ScopedState<> startState() const;
        /** The joint goal state of all pairs (at t = 0 when timed: a goal is reached at any time). */
        ompl::base::ScopedState<> goalState() const;

        /**
         * Why the start (or goal) joint state is invalid, naming the pair(s): out of the bounds, overlapping an
         * obstacle or another pair, or closer than the safety margin; empty if it is valid. The start is
         * checked against the obstacles at t = 0; the goal, which may be reached at any time, against the
         * static obstacles.
         */
        std::string describeInvalidEndpoint(bool start) const;

        /** True if both robots of every pair are within goal_tolerance of their goals at `state`. */
        bool reachesGoal(const ompl::base::State *state) const;

        /**
         * The path as plan pairs (FORMATS.md section 2): one waypoint per path state, timed so that no robot
         * centre exceeds robot.max_speed (see docs/architecture.md for the bound), segments where nothing
         * moves dropped. A segment in which a pair turns by (about) half a turn also gets the waypoint
         * halfway along it, so that the plan turns the same way round as the motion that was certified.
         */
        std::vector<PlanPair> toPlanPairs(const ompl::geometric::PathGeometric &path) const;

        /** Fills plan.metrics from plan.pairs (path_length, steps, turns and the extended figures). */
        void addMetrics(Plan &plan) const { addMetrics(scenario_, plan); }
        /** As above, for the pairs of `scenario`. */
        static void addMetrics(const Scenario &scenario, Plan &plan);

        /**
         * The plan of a solution path: this scenario's name, `planner`, `seed`, status exact if the path's
         * last state reaches the goal (reachesGoal()) and approximate otherwise, the timed waypoints of
         * toPlanPairs(), the metrics of addMetrics(), `planningTime` (s), and this library's version()
         * as Plan::version.
         */
        Plan makePlan(const ompl::geometric::PathGeometric &path, const std::string &planner, std::uint64_t seed,
                      double planningTime) const;

    private:
        /** The joint start (start = true) or goal state. */
        ompl::base::ScopedState<> jointState(bool start) const;

        Scenario scenario_;
        std::shared_ptr<const CollisionWorld> world_;
        double horizon_{0.0};
        double goalFreeFrom_{0.0};
        ompl::base::StateSpacePtr space_;
        ompl::base::SpaceInformationPtr si_;
        PairStateView view_;
    };
}  // namespace twinmcs
