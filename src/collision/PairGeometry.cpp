// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/collision/PairGeometry.h>

#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/PairPose.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace twinmcs
{
    PairGeometry::PairGeometry(double robotRadius, double stickWidth)
      : robotRadius_(robotRadius), stickWidth_(stickWidth)
    {
        if (!std::isfinite(robotRadius) || !(robotRadius > 0.0))
        {
            throw ModelError("robotRadius", "must be finite and positive, got " + std::to_string(robotRadius));
        }
        if (!std::isfinite(stickWidth) || !(stickWidth > 0.0))
        {
            throw ModelError("stickWidth", "must be finite and positive, got " + std::to_string(stickWidth));
        }
    }

    double PairGeometry::reach(double separation) const
    {
        const double half = 0.5 * std::abs(separation);
        return std::max(half + robotRadius_, std::hypot(half, 0.5 * stickWidth_));
    }

    std::array<Vec2, 4> PairGeometry::stickCorners(const PairPose &pose) const
    {
        const Vec2 u = pose.axis();
        const Vec2 side = 0.5 * stickWidth_ * Vec2(-u.y(), u.x());
        const Vec2 i = pose.robotI();
        const Vec2 j = pose.robotJ();
        if (pose.separation < 0.0)
        {
            // Robot j lies behind robot i along the axis; keep the corners counter-clockwise.
            return {j - side, i - side, i + side, j + side};
        }
        return {i - side, j - side, j + side, i + side};
    }
}  // namespace twinmcs
