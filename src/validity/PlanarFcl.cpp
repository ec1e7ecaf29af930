// SPDX-License-Identifier: BSD-3-Clause
#include "PlanarFcl.h"

#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>

namespace twinmcs::detail
{
    fcl::Transform3d planarTransform(const Vec2 &position, double angle)
    {
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        tf.translation() = Eigen::Vector3d(position.x(), position.y(), 0.0);
        return tf;
    }

    bool collide(const fcl::CollisionGeometryd &a, const fcl::Transform3d &ta, const fcl::CollisionGeometryd &b,
                 const fcl::Transform3d &tb)
    {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        return fcl::collide(&a, ta, &b, tb, request, result) > 0;
    }

    std::shared_ptr<const fcl::CollisionGeometryd> prism(const std::vector<Vec2> &polygon, const Vec2 &origin)
    {
        const int n = static_cast<int>(polygon.size());
        auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
        for (double z : {-0.5 * kSlabHeight, 0.5 * kSlabHeight})
            for (const Vec2 &p : polygon)
                vertices->emplace_back(p.x() - origin.x(), p.y() - origin.y(), z);
        // Faces as FCL encodes them: a count, then indices counter-clockwise seen from outside.
        auto faces = std::make_shared<std::vector<int>>();
        faces->push_back(n);
        for (int k = 0; k < n; ++k)
            faces->push_back(n + k);
        faces->push_back(n);
        for (int k = n - 1; k >= 0; --k)
            faces->push_back(k);
        for (int k = 0; k < n; ++k)
        {
            const int next = (k + 1) % n;
            faces->insert(faces->end(), {4, k, next, n + next, n + k});
        }
        return std::make_shared<const fcl::Convexd>(vertices, n + 2, faces, true);
    }
}  // namespace twinmcs::detail
