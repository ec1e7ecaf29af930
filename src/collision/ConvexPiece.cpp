// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/collision/ConvexPiece.h>

#include <twinmcs/collision/PlanarGeometry.h>
#include <twinmcs/model/ModelError.h>

#include <cmath>
#include <string>

namespace twinmcs
{
    ConvexPiece ConvexPiece::circle(const Vec2 &center, double radius, std::size_t obstacle,
                                    const ObstacleMotion &motion)
    {
        if (!std::isfinite(center.x()) || !std::isfinite(center.y()))
        {
            throw ModelError("center", "must be finite");
        }
        if (!std::isfinite(radius) || !(radius > 0.0))
        {
            throw ModelError("radius", "must be finite and positive, got " + std::to_string(radius));
        }
        ConvexPiece piece;
        piece.center_ = center;
        piece.radius_ = radius;
        piece.obstacle_ = obstacle;
        piece.motion_ = motion;
        piece.aabbMin_ = center - Vec2(radius, radius);
        piece.aabbMax_ = center + Vec2(radius, radius);
        return piece;
    }

    ConvexPiece ConvexPiece::polygon(std::vector<Vec2> vertices, std::size_t obstacle, const ObstacleMotion &motion)
    {
        for (const Vec2 &v : vertices)
        {
            if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
            {
                throw ModelError("vertices", "must be finite");
            }
        }
        if (!isStrictlyConvex(vertices.data(), vertices.size()))
        {
            throw ModelError("vertices", "must form a strictly convex counter-clockwise polygon of at least 3 "
                                         "vertices");
        }
        ConvexPiece piece;
        piece.aabbMin_ = piece.aabbMax_ = vertices.front();
        Vec2 sum = Vec2::Zero();
        for (const Vec2 &v : vertices)
        {
            piece.aabbMin_ = piece.aabbMin_.cwiseMin(v);
            piece.aabbMax_ = piece.aabbMax_.cwiseMax(v);
            sum += v;
        }
        piece.center_ = sum / static_cast<double>(vertices.size());
        piece.vertices_ = std::move(vertices);
        piece.obstacle_ = obstacle;
        piece.motion_ = motion;
        return piece;
    }
}  // namespace twinmcs
