// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/planners/StepEncoding.h>
#include <twinmcs/planners/StepFitness.h>

#include <ompl/base/Goal.h>
#include <ompl/base/SpaceInformation.h>

#include <vector>

namespace twinmcs
{
    /**
     * The step encoding of any space whose states have real coordinates (copyToReals / copyFromReals): the
     * decision is the coordinates within +-step_size each of the current ones, scaled so that the state-space
     * distance moved is step_size (full_step; less only where the goal is nearer) or at most step_size, then
     * put within bounds. The goal term is (moved + the goal's distanceGoal) over (the current goal distance +
     * 2 s); the obstacle term is the checker's clearance when it computes one.
     */
    class RealVectorEncoding : public StepEncoding
    {
    public:
        /**
         * @param si the problem's space information; @param goal its goal; @param goalState a goal state to
         *        head for (the habitat), or null; @param start the start state (sets the dimension);
         *        @param settings and @param fitness the planner's, which outlive the encoding.
         */
        RealVectorEncoding(ompl::base::SpaceInformationPtr si, ompl::base::GoalPtr goal,
                           const ompl::base::State *goalState, const ompl::base::State *start,
                           const StepSettings &settings, const StepFitness &fitness);

        const char *name() const override { return "generic real coordinates"; }
        unsigned int dimension() const override { return static_cast<unsigned int>(current_.size()); }
        void makeBox(const ompl::base::State *current, const ompl::base::State *previous,
                     StepProblem &problem) override;
        bool decode(const std::vector<double> &x, const ompl::base::State *current,
                    ompl::base::State *out) const override;
        double evaluate(const std::vector<double> &x, const ompl::base::State *current, ompl::base::State *scratch,
                        bool checkMotion, bool &decoded) const override;
        bool goalWithinStep(const ompl::base::State *current) const override;
        double progress(const ompl::base::State *state) const override;

    private:
        /** `out` = current + k (x - current) within bounds; @return the distance it moved. */
        double scaled(const std::vector<double> &x, const ompl::base::State *current, double k,
                      ompl::base::State *out) const;

        ompl::base::SpaceInformationPtr si_;
        ompl::base::GoalPtr goal_;
        const ompl::base::State *goalState_;
        const StepSettings &settings_;
        const StepFitness &fitness_;
        bool clearanceAvailable_;
        /** The current state's coordinates and its goal distance (set by makeBox()). */
        std::vector<double> current_;
        double currentGoalDistance_{0.0};
        bool nearGoal_{false};
        mutable std::vector<double> scratch_;
    };
}  // namespace twinmcs
