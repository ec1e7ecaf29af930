// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/OccupancyMap.h>

#include <cstddef>
#include <string>

namespace twinmcs
{
    /** The largest image side loadOccupancyMap() reads, cells (a 20000 x 20000 map is 400 M cells). */
    constexpr std::size_t kMaxMapSide = 20000;

    /**
     * Reads a ROS map_server map: the YAML file at `yamlPath` with the keys `image` (a path, relative to the
     * YAML file's directory unless absolute), `resolution` (metres per cell, > 0), `origin` ([x, y, yaw],
     * metres and radians), `negate` (0 or 1, default 0), `occupied_thresh` and `free_thresh` (in [0, 1],
     * free below occupied; defaults 0.65 and 0.196, map_server's) and `mode` (trinary, the default, scale or
     * raw); no other key. The image is 8-bit: a binary (P5) or plain (P2) PGM with maxval <= 255, or a PNG
     * (grey, grey + alpha, RGB or RGBA; colours are averaged). As map_server does, with v the pixel value
     * (255 - v with negate), trinary and scale modes take p = (255 - v) / 255: occupied if p >
     * occupied_thresh, free if p < free_thresh, unknown otherwise (scale mode's intermediate costs
     * included); raw mode takes v itself as an occupancy in percent: occupied if v > 100
     * occupied_thresh, free if v < 100 free_thresh, unknown otherwise and for v > 100. Fully transparent PNG
     * pixels are unknown.
     *
     * @throws InputError "<file>: <key>: <reason>" for a missing, unknown or invalid key (naming the YAML
     *         file), and "<image>: <reason>" for an image that cannot be read, is not a PGM or PNG, is not
     *         8-bit, or has a side of more than kMaxMapSide.
     */
    OccupancyMap loadOccupancyMap(const std::string &yamlPath);
}  // namespace twinmcs
