// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace twinmcs
{
    /**
     * Path length (in the state space's distance) whose informed sampler is rejection sampling.
     *
     * OMPL's PathLengthOptimizationObjective hands informed planners (BIT*, Informed RRT*) a direct
     * ellipsoidal sampler, which only supports spaces that are real vector spaces or SE(2)/SE(3) and throws
     * on our compound stick-pair spaces. Rejection sampling works in any space.
     */
    class RejectionPathLengthObjective : public ompl::base::PathLengthOptimizationObjective
    {
    public:
        /** The path length objective over `si`'s space. */
        explicit RejectionPathLengthObjective(const ompl::base::SpaceInformationPtr &si);

        /** A RejectionInfSampler over the problem, made with the seeds of the plan running (PlanSeeding::seeded). */
        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;
    };
}  // namespace twinmcs
