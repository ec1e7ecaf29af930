// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/OccupancyMap.h>

#include "Checks.h"

#include <cmath>
#include <string>

namespace twinmcs
{
    OccupancyMap::OccupancyMap(std::size_t width, std::size_t height, double resolution, const Vec2 &origin,
                               double originYaw, std::vector<MapCell> cells)
      : width_(width), height_(height), resolution_(resolution), origin_(origin), originYaw_(originYaw),
        cells_(std::move(cells))
    {
        if (width == 0 || height == 0)
            throw ModelError("map", "must have at least one cell, got " + std::to_string(width) + " x " +
                                        std::to_string(height));
        requirePositive("resolution", resolution);
        requireFinite("origin.x", origin.x());
        requireFinite("origin.y", origin.y());
        requireFinite("origin.yaw", originYaw);
        if (cells_.size() != width * height)
            throw ModelError("map", "has " + std::to_string(cells_.size()) + " cells, expected " +
                                        std::to_string(width) + " x " + std::to_string(height));
    }

    Vec2 OccupancyMap::toGrid(const Vec2 &mapPoint) const
    {
        const Vec2 d = mapPoint - origin_;
        const double c = std::cos(originYaw_), s = std::sin(originYaw_);
        return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y()) / resolution_;
    }
}  // namespace twinmcs
