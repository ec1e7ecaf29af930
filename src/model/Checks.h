// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/Vec2.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace twinmcs
{
    /** Formats a number as the shortest text that reads back the same (for error messages). */
    inline std::string formatNumber(double value)
    {
        std::ostringstream out;
        out.precision(17);
        out << value;
        std::string text = out.str();
        std::ostringstream shorter;
        shorter.precision(15);
        shorter << value;
        // strtod, not stod: stod throws std::out_of_range for subnormal numbers such as 1e-320.
        return std::strtod(shorter.str().c_str(), nullptr) == value ? shorter.str() : text;
    }

    /** @throws ModelError(field, "must be finite, got X") unless value is finite. */
    inline void requireFinite(const std::string &field, double value)
    {
        if (!std::isfinite(value))
            throw ModelError(field, "must be finite, got " + formatNumber(value));
    }

    /** @throws ModelError unless value is finite and > 0. */
    inline void requirePositive(const std::string &field, double value)
    {
        requireFinite(field, value);
        if (value <= 0.0)
            throw ModelError(field, "must be positive, got " + formatNumber(value));
    }

    /** @throws ModelError unless both coordinates are finite. */
    inline void requireFinite(const std::string &field, const Vec2 &point)
    {
        if (!std::isfinite(point.x()) || !std::isfinite(point.y()))
            throw ModelError(field, "must be finite, got [" + formatNumber(point.x()) + ", " +
                                        formatNumber(point.y()) + "]");
    }
}  // namespace twinmcs
