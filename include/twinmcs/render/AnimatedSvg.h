// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>

#include <string>

namespace twinmcs
{
    /** The most key frames renderAnimatedSvg() samples, whatever the frame rate and plan duration. */
    constexpr int kMaxAnimationFrames = 2000;
    /** The highest frame rate renderAnimatedSvg() takes, frames per second of plan time. */
    constexpr double kMaxAnimationFps = 100.0;
    /** The highest playback speed renderAnimatedSvg() takes (plan seconds per second of playback). */
    constexpr double kMaxAnimationSpeed = 1000.0;

    /** How renderAnimatedSvg() draws and plays. */
    struct AnimationOptions
    {
        /**
         * Image pixels per world pixel (px/px), as RenderOptions::scale: the SVG is round(bounds.width() * scale)
         * by round(bounds.height() * scale) px. Must be finite and positive, and give at most kMaxImageSide
         * pixels per side.
         */
        double scale{2.0};
        /**
         * Key frames per second of plan time, in (0, kMaxAnimationFps]. The frame count is
         * min(max(ceil(T * fps) + 1, 2), kMaxAnimationFrames) for a plan of duration T s, so long plans get
         * fewer frames per second than asked for.
         */
        double fps{10.0};
        /**
         * Playback speed, in (0, kMaxAnimationSpeed]: the animation lasts T / speed seconds of wall-clock
         * time (at least 1 ms) and then repeats.
         */
        double speed{1.0};
    };

    /**
     * Writes an animated, self-contained SVG file of `plan` that plays in a web browser (SMIL animation; no
     * script, no external file) and repeats indefinitely.
     *
     * The picture is renderScenario()'s, in the same colours and at the same scale, with what moves
     * animated, in layers from the bottom: the ground (white background, the dashed tracks and end ghosts of
     * the moving obstacles, the static obstacles); the moving obstacles; the marks (the frame, every pair's
     * start and goal markers and planned path, and the scenario pairs that the plan does not have, at their
     * start); the plan pairs, each drawn as renderScenario() draws a pair at a given time; the legend, with a
     * clock line "t = ... s" that shows the plan time of the nearest key frame (one `<text>` per key frame,
     * shown by a discrete visibility animation). The still layers are cairo's SVG, embedded. Each moving
     * obstacle (ObstacleMotion::displacementAt) and each plan pair's two robots and its stick
     * (PairTrajectory::poseAt, the interpolation of FORMATS.md section 2) have one animation, an
     * `<animateTransform type="translate">`, or `<animate attributeName="points">` for a stick, with
     * `calcMode` linear, `dur` = T / speed and `repeatCount` indefinite; all start together.
     *
     * Key frame k of n (see AnimationOptions::fps) is plan time t_k = T * k / (n - 1) at key time k / (n - 1),
     * where T (s) is the plan's duration, the largest end time of its pairs (20 s if that is 0, so that the
     * obstacles of a plan without pairs still move). Values are image coordinates (px, y down, origin at the
     * top-left corner of the bounds) with 6 decimals, so a key frame is within 1e-6 px of the exact position.
     * Element ids: "twinmcs-obstacle-K" (K the index in Scenario::obstacles()), "twinmcs-pair-P-robot-i",
     * "twinmcs-pair-P-robot-j" and "twinmcs-pair-P-stick" (P the index in Plan::pairs; the pair's `<g>` has
     * its name as `<title>`). Size: about 220 bytes per key frame for the clock, 160 per plan pair and 30 per
     * moving obstacle, plus the still layers (tens of kB); with the cap of kMaxAnimationFrames key frames a
     * file of two pairs and three moving obstacles stays below 1.4 MB.
     *
     * The file is written atomically, as renderScenario() does.
     *
     * @throws ompl::Exception if `path` does not end in ".svg" (any letter case), if options are out of range
     *         (the message names the option and the value), or if the file cannot be written; ModelError if a
     *         plan pair has no waypoints, a non-finite value, or times that do not strictly increase. Nothing
     *         is written then.
     */
    void renderAnimatedSvg(const Scenario &scenario, const Plan &plan, const std::string &path,
                           const AnimationOptions &options = {});

    /**
     * The text of the SVG file renderAnimatedSvg() writes, without writing anything: for an animation sent
     * elsewhere than to a file (standard output).
     *
     * @param what names the output in messages (e.g. "<stdout>").
     * @throws ompl::Exception if options are out of range (naming the option and the value) or cairo cannot
     *         draw; ModelError as renderAnimatedSvg().
     */
    std::string animatedSvg(const Scenario &scenario, const Plan &plan, const AnimationOptions &options,
                            const std::string &what);
}  // namespace twinmcs
