// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/ImperialistFireflySearch.h>
#include <twinmcs/planners/StepwisePlanner.h>

#include <memory>

namespace twinmcs
{
    /**
     * The ICFA competitor of B. Sahu, P. K. Das and M. R. Kabat, "Multi-robot cooperation and path planning
     * using modified cuckoo search": the same step-wise planning and fitness as TwinMCS (StepwisePlanner,
     * StepFitness), with each step chosen by the imperialist competitive firefly algorithm
     * (ImperialistFireflySearch: A. K. Sadhu, P. Rakshit and A. Konar, "A modified imperialist competitive
     * algorithm for multi-robot stick-carrying application", Robotics and Autonomous Systems 76, 2016; on
     * E. Atashpaz-Gargari and C. Lucas, "Imperialist competitive algorithm", IEEE CEC 2007,
     * doi 10.1109/CEC.2007.4425083, and X.-S. Yang's firefly algorithm, SAGA 2009,
     * doi 10.1007/978-3-642-04944-6_14). OMPL name "ICFA".
     *
     * Parameters: those of StepwisePlanner, and population (N, countries), imperialists (N_imp),
     * max_iterations, beta0, beta_min, gamma, randomization (a_FA), random_walk ("position": a_FA (rand - 0.5)
     * |u - u_imp|, the paper's position-dependent walk; "fixed": a_FA (rand - 0.5)), revolution_probability,
     * revolution_scale (sigma / (upper - lower)), revolution_fraction (of the variables), colony_cost_weight
     * (xi) and power_exponent (a); ImperialistFireflySearch gives their meaning, ranges and defaults. The
     * firefly move works in box-normalised coordinates, so nothing depends on the step size.
     */
    class ImperialistFireflyPlanner : public StepwisePlanner
    {
    public:
        /** @throws ompl::Exception if si is null. */
        explicit ImperialistFireflyPlanner(const ompl::base::SpaceInformationPtr &si);
        ~ImperialistFireflyPlanner() override = default;

        ///@{
        /**
         * The imperialist competitive firefly search the planner uses, whose parameters the planner declares (its table,
         * ImperialistFireflySearch::declareParameters): by name through params(), or typed here.
         */
        const ImperialistFireflySearch &optimizer() const { return *icfa_; }
        ImperialistFireflySearch &optimizer() { return *icfa_; }
        ///@}

    private:
        std::shared_ptr<ImperialistFireflySearch> icfa_;
    };

    using ImperialistFireflyPlannerPtr = std::shared_ptr<ImperialistFireflyPlanner>;
}  // namespace twinmcs
