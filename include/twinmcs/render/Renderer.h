// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/render/ImageFormat.h>

#include <string>
#include <vector>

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
     * To show motion, renderFrames() writes a series of these pictures at evenly spaced times, and
     * renderAnimatedSvg() (twinmcs/render/AnimatedSvg.h) one SVG file that plays the plan.
     *
     * The format follows the ending of `path`, in any letter case: ".png" (raster) or ".svg" (vector).
     * The file is written atomically: to a new temporary file in the same directory, then renamed over
     * `path`, so that nothing partial is left behind on error.
     *
     * @param plan may be null (then only the scenario is drawn).
     * @throws ompl::Exception if `path` does not end in ".png" or ".svg" (the message names `path` and the
     *         ending), if options are out of range, or if the file cannot be written (the message begins with
     *         `path`); ModelError if a plan pair has
     *         no waypoints, a non-finite value, or times that do not strictly increase.
     */
    void renderScenario(const Scenario &scenario, const Plan *plan, const std::string &path,
                        const RenderOptions &options = {});

    /**
     * The bytes of the image file renderScenario() writes, in `format`, without writing anything: for an image
     * sent elsewhere than to a file (standard output).
     *
     * @param plan may be null; @param what names the output in messages (e.g. "<stdout>").
     * @throws ompl::Exception if options are out of range or cairo cannot draw; ModelError as renderScenario().
     */
    std::string drawScenario(const Scenario &scenario, const Plan *plan, ImageFormat format,
                             const RenderOptions &options, const std::string &what);

    /** The most frames renderFrames() writes in one call. */
    constexpr int kMaxFrames = 10000;

    /**
     * Writes `count` PNG pictures of `plan` in motion: frame k (k = 0 .. count - 1) is renderScenario() with
     * RenderOptions::time = T * k / (count - 1) (0 for a single frame), where T (s) is the plan's duration,
     * the largest end time of its pairs (20 s if that is 0, e.g. for a plan without pairs, so that the
     * obstacles still move). Frame k goes to `path` with "-" and k in four digits inserted before its
     * ending: "out/run.png" gives "out/run-0000.png", "out/run-0001.png", ... Each file is written atomically
     * (see renderScenario()); frames are drawn and written one at a time, so memory does not grow with
     * `count`. For an animation in one file see renderAnimatedSvg() (twinmcs/render/AnimatedSvg.h).
     *
     * @param options its scale is used; its time must be negative (unused), as every frame has its own.
     * @return the paths written, in frame order.
     * @throws ompl::Exception if `path` does not end in ".png" (any letter case), if `count` is not 1 to
     *         kMaxFrames, if options are out of range (as renderScenario(); time >= 0 too), or if a file cannot
     *         be written; then the frames this call has written already are removed again, so that no partial
     *         sequence is left. ModelError as renderScenario(), before anything is written.
     */
    std::vector<std::string> renderFrames(const Scenario &scenario, const Plan &plan, const std::string &path,
                                          int count, const RenderOptions &options = {});
}  // namespace twinmcs
