// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

namespace twinmcs
{
    /** A point or vector in the world plane (px): x to the right, y up. */
    using Vec2 = Eigen::Vector2d;
}  // namespace twinmcs
