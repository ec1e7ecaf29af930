// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Vec2.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace twinmcs
{
    /** What one cell of an occupancy grid is known to be. */
    enum class MapCell : std::uint8_t
    {
        Free,
        Occupied,
        Unknown
    };

    /**
     * An occupancy grid in the sense of ROS's map_server: width x height square cells of `resolution` metres,
     * cell (0, 0) the lower left one (the image's bottom row), placed in the map frame by `origin` (the lower
     * left corner of cell (0, 0), metres) and `originYaw` (radians, counter-clockwise).
     */
    class OccupancyMap
    {
    public:
        /**
         * @param width, height cells; @param resolution metres per cell; @param origin metres;
         * @param originYaw radians; @param cells row-major from the bottom row: cells[row * width + column].
         * @throws ModelError if a side is 0, resolution is not finite and positive, origin or yaw is not
         *         finite, or cells does not hold width x height cells.
         */
        OccupancyMap(std::size_t width, std::size_t height, double resolution, const Vec2 &origin, double originYaw,
                     std::vector<MapCell> cells);

        /** Cells per row. */
        std::size_t width() const { return width_; }
        /** Rows. */
        std::size_t height() const { return height_; }
        /** Metres per cell. */
        double resolution() const { return resolution_; }
        /** The map frame position of the lower left corner of cell (0, 0), metres. */
        const Vec2 &origin() const { return origin_; }
        /** The map's rotation in the map frame, radians. */
        double originYaw() const { return originYaw_; }
        /** The cell at `column` (from the left) and `row` (from the bottom); no bounds check. */
        MapCell cell(std::size_t column, std::size_t row) const { return cells_[row * width_ + column]; }
        /** Every cell, row-major from the bottom row. */
        const std::vector<MapCell> &cells() const { return cells_; }

        /** The grid position of a map frame point: (column, row) in cells, fractional, (0, 0) the origin. */
        Vec2 toGrid(const Vec2 &mapPoint) const;

    private:
        std::size_t width_;
        std::size_t height_;
        double resolution_;
        Vec2 origin_;
        double originYaw_;
        std::vector<MapCell> cells_;
    };
}  // namespace twinmcs
