// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace twinmcs
{
    /** One way in which a plan breaks FORMATS.md section 2. */
    struct Violation
    {
        /**
         * The instant of the violation, s: where the bisection found it (within its resolution), or the
         * time of the offending waypoint; 0 for violations of the plan as a whole (format, scenario, names).
         */
        double time{0.0};
        /** The name of the pair concerned (the first one, for two pairs); empty for the plan as a whole. */
        std::string pair;
        /** Human-readable text, e.g. "pair1 overlaps obstacles[3] at t=1.25". */
        std::string what;
    };

    /** Where a plan pair ends against its goal (PlanValidator::goalMisses()). */
    struct GoalMiss
    {
        /** The pair's name. */
        std::string pair;
        /** How far robot i's last centre is from its goal centre, px. */
        double robotI{0.0};
        /** How far robot j's last centre is from its goal centre, px. */
        double robotJ{0.0};
        /** The larger of the two, px: what goal_tolerance bounds. */
        double distance() const
        {
            return robotI > robotJ ? robotI : robotJ;
        }
    };

    /**
     * An independent check of a plan against its scenario (FORMATS.md section 2) at every instant, not only
     * at waypoints, for `twinmcs validate`.
     *
     * It is written apart from the planner's motion validator and uses another method, so that the two
     * do not share a mistake: where the planner advances conservatively on our own planar distances, this
     * validator asks FCL's boolean collide() about inflated shapes and bisects time. On an interval
     * [t0, t1] with half-length h and midpoint tm, no point of a pair moves farther from where it is at tm
     * than delta = h * (|dc/dt| + |dtheta/dt| * reach + |ds/dt| / 2) (c the stick centre, theta the heading,
     * s the centre distance, reach = max(s_max / 2 + r, hypot(s_max / 2, w / 2))); a moving obstacle adds
     * h * its maximum speed, and a second pair adds its own delta. The discs grown by delta and the stick
     * grown by 2 delta in length and width therefore contain everything the pair sweeps on the interval.
     * If they touch nothing at tm (FCL, with a further 1e-6 px of padding, as FCL's answer is not reliable at
     * exact contact), the interval is certified; otherwise it is halved, and each midpoint is also checked
     * with the exact shapes. An exact contact is an overlap; an interval whose delta falls below 1e-5 px
     * while the grown shapes still touch is reported as a clearance below 1e-5 px (touching counts as a
     * collision). World bounds are checked the same way on the grown shapes' bounding boxes, which must lie
     * strictly inside the bounds.
     *
     * Also checked: the format string and scenario name; pair names (each plan pair names a scenario pair, at
     * most once; exact and approximate plans hold every scenario pair); each pair's waypoints are finite,
     * start at t = 0 and strictly increase; the first waypoint is the pair's start within 1e-6 px; every
     * waypoint's centre distance is within stick.tolerance of stick.length (1e-9 px slack for rounding;
     * the distance is linear between waypoints); for exact plans, the last waypoint's robots are within
     * goal_tolerance of their goals; and no robot centre is faster than robot.max_speed (relative slack
     * 1e-9), by bisection on the analytic centre velocity with a bound on its rate of change.
     *
     * Pairs are simulated together on the union of their waypoint times, up to the last time of any pair;
     * a pair that has arrived stays at its last waypoint and is still an obstacle to the others. Nothing is
     * checked after the last waypoint time of the plan. A pair whose waypoints are malformed, whose name is
     * unknown or repeated, or whose centre distance breaks the stick tolerance is reported and left out of the
     * motion checks (the speed and contact checks). Each kind of violation is reported once per pair (and per
     * obstacle or other pair): the earliest one found.
     *
     * The work is bounded: every split of an interval by the speed and contact bisections takes one unit of
     * a budget (`workBudget`, by default kDefaultWorkBudget); the first test of each waypoint interval
     * against each obstacle piece, the bounds or another pair is free, so that budget does not depend on the
     * size of the plan or the scenario. A plan that stays within a hair of an obstacle or the bounds over a
     * long stretch needs about (stretch length / clearance) splits; when the budget is spent the validator
     * reports one violation "checking ... was stopped at t=...: the work budget of N interval splits is
     * spent ..." for the pair being checked and stops all checks, so the violations reported before it are
     * not a complete list. Such a plan is never accepted, only left unproven (`twinmcs validate` exits 1).
     *
     * validate() is const and thread-safe.
     */
    class PlanValidator
    {
    public:
        /**
         * The default work budget of one validate() call, interval splits (one split: up to two more tests, each
         * up to three FCL collide() calls or one speed evaluation). Plans from the planners need a few hundred
         * to some tens of thousands (58,000 for a Twin-MCS plan through narrow-gap); ten million take a few
         * seconds in a Release build.
         */
        static constexpr std::size_t kDefaultWorkBudget = 10000000;

        /**
         * Builds the FCL geometry of the scenario's obstacles (non-convex polygons are split into convex
         * pieces). `workBudget` bounds the interval splits of each validate() call (see the class comment).
         * @throws ModelError if a polygon obstacle cannot be decomposed, or if workBudget is 0.
         */
        explicit PlanValidator(const Scenario &scenario, std::size_t workBudget = kDefaultWorkBudget);
        ~PlanValidator();
        PlanValidator(const PlanValidator &) = delete;
        PlanValidator &operator=(const PlanValidator &) = delete;

        /** The scenario plans are checked against. */
        const Scenario &scenario() const
        {
            return scenario_;
        }

        /**
         * Every violation found in `plan`, sorted by time; empty for a valid plan. A plan with status
         * invalid_start, invalid_goal, timeout or error and no pairs has only its format checked.
         */
        std::vector<Violation> validate(const Plan &plan) const;

        /**
         * The pairs of `plan` that do not end at their goal, in plan order: those whose last waypoint has a
         * robot centre farther than goal_tolerance (with 1e-9 px of rounding slack) from its goal, the test
         * validate() applies to exact plans. Whatever the status: for an approximate plan this tells how far
         * each pair is from arriving. Pairs that the scenario does not have, and pairs without waypoints, are
         * left out (validate() reports them).
         */
        std::vector<GoalMiss> goalMisses(const Plan &plan) const;

    private:
        struct ObstacleGeometry;
        Scenario scenario_;
        std::size_t workBudget_;
        std::unique_ptr<const ObstacleGeometry> obstacles_;
    };
}  // namespace twinmcs
