// SPDX-License-Identifier: BSD-3-Clause
// The 8-bit images of occupancy maps, PGM and PNG (private to src/io).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace twinmcs
{
    /** An 8-bit image: grey levels (colours averaged) and alpha, row-major from the top row. */
    struct MapImage
    {
        std::size_t width{0};
        std::size_t height{0};
        std::vector<std::uint8_t> grey;
        /** 255 for opaque; all 255 for images without alpha. */
        std::vector<std::uint8_t> alpha;
    };

    /**
     * The PGM (P5 or P2, maxval <= 255, scaled to 0..255) or PNG at `path`, told apart by their first bytes.
     * @throws InputError naming `path` if it cannot be read, is neither, is broken, is not 8-bit, or has a
     *         side of 0 or more than `maxSide`.
     */
    MapImage readMapImage(const std::string &path, std::size_t maxSide);
}  // namespace twinmcs
