// SPDX-License-Identifier: BSD-3-Clause
#include "StaticBroadphase.h"

#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>

namespace twinmcs
{
    namespace
    {
        // Half the height of the prisms and cylinders that stand for the planar pieces, px.
        constexpr double kHalfHeight = 1.0;

        // A z-axis prism over the convex counter-clockwise polygon, in coordinates relative to `origin`.
        std::shared_ptr<fcl::Convexd> makePrism(const std::vector<Vec2> &polygon, const Vec2 &origin)
        {
            const int n = static_cast<int>(polygon.size());
            auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
            vertices->reserve(2 * polygon.size());
            for (const Vec2 &p : polygon)
            {
                vertices->emplace_back(p.x() - origin.x(), p.y() - origin.y(), -kHalfHeight);
            }
            for (const Vec2 &p : polygon)
            {
                vertices->emplace_back(p.x() - origin.x(), p.y() - origin.y(), kHalfHeight);
            }
            // Faces as FCL encodes them: a vertex count, then the indices, counter-clockwise seen from outside.
            auto faces = std::make_shared<std::vector<int>>();
            faces->push_back(n);
            for (int i = 0; i < n; ++i)
            {
                faces->push_back(n + i);
            }
            faces->push_back(n);
            for (int i = n - 1; i >= 0; --i)
            {
                faces->push_back(i);
            }
            for (int i = 0; i < n; ++i)
            {
                const int k = (i + 1) % n;
                faces->insert(faces->end(), {4, i, k, n + k, n + i});
            }
            return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
        }
    }  // namespace

    StaticBroadphase::StaticBroadphase(const std::vector<ConvexPiece> &pieces, std::size_t count)
    {
        indices_.resize(count);
        objects_.reserve(count);
        std::vector<fcl::CollisionObjectd *> raw;
        raw.reserve(count);
        for (std::size_t k = 0; k < count; ++k)
        {
            const ConvexPiece &piece = pieces[k];
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            pose.translation() = fcl::Vector3d(piece.center().x(), piece.center().y(), 0.0);
            std::shared_ptr<fcl::CollisionGeometryd> geometry;
            if (piece.isCircle())
            {
                geometry = std::make_shared<fcl::Cylinderd>(piece.radius(), 2.0 * kHalfHeight);
            }
            else
            {
                geometry = makePrism(piece.vertices(), piece.center());
            }
            indices_[k] = k;
            objects_.push_back(std::make_unique<fcl::CollisionObjectd>(geometry, pose));
            objects_.back()->setUserData(&indices_[k]);
            raw.push_back(objects_.back().get());
        }
        manager_.registerObjects(raw);
        manager_.setup();
    }

    StaticBroadphase::~StaticBroadphase() = default;
}  // namespace twinmcs
