// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/planners/PlannerRegistry.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    /** What `twinmcs plan` asks for. */
    struct PlanRequest
    {
        /** A name from the registry. */
        std::string planner;
        /** Seed of OMPL's random generators (0 is mapped to a fixed non-zero seed). */
        std::uint64_t seed{1};
        /** Bound on the whole call's planning and simplification, s. */
        double timeLimit{10.0};
        /** Shorten the path of non-optimising planners (PathSimplifier, re-checked by the certified validator). */
        bool simplify{true};
        /** Planner parameters by name (any parameter the planner declares). */
        std::vector<std::pair<std::string, std::string>> params;
        /**
         * If > 0, the planner also stops after this many evaluations of its termination condition (about one
         * per iteration): a deterministic budget, so anytime planners give the same plan for the same seed.
         */
        unsigned long maxIterations{0};
    };

    /** What a plan is made among besides its scenario (prioritised planning plans one pair among the others). */
    struct PlanSurroundings
    {
        /** Other pairs moving along timed trajectories: obstacles to the scenario's pairs (ScenarioSetup). */
        std::vector<PairTrajectory> movingPairs;
        /** If set, the planner also stops when it returns true (an enclosing termination condition). */
        std::function<bool()> stop;
        /** If true, an optimising planner stops at its first exact path too (its objective is met by any path). */
        bool firstSolution{false};
        /** If true, the scenario is planned in space-time even if nothing moves (ScenarioSetup). */
        bool spaceTime{false};
    };

    /**
     * Sets declared parameters of `planner` (named `name` in messages) by name, in order.
     * @throws ompl::Exception naming the planner for a parameter it does not declare
     *         (listing the ones it does) or a value it refuses ("refused KEY=VALUE").
     */
    void applyPlannerParams(ompl::base::Planner &planner, const std::string &name,
                            const std::vector<std::pair<std::string, std::string>> &params);

    /**
     * Plans every pair of `scenario` with the requested planner and returns the plan with its metrics.
     * Planning outcomes (no path, invalid start, ...) are plan statuses, not exceptions.
     *
     * The same request gives the same plan (with maxIterations, for anytime planners too) in any process and
     * in any thread, also while other threads plan: every random generator of the plan takes its seed from
     * request.seed's stream (PlanSeeding), in the order of a plan made first in its process.
     *
     * @throws ompl::Exception for an unknown planner, an unknown parameter or a value the planner refuses,
     *         or a time limit that is not finite and positive.
     */
    Plan planScenario(const Scenario &scenario, const PlanRequest &request,
                      const PlannerRegistry &registry = PlannerRegistry::builtIn());

    /** As above, among `surroundings` (other moving pairs, an enclosing stop condition). */
    Plan planScenario(const Scenario &scenario, const PlanRequest &request, const PlannerRegistry &registry,
                      const PlanSurroundings &surroundings);
}  // namespace twinmcs
