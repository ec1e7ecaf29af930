// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/CuckooSearchPlanner.h>

#include "ParameterForwarding.h"

#include <string>

namespace twinmcs
{
    CuckooSearchPlanner::CuckooSearchPlanner(const ompl::base::SpaceInformationPtr &si)
      : StepwisePlanner(si, "CuckooSearch", std::make_shared<CuckooSearch>())
      , cs_(std::static_pointer_cast<CuckooSearch>(getOptimizer()))
    {
        declareParam<unsigned int>("nests", this, &CuckooSearchPlanner::setNestCount,
                                   &CuckooSearchPlanner::getNestCount, "2:1:1000");
        declareParam<double>("discovery_probability", this, &CuckooSearchPlanner::setDiscoveryProbability,
                             &CuckooSearchPlanner::getDiscoveryProbability, "0.01:0.01:0.99");
        declareParam<double>("beta", this, &CuckooSearchPlanner::setBeta, &CuckooSearchPlanner::getBeta, "0.1:0.1:1.9");
        declareParam<double>("step_scale", this, &CuckooSearchPlanner::setStepScale,
                             &CuckooSearchPlanner::getStepScale, "0.001:0.001:10.");
        declareParam<unsigned int>("max_iterations", this, &CuckooSearchPlanner::setMaxIterations,
                                   &CuckooSearchPlanner::getMaxIterations, "1:1:10000");
    }

    void CuckooSearchPlanner::setNestCount(unsigned int count)
    {
        forwardParameter(getName(), "nests", std::to_string(count), [&] { cs_->setNestCount(count); });
    }
    unsigned int CuckooSearchPlanner::getNestCount() const
    {
        return static_cast<unsigned int>(cs_->getNestCount());
    }

    void CuckooSearchPlanner::setDiscoveryProbability(double pa)
    {
        forwardParameter(getName(), "discovery_probability", std::to_string(pa),
                         [&] { cs_->setDiscoveryProbability(pa); });
    }
    double CuckooSearchPlanner::getDiscoveryProbability() const
    {
        return cs_->getDiscoveryProbability();
    }

    void CuckooSearchPlanner::setBeta(double beta)
    {
        forwardParameter(getName(), "beta", std::to_string(beta), [&] { cs_->setLevyExponent(beta); });
    }
    double CuckooSearchPlanner::getBeta() const
    {
        return cs_->getLevyExponent();
    }

    void CuckooSearchPlanner::setStepScale(double scale)
    {
        forwardParameter(getName(), "step_scale", std::to_string(scale), [&] { cs_->setStepScale(scale); });
    }
    double CuckooSearchPlanner::getStepScale() const
    {
        return cs_->getStepScale();
    }

    void CuckooSearchPlanner::setMaxIterations(unsigned int iterations)
    {
        forwardParameter(getName(), "max_iterations", std::to_string(iterations),
                         [&] { cs_->setMaxIterations(iterations); });
    }
    unsigned int CuckooSearchPlanner::getMaxIterations() const
    {
        return static_cast<unsigned int>(cs_->getMaxIterations());
    }
}  // namespace twinmcs
