// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/PlannerConfig.h>

#include <twinmcs/planners/RejectionPathLengthObjective.h>
#include <twinmcs/planners/ScenarioPlanner.h>

#include <ompl/util/Exception.h>

#include <exception>
#include <memory>

namespace twinmcs
{
    PlannerConfig makePlannerConfig(const ScenarioSetup &setup, const PlannerInfo &info,
                                    const std::vector<std::pair<std::string, std::string>> &params)
    {
        const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();
        const ompl::base::PlannerPtr planner = info.make(si);
        applyPlannerParams(*planner, info.name, params);
        // Set up as planScenario does, so that parameters the planner derives in setup() (e.g. a range of 0
        // meaning "choose one") show the values the runs use.
        try
        {
            const ompl::base::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
            auto objective = std::make_shared<RejectionPathLengthObjective>(si);
            if (!info.optimizing)
                objective->setCostThreshold(objective->infiniteCost());
            pdef->setOptimizationObjective(objective);
            planner->setProblemDefinition(pdef);
            planner->setup();
        }
        catch (const std::exception &)
        {
            // Described by its values before setup; the runs will report the planner's own failure.
        }

        PlannerConfig config;
        config.scenario = setup.scenario().name();
        config.planner = info.name;
        planner->params().getParams(config.params);
        si->params().getParams(config.params);
        config.countsFitnessEvaluations = planner->getPlannerProgressProperties().count("fitness evaluations INTEGER") > 0;
        return config;
    }
}  // namespace twinmcs
