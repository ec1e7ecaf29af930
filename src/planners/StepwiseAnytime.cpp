// SPDX-License-Identifier: BSD-3-Clause
// StepwisePlanner: reporting solutions and the anytime improvement of the exact path (PathImprover;
// docs/algorithms.md, "Anytime improvement").
#include <twinmcs/planners/PairEncoding.h>
#include <twinmcs/planners/PathImprover.h>
#include <twinmcs/planners/StepwisePlanner.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>

#include <memory>
#include <vector>

namespace twinmcs
{
    namespace
    {
        ompl::base::OptimizationObjectivePtr objectiveOf(const ompl::base::ProblemDefinitionPtr &pdef,
                                                         const ompl::base::SpaceInformationPtr &si)
        {
            if (pdef->hasOptimizationObjective())
                return pdef->getOptimizationObjective();
            return std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
        }
    }  // namespace

    void StepwisePlanner::reportSolution(const std::shared_ptr<ompl::geometric::PathGeometric> &path, bool exact,
                                         double distance)
    {
        if (exact)
            reportExact(path, path->cost(objectiveOf(pdef_, si_)));
        else
            pdef_->addSolutionPath(path, true, distance, getName());
    }

    void StepwisePlanner::reportExact(const std::shared_ptr<ompl::geometric::PathGeometric> &path,
                                      ompl::base::Cost cost)
    {
        pdef_->addSolutionPath(path, false, 0.0, getName());
        bestCost_ = cost.value();
        if (const auto &callback = pdef_->getIntermediateSolutionCallback())
        {
            const std::vector<ompl::base::State *> &states = path->getStates();
            callback(this, std::vector<const ompl::base::State *>(states.begin(), states.end()), cost);
        }
    }

    void StepwisePlanner::improvePath(const ompl::geometric::PathGeometric &path,
                                      const ompl::base::PlannerTerminationCondition &ptc)
    {
        // Among moving obstacles a shortcut would change the timing every motion was certified at.
        if (pairs_ != nullptr && pairs_->view().timed())
            return;
        ompl::geometric::PathGeometric best(path);
        PathImprover improver(si_, objectiveOf(pdef_, si_), settings_.stepSize);
        improver.setPartial(anytimePartial_);
        improvements_ = improver.improve(best, ptc, anytimePatience_, rng_,
                                         [this](const ompl::geometric::PathGeometric &better, ompl::base::Cost cost) {
                                             reportExact(std::make_shared<ompl::geometric::PathGeometric>(better),
                                                         cost);
                                         });
        if (improvements_ == 0)
            return;
        // The best path is kept beside the search's own (getPlannerData()).
        for (const ompl::base::State *s : best.getStates())
            improved_.push_back(si_->cloneState(s));
        OMPL_INFORM("%s: %lu better paths, cost %g", getName().c_str(), improvements_.load(), bestCost_.load());
    }
}  // namespace twinmcs
