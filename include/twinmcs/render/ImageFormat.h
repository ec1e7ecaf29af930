// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace twinmcs
{
    /** The image formats the renderer writes. */
    enum class ImageFormat
    {
        /** A raster picture, PNG. */
        Png,
        /** A vector picture, SVG. */
        Svg
    };
}  // namespace twinmcs
