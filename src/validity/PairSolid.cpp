// SPDX-License-Identifier: BSD-3-Clause
#include "PairSolid.h"

#include "PlanarFcl.h"

#include <cmath>

namespace twinmcs::detail
{
    PairSolid::PairSolid(const PairPose &pose, double radius, double width, double inflation)
      : disc_(radius + inflation, kSlabHeight)
      , stick_(pose.separation + 2.0 * inflation, width + 2.0 * inflation, kSlabHeight)
      , discI_(planarTransform(pose.robotI(), 0.0))
      , discJ_(planarTransform(pose.robotJ(), 0.0))
      , stickPose_(planarTransform(pose.center, pose.heading))
    {
        const double r = radius + inflation;
        const double c = std::abs(std::cos(pose.heading)), s = std::abs(std::sin(pose.heading));
        const double hl = 0.5 * pose.separation + inflation, hw = 0.5 * width + inflation;
        const Vec2 stickHalf(c * hl + s * hw, s * hl + c * hw);
        const Vec2 discHalf(r, r);
        const Vec2 i = pose.robotI(), j = pose.robotJ();
        bounds_.min = (pose.center - stickHalf).cwiseMin(i - discHalf).cwiseMin(j - discHalf);
        bounds_.max = (pose.center + stickHalf).cwiseMax(i + discHalf).cwiseMax(j + discHalf);
    }

    bool PairSolid::collides(const fcl::CollisionGeometryd &geometry, const fcl::Transform3d &tf) const
    {
        return collide(disc_, discI_, geometry, tf) || collide(disc_, discJ_, geometry, tf) ||
               collide(stick_, stickPose_, geometry, tf);
    }

    bool PairSolid::collides(const PairSolid &other) const
    {
        return bounds_.meets(other.bounds_) &&
               (other.collides(disc_, discI_) || other.collides(disc_, discJ_) || other.collides(stick_, stickPose_));
    }
}  // namespace twinmcs::detail
