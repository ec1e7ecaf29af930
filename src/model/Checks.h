// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/NumberText.h>
#include <twinmcs/model/Vec2.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace twinmcs
{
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
