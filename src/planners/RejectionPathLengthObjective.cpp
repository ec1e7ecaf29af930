// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/PlanSeeding.h>
#include <twinmcs/planners/RejectionPathLengthObjective.h>

#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include <memory>

namespace twinmcs
{
    RejectionPathLengthObjective::RejectionPathLengthObjective(const ompl::base::SpaceInformationPtr &si)
      : ompl::base::PathLengthOptimizationObjective(si)
    {
        description_ = "Path Length (rejection-sampled informed set)";
    }

    ompl::base::InformedSamplerPtr RejectionPathLengthObjective::allocInformedStateSampler(
        const ompl::base::ProblemDefinitionPtr &probDefn, unsigned int maxNumberCalls) const
    {
        ompl::base::InformedSamplerPtr sampler;
        PlanSeeding::seeded(
            [&] { sampler = std::make_shared<ompl::base::RejectionInfSampler>(probDefn, maxNumberCalls); });
        return sampler;
    }
}  // namespace twinmcs
