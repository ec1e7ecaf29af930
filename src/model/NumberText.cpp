// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/NumberText.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace twinmcs
{
    std::string formatNumber(double value)
    {
        if (std::isnan(value))
            return "nan";
        if (std::isinf(value))
            return value > 0.0 ? "inf" : "-inf";
        char text[32];
        std::snprintf(text, sizeof text, "%.15g", value);
        // strtod, not stod: stod throws std::out_of_range for subnormal numbers such as 1e-320.
        if (std::strtod(text, nullptr) != value)
            std::snprintf(text, sizeof text, "%.17g", value);
        return text;
    }
}  // namespace twinmcs
