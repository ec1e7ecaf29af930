// SPDX-License-Identifier: BSD-3-Clause
// The drawing of a scenario's obstacles and pairs on a canvas (private to src/render).
#pragma once

#include "Canvas.h"
#include "RenderSupport.h"

#include <twinmcs/model/PairPose.h>
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/model/Scenario.h>

namespace twinmcs::detail
{
    /** Draws the obstacles, the moving obstacles' tracks and the pairs of a scenario on a canvas. */
    class SceneDrawing
    {
    public:
        /** How a pair pose is drawn. */
        enum class PoseStyle
        {
            /** Hollow: outlines over white. */
            Start,
            /** Filled in one translucent tone. */
            Goal,
            /** A faint outline, between a pair's start and end. */
            Ghost,
            /** Where the pair is: filled, outlined, a light dot on robot i. */
            Current
        };

        /** Draws on `canvas` with the robot and stick sizes of `scenario` (both kept by reference). */
        SceneDrawing(const Canvas &canvas, const Scenario &scenario);

        /** Adds the outline of `obstacle`, moved by `displacement` (world px), to the path. */
        void obstaclePath(const Obstacle &obstacle, const Vec2 &displacement) const;

        /**
         * A moving obstacle's track (dashed) over `duration` s, with an arrow and an outline ghost where it
         * ends.
         */
        void drawTrack(const Obstacle &obstacle, double duration) const;

        /** A pair at `pose` in `colour`, drawn in `style`. */
        void drawPose(const PairPose &pose, const Rgb &colour, PoseStyle style) const;

        /**
         * The robots' traces along the interpolation of `trajectory`, sampled finely enough that turns show as
         * curves, and the path of its stick centre, in `colour`.
         */
        void drawTraces(const PairTrajectory &trajectory, const Rgb &colour) const;

    private:
        void drawArrowHead(const Vec2 &from, const Vec2 &to) const;
        void stickPath(const PairPose &pose) const;
        void ghostStickSides(const PairPose &pose) const;

        const Canvas &canvas_;
        const Scenario &scenario_;
    };
}  // namespace twinmcs::detail
