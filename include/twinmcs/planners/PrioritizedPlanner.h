// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioPlanner.h>

#include <ompl/base/Planner.h>
#include <ompl/util/Time.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    /**
     * Prioritised planning (Erdmann & Lozano-Perez 1987; the start-avoiding variant is Cap et al.'s revised
     * prioritised planning, 2015), registered as `prioritized:<planner>` for every planner that supports moving
     * obstacles: the pairs are planned one at a time, in an order, each alone in space-time with its inner
     * planner (planScenario on the one-pair scenario), against the static and moving obstacles, the pairs
     * planned before it along their timed plans (then parked at their goals for ever) and, with avoid_starts,
     * the pairs still to plan parked at their starts. A pair's goal counts as reached only once no earlier pair
     * will pass over it again (ScenarioSetup::goalFreeFrom). When a pair fails, it moves to the front of the
     * order and planning restarts, until max_reorders re-orderings or the termination condition.
     *
     * Incomplete: an order may fail where a joint plan exists, and so may every order (docs/prioritized.md).
     * The result is one Plan with every pair (plan()); solve() needs setScenario() first, which planScenario
     * calls. The inner planner's parameters are declared here too, under their own names, and passed on.
     */
    class PrioritizedPlanner : public ompl::base::Planner
    {
    public:
        /**
         * @param si the joint space of the scenario (parameters are checked against a probe inner planner on
         *        it); @param inner the registered planner each pair is planned with (must support moving
         *        obstacles). @throws ompl::Exception if inner does not.
         */
        PrioritizedPlanner(const ompl::base::SpaceInformationPtr &si, PlannerInfo inner);
        ~PrioritizedPlanner() override;

        /**
         * "auto" (default): pairs whose goals lie on fewer other pairs' straight routes first, longest route first
         * among equals; "given": the scenario's order; or every pair's name once, comma-separated.
         * @throws ompl::Exception for an empty text. Names are checked against the scenario in solve().
         */
        void setOrder(const std::string &order);
        /** The order parameter. */
        const std::string &getOrder() const { return order_; }

        /** How many times the order may change after a pair failed (0: plan one order only). */
        void setMaxReorders(unsigned int reorders);
        /** The re-ordering budget. */
        unsigned int getMaxReorders() const { return maxReorders_; }

        /** True (default): the pairs not yet planned are obstacles at their starts for the pairs before them. */
        void setAvoidStarts(bool avoid) { avoidStarts_ = avoid; }
        /** See setAvoidStarts(). */
        bool getAvoidStarts() const { return avoidStarts_; }

        /**
         * False (default): an optimising inner planner (strrtstar) stops at each pair's first path; true: it
         * improves each pair's path for the pair's whole share of the time.
         */
        void setOptimizePairs(bool optimize) { optimizePairs_ = optimize; }
        /** See setOptimizePairs(). */
        bool getOptimizePairs() const { return optimizePairs_; }

        /**
         * The problem: the scenario and the request (seed, simplify, time limit; the per-pair plans take their
         * seeds from request.seed, their time from what is left). Called by planScenario.
         */
        void setScenario(const Scenario &scenario, const PlanRequest &request,
                         const PlannerRegistry &registry = PlannerRegistry::builtIn());

        /**
         * Plans the pairs (see the class comment). EXACT_SOLUTION if every pair reached its goal; otherwise
         * APPROXIMATE_SOLUTION with the most pairs planned and the others parked at their starts (with
         * avoid_starts), or TIMEOUT. ABORT without setScenario().
         */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** Forgets the plan, the last order and the progress counters; the scenario and the parameters stay. */
        void clear() override;
        /** The start and the goal vertices of the joint space (the per-pair plans are in plan()). */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** The plan of the last solve() (status error before). */
        const Plan &plan() const { return plan_; }
        /** The pair indices in the order of the last attempt. */
        const std::vector<std::size_t> &lastOrder() const { return lastOrder_; }
        /** Attempts (orders) tried by the last solve(). */
        unsigned int attempts() const { return attempts_; }

        /** The "auto" order of a scenario's pairs (see setOrder()). */
        static std::vector<std::size_t> heuristicOrder(const Scenario &scenario);

    private:
        /** The initial order for `scenario`. @throws ompl::Exception for unknown or missing pair names. */
        std::vector<std::size_t> initialOrder(const Scenario &scenario) const;
        /** Plans the pairs in `order`; the index in `order` of the first pair that failed, or order.size(). */
        std::size_t planInOrder(const std::vector<std::size_t> &order, const ompl::base::PlannerTerminationCondition &ptc,
                                std::vector<std::optional<PlanPair>> &planned, Plan &failure);
        /** Declares the inner planner's parameters as this planner's. */
        void forwardInnerParameters();

        PlannerInfo inner_;
        ompl::base::PlannerPtr probe_;
        std::vector<std::pair<std::string, std::string>> innerParams_;
        std::string order_{"auto"};
        unsigned int maxReorders_{50};
        bool avoidStarts_{true};
        bool optimizePairs_{false};
        std::optional<Scenario> scenario_;
        PlanRequest request_;
        const PlannerRegistry *registry_{nullptr};
        Plan plan_;
        std::vector<std::size_t> lastOrder_;
        unsigned int attempts_{0};
        unsigned int pairsPlanned_{0};
        ompl::time::point started_;
    };
}  // namespace twinmcs
