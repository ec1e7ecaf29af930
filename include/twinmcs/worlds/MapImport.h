// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/OccupancyMap.h>
#include <twinmcs/model/Scenario.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace twinmcs
{
    /** An axis-aligned block of grid cells: columns [column, column + columns), rows [row, row + rows). */
    struct CellRectangle
    {
        /** The leftmost column. */
        std::size_t column{0};
        /** The bottom row. */
        std::size_t row{0};
        /** Width, cells. */
        std::size_t columns{0};
        /** Height, cells. */
        std::size_t rows{0};
    };

    /**
     * Disjoint rectangles whose union is exactly the blocked cells of `map`: the occupied ones, and the
     * unknown ones when `unknownOccupied`. Each row's runs of blocked cells are merged with the identical runs
     * of the rows above them, so a wall is one rectangle. Linear in the number of cells.
     */
    std::vector<CellRectangle> coverBlockedCells(const OccupancyMap &map, bool unknownOccupied);

    /** A start and a goal of one pair in the map frame: stick centres (metres) and headings (radians). */
    struct MapPairPoses
    {
        /** The start's stick centre in the map frame, m. */
        Vec2 start{Vec2::Zero()};
        /** The start's heading (from robot i to robot j) in the map frame, rad. */
        double startHeading{0.0};
        /** The goal's stick centre in the map frame, m. */
        Vec2 goal{Vec2::Zero()};
        /** The goal's heading in the map frame, rad. */
        double goalHeading{0.0};
    };

    /** How importMap() turns a map into a scenario. Lengths are metres; unset ones take the paper's px values. */
    struct MapImportOptions
    {
        /** The scenario's name. */
        std::string name{"map"};
        /** The pairs, named pair1, pair2, ... in this order. */
        std::vector<MapPairPoses> pairs;
        /** Whether unknown cells are obstacles (the default) or free. */
        bool unknownOccupied{true};
        /** Robot radius, m (default 5 px). */
        std::optional<double> robotRadius;
        /** Stick length, m (default 20 px). */
        std::optional<double> stickLength;
        /** Stick width, m (default 10 px). */
        std::optional<double> stickWidth;
        /** Robot speed limit, m/s (default 20 px/s). */
        std::optional<double> maxSpeed;
    };

    /**
     * The scenario of `map`: one px is one cell, the world bounds are the grid ([0, width] x [0, height] px,
     * y up, the map frame's origin and yaw undone), the obstacles are coverBlockedCells() as rectangles, and
     * each pair's start and goal are its stick centre and heading turned into px, the robots half the stick
     * length either side. Stick tolerance 0.5 px and goal tolerance 2 px, as in the paper.
     *
     * @param mapName the map's file name, for messages.
     * @throws InputError "<mapName>: --pair K: <reason>" (K from 1) if a pair's start or goal is not inside the
     *         map or its footprint (the robots' discs and the stick) touches a blocked cell, and
     *         "<mapName>: --<option>: <reason>" for a length that is not finite and positive; ModelError as the
     *         model's constructors.
     */
    Scenario importMap(const OccupancyMap &map, const MapImportOptions &options, const std::string &mapName);
}  // namespace twinmcs
