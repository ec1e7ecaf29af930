// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/planners/TwinMCS.h>

#include "ParameterForwarding.h"

#include <ompl/util/Exception.h>

#include <string>

namespace twinmcs
{
    namespace
    {
        using MCS = ModifiedCuckooSearch;
    }  // namespace

    TwinMCS::TwinMCS(const ompl::base::SpaceInformationPtr &si)
      : StepwisePlanner(si, "TwinMCS", std::make_shared<ModifiedCuckooSearch>())
      , mcs_(std::static_pointer_cast<ModifiedCuckooSearch>(getOptimizer()))
    {
        declareParam<unsigned int>("nests", this, &TwinMCS::setNestCount, &TwinMCS::getNestCount, "3:1:1000");
        declareParam<unsigned int>("max_iterations", this, &TwinMCS::setMaxIterations, &TwinMCS::getMaxIterations,
                                   "1:1:10000");
        declareParam<double>("switching_probability", this, &TwinMCS::setSwitchingProbability,
                             &TwinMCS::getSwitchingProbability, "0.01:0.01:1.");
        declareParam<double>("switching_clamp", this, &TwinMCS::setSwitchingClamp, &TwinMCS::getSwitchingClamp,
                             "0.01:0.01:1.");
        declareParam<double>("alpha", this, &TwinMCS::setAlpha, &TwinMCS::getAlpha, "0.01:0.01:1.");
        declareParam<double>("beta", this, &TwinMCS::setBeta, &TwinMCS::getBeta, "0.1:0.1:1.9");
        declareParam<double>("elr_coefficient", this, &TwinMCS::setElrCoefficient, &TwinMCS::getElrCoefficient,
                             "0.1:0.1:100.");
        declareParam<unsigned int>("min_eggs", this, &TwinMCS::setMinEggs, &TwinMCS::getMinEggs, "1:1:100");
        declareParam<unsigned int>("max_eggs", this, &TwinMCS::setMaxEggs, &TwinMCS::getMaxEggs, "1:1:100");
        declareParam<unsigned int>("max_redraws", this, &TwinMCS::setMaxRedraws, &TwinMCS::getMaxRedraws, "0:1:1000");
        declareParam<std::string>("alpha_update", this, &TwinMCS::setAlphaUpdate, &TwinMCS::getAlphaUpdate,
                                  "increasing,decreasing");
        declareParam<std::string>("switching_update", this, &TwinMCS::setSwitchingUpdate,
                                  &TwinMCS::getSwitchingUpdate, "paper,fixed");
        declareParam<std::string>("local_walk_scale", this, &TwinMCS::setLocalWalkScale,
                                  &TwinMCS::getLocalWalkScale, "relative,literal");
    }

    void TwinMCS::configureOptimizer()
    {
        // Eq. 11's clamp: alpha never exceeds the step bound s_max.
        mcs_->setMaxStepSize(getStepSize());
    }

    void TwinMCS::setNestCount(unsigned int count)
    {
        forwardParameter(getName(), "nests", std::to_string(count), [&] { mcs_->setNestCount(count); });
    }
    unsigned int TwinMCS::getNestCount() const
    {
        return static_cast<unsigned int>(mcs_->getNestCount());
    }

    void TwinMCS::setMaxIterations(unsigned int iterations)
    {
        forwardParameter(getName(), "max_iterations", std::to_string(iterations),
                         [&] { mcs_->setMaxIterations(iterations); });
    }
    unsigned int TwinMCS::getMaxIterations() const
    {
        return static_cast<unsigned int>(mcs_->getMaxIterations());
    }

    void TwinMCS::setSwitchingProbability(double p)
    {
        forwardParameter(getName(), "switching_probability", std::to_string(p),
                         [&] { mcs_->setInitialSwitchingProbability(p); });
    }
    double TwinMCS::getSwitchingProbability() const
    {
        return mcs_->getInitialSwitchingProbability();
    }

    void TwinMCS::setSwitchingClamp(double clamp)
    {
        forwardParameter(getName(), "switching_clamp", std::to_string(clamp), [&] { mcs_->setSwitchingClamp(clamp); });
    }
    double TwinMCS::getSwitchingClamp() const
    {
        return mcs_->getSwitchingClamp();
    }

    void TwinMCS::setAlpha(double fraction)
    {
        forwardParameter(getName(), "alpha", std::to_string(fraction),
                         [&] { mcs_->setInitialStepFraction(fraction); });
    }
    double TwinMCS::getAlpha() const
    {
        return mcs_->getInitialStepFraction();
    }

    void TwinMCS::setBeta(double beta)
    {
        forwardParameter(getName(), "beta", std::to_string(beta), [&] { mcs_->setLevyExponent(beta); });
    }
    double TwinMCS::getBeta() const
    {
        return mcs_->getLevyExponent();
    }

    void TwinMCS::setElrCoefficient(double coefficient)
    {
        forwardParameter(getName(), "elr_coefficient", std::to_string(coefficient),
                         [&] { mcs_->setEggLayingCoefficient(coefficient); });
    }
    double TwinMCS::getElrCoefficient() const
    {
        return mcs_->getEggLayingCoefficient();
    }

    void TwinMCS::setMinEggs(unsigned int eggs)
    {
        forwardParameter(getName(), "min_eggs", std::to_string(eggs),
                         [&] { mcs_->setEggRange(eggs, mcs_->getMaxEggs()); });
    }
    unsigned int TwinMCS::getMinEggs() const
    {
        return static_cast<unsigned int>(mcs_->getMinEggs());
    }

    void TwinMCS::setMaxEggs(unsigned int eggs)
    {
        forwardParameter(getName(), "max_eggs", std::to_string(eggs),
                         [&] { mcs_->setEggRange(mcs_->getMinEggs(), eggs); });
    }
    unsigned int TwinMCS::getMaxEggs() const
    {
        return static_cast<unsigned int>(mcs_->getMaxEggs());
    }

    void TwinMCS::setMaxRedraws(unsigned int redraws)
    {
        if (redraws > 1000)
            throw ompl::Exception(getName(), "max_redraws must be at most 1000, got " + std::to_string(redraws));
        mcs_->setMaxRedraws(redraws);
    }
    unsigned int TwinMCS::getMaxRedraws() const
    {
        return static_cast<unsigned int>(mcs_->getMaxRedraws());
    }

    void TwinMCS::setAlphaUpdate(const std::string &update)
    {
        if (update == "increasing")
            mcs_->setAlphaUpdate(MCS::AlphaUpdate::Increasing);
        else if (update == "decreasing")
            mcs_->setAlphaUpdate(MCS::AlphaUpdate::Decreasing);
        else
            throw ompl::Exception(getName(), "alpha_update must be increasing or decreasing, got '" + update + "'");
    }
    std::string TwinMCS::getAlphaUpdate() const
    {
        return mcs_->getAlphaUpdate() == MCS::AlphaUpdate::Increasing ? "increasing" : "decreasing";
    }

    void TwinMCS::setSwitchingUpdate(const std::string &update)
    {
        if (update == "paper")
            mcs_->setSwitchingUpdate(MCS::SwitchingUpdate::Paper);
        else if (update == "fixed")
            mcs_->setSwitchingUpdate(MCS::SwitchingUpdate::Fixed);
        else
            throw ompl::Exception(getName(), "switching_update must be paper or fixed, got '" + update + "'");
    }
    std::string TwinMCS::getSwitchingUpdate() const
    {
        return mcs_->getSwitchingUpdate() == MCS::SwitchingUpdate::Paper ? "paper" : "fixed";
    }

    void TwinMCS::setLocalWalkScale(const std::string &scale)
    {
        if (scale == "relative")
            mcs_->setLocalWalkScale(MCS::LocalWalkScale::Relative);
        else if (scale == "literal")
            mcs_->setLocalWalkScale(MCS::LocalWalkScale::Literal);
        else
            throw ompl::Exception(getName(), "local_walk_scale must be relative or literal, got '" + scale + "'");
    }
    std::string TwinMCS::getLocalWalkScale() const
    {
        return mcs_->getLocalWalkScale() == MCS::LocalWalkScale::Relative ? "relative" : "literal";
    }
}  // namespace twinmcs
