// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>

#include <string>

namespace twinmcs
{
    /** How renderScenario() draws. */
    struct RenderOptions
    {
        /**
         * Image pixels per world pixel (px/px); the image is round(bounds.width() * scale) by
         * round(bounds.height() * scale) pixels. Must be finite and positive, and give at most
         * kMaxImageSide pixels per side.
         */
        double scale{2.0};
        /**
         * Time, s. If >= 0, the obstacles and pairs are drawn where they are at that time (pairs on their
         * plan's interpolation, or at their start without a plan) instead of the obstacles at t = 0 and,
         * with a plan, each pair at a few instants (ghosts) and at the end of its plan. Negative (the
         * default): not used. Must be finite.
         */
        double time{-1.0};
    };

    /** The largest image side renderScenario() draws, pixels. */
    constexpr int kMaxImageSide = 16384;

    /**
     * Draws the world of `scenario` to the image file `path`.
     *
     * Drawn: the bounds (the whole image, framed in light grey); the obstacles, filled dark grey; for a
     * moving obstacle also its track, dashed (the polyline of a waypoints motion, or for a linear motion
     * the straight path over the plan's duration, or 20 s without a plan), with an arrow and an outline
     * ghost of the obstacle at the track's end; each pair's start (hollow) and goal (filled), robots as
     * circles and the stick as a rectangle, each pair in its own colour. With a plan, each plan pair is
     * matched to the scenario's pair by name (for its colour) and drawn with its path: the stick-centre
     * polyline and each robot's trace, sampled along the interpolation of FORMATS.md section 2 so that
     * turns show as curves, its robots and stick at a few instants (ghosts) and at the end. A legend in
     * the top-left corner gives the scenario name, with a plan its planner and status, and each pair's
     * colour. World y is up: the image is flipped so that it is not upside down.
     *
     * The format follows the ending of `path`, in any letter case: ".png" (raster) or ".svg" (vector).
     * The file is written atomically: to a new temporary file in the same directory, then renamed over
     * `path`, so that nothing partial is left behind on error.
     *
     * @param plan may be null (then only the scenario is drawn).
     * @throws ompl::Exception if `path` does not end in ".png" or ".svg" (the message names the ending),
     *         if options are out of range, or if the file cannot be written; ModelError if a plan pair has
     *         no waypoints, a non-finite value, or times that do not strictly increase.
     */
    void renderScenario(const Scenario &scenario, const Plan *plan, const std::string &path,
                        const RenderOptions &options = {});
}  // namespace twinmcs
