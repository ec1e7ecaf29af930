// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Vec2.h>

#include <optional>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * A second opinion on a polygon outline (either winding, not closed) from Boost.Geometry's is_valid and
     * is_simple, after the model's own checks: why it is not a simple polygon with area (or cannot be checked,
     * should Boost.Geometry throw), or nothing if it is. Outlines of any finite size are checked: huge ones are
     * scaled by an exact power of two first.
     */
    std::optional<std::string> polygonProblem(const std::vector<Vec2> &points);
}  // namespace twinmcs
