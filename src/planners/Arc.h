// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <boost/math/constants/constants.hpp>

#include <cmath>

namespace twinmcs
{
    /** The shorter signed arc from heading a to heading b, rad in (-pi, pi]. */
    inline double shorterArc(double a, double b)
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        constexpr double kTwoPi = 2.0 * kPi;
        double d = std::fmod(b - a, kTwoPi);
        if (d > kPi)
            d -= kTwoPi;
        else if (d <= -kPi)
            d += kTwoPi;
        return d;
    }
}  // namespace twinmcs
