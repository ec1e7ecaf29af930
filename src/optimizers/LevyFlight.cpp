// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/optimizers/LevyFlight.h>

#include "OptimizerSupport.h"

#include <ompl/util/Exception.h>

#include <boost/math/constants/constants.hpp>

#include <cmath>

namespace twinmcs
{
    namespace
    {
        void checkBeta(double beta, const char *who)
        {
            if (!(beta > 0.0 && beta < 2.0))
            {
                throw ompl::Exception(who, "beta must be in (0, 2), given " + formatNumber(beta));
            }
        }
    }  // namespace

    double mantegnaSigma(double beta)
    {
        checkBeta(beta, "mantegnaSigma");
        const double pi = boost::math::constants::pi<double>();
        const double numerator = std::tgamma(1.0 + beta) * std::sin(pi * beta / 2.0);
        const double denominator = std::tgamma((1.0 + beta) / 2.0) * beta * std::pow(2.0, (beta - 1.0) / 2.0);
        return std::pow(numerator / denominator, 1.0 / beta);
    }

    LevyFlight::LevyFlight(double beta) : beta_(beta), sigma_(0.0), inverseBeta_(0.0)
    {
        checkBeta(beta, "LevyFlight");
        sigma_ = mantegnaSigma(beta);
        inverseBeta_ = 1.0 / beta;
    }

    double LevyFlight::sample(ompl::RNG &rng) const
    {
        const double u = rng.gaussian(0.0, sigma_);
        while (true)
        {
            const double step = u / std::pow(std::abs(rng.gaussian01()), inverseBeta_);
            if (std::isfinite(step))
            {
                return step;
            }
        }
    }
}  // namespace twinmcs
