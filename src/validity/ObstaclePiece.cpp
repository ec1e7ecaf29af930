// SPDX-License-Identifier: BSD-3-Clause
#include "ObstaclePiece.h"

#include "PlanarFcl.h"

#include <twinmcs/collision/ConvexDecomposition.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>

namespace twinmcs::detail
{
    std::vector<ObstaclePiece> ObstaclePiece::of(const Scenario &scenario)
    {
        std::vector<ObstaclePiece> pieces;
        const auto &obstacles = scenario.obstacles();
        for (std::size_t k = 0; k < obstacles.size(); ++k)
        {
            const Obstacle &o = obstacles[k];
            switch (o.shape())
            {
                case Obstacle::Shape::Circle:
                {
                    const Vec2 r(o.radius(), o.radius());
                    pieces.push_back({k, std::make_shared<const fcl::Cylinderd>(o.radius(), kSlabHeight), o.center(),
                                      0.0, Box2{o.center() - r, o.center() + r}});
                    break;
                }
                case Obstacle::Shape::Rectangle:
                    pieces.push_back({k, std::make_shared<const fcl::Boxd>(o.size().x(), o.size().y(), kSlabHeight),
                                      o.center(), o.angle(), Box2::around(o.outline())});
                    break;
                case Obstacle::Shape::Polygon:
                    for (const std::vector<Vec2> &piece : decomposeSimplePolygon(o.outline()))
                    {
                        Vec2 centroid = Vec2::Zero();
                        for (const Vec2 &p : piece)
                            centroid += p;
                        centroid /= static_cast<double>(piece.size());
                        pieces.push_back({k, prism(piece, centroid), centroid, 0.0, Box2::around(piece)});
                    }
                    break;
            }
        }
        return pieces;
    }
}  // namespace twinmcs::detail
