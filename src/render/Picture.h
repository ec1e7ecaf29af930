// SPDX-License-Identifier: BSD-3-Clause
// The cairo drawing behind renderScenario(), renderFrames() and the static layers of renderAnimatedSvg()
// (private to src/render).
#pragma once

#include "RenderSupport.h"

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/render/Renderer.h>

#include <optional>
#include <string>

namespace twinmcs::detail
{
    /** Which parts of the picture drawPicture() draws. */
    enum class PictureLayer
    {
        /** Everything renderScenario() documents. */
        Whole,
        /**
         * The still ground of an animation: the white background, the tracks of the moving obstacles and the
         * static obstacles.
         */
        Ground,
        /**
         * The still marks of an animation, over its moving obstacles: the frame, every pair's start and goal
         * markers, the plan's paths and the scenario pairs that are not in the plan (at their start), on a
         * transparent background.
         */
        Marks,
        /** Only the legend, on a transparent background, with one line kept empty for a clock. */
        LegendWithClock
    };

    /** Where the legend's clock line is (PictureLayer::LegendWithClock): its left end, image px. */
    struct ClockSlot
    {
        Vec2 baseline;
        double fontSize;
    };

    /** The bytes of an image file, and for PictureLayer::LegendWithClock its clock slot. */
    struct Picture
    {
        std::string bytes;
        std::optional<ClockSlot> clock;
    };

    /**
     * Draws `layer` of the picture of `scenario` and `plan` (may be null) as a PNG or SVG file's bytes.
     * `options` must have been checked (finite positive scale, finite time); `width` and `height` are the
     * image size, px (imageSide()).
     * @throws ompl::Exception "<what>: cannot draw: <cairo's reason>" if cairo fails, `what` naming the output
     *         (a file name); ModelError as plannedPairs().
     */
    Picture drawPicture(const Scenario &scenario, const Plan *plan, const RenderOptions &options, int width,
                        int height, ImageFormat format, PictureLayer layer, const std::string &what);
}  // namespace twinmcs::detail
