// SPDX-License-Identifier: BSD-3-Clause
// A cairo context seen through the image frame, with the clipping that keeps cairo's coordinates in range
// (private to src/render).
#pragma once

#include "RenderSupport.h"

#include <cairo.h>

#include <vector>

namespace twinmcs::detail
{
    /**
     * Maps world points (px, y up) to image points (px, y down) and builds cairo paths from them. Image
     * coordinates are kept within kSafeCoordinate before they reach cairo, and shapes wholly outside the
     * image (grown by kMargin) are not drawn.
     */
    class Canvas
    {
    public:
        /** Image coordinates are kept within this, px: cairo's fixed-point range is about +-8e6. */
        static constexpr double kSafeCoordinate = 1.0e6;
        /** How far outside the image a shape may lie and still be drawn, px. */
        static constexpr double kMargin = 16.0;

        /** Draws with `cr` (not owned) on an image `width` x `height` px, placed by `frame`. */
        Canvas(cairo_t *cr, const ImageFrame &frame, int width, int height)
          : cr_(cr), frame_(frame), width_(width), height_(height)
        {
        }

        /** The cairo context. */
        cairo_t *cr() const
        {
            return cr_;
        }
        /** The image width, px. */
        int width() const
        {
            return width_;
        }
        /** The image height, px. */
        int height() const
        {
            return height_;
        }
        /** Image px per world px. */
        double scale() const
        {
            return frame_.scale();
        }

        /** The image point of world point `p`. */
        Vec2 toImage(const Vec2 &p) const
        {
            return frame_.toImage(p);
        }

        /** Adds a circle (world centre and radius, px) to the path, unless it is wholly outside the image. */
        void circlePath(const Vec2 &centre, double radius) const;

        /** Adds a closed polygon (world px) to the path, unless it is wholly outside the image. */
        void polygonPath(const std::vector<Vec2> &points) const;

        /** Adds an open polyline (world px) to the path; segments beyond the safe range are clipped to it. */
        void polylinePath(const std::vector<Vec2> &points) const;

        /** Fills the path with `c` at opacity `alpha` and clears it. */
        void fill(const Rgb &c, double alpha) const;

        /** Fills the path with `c` at opacity `alpha` and keeps it. */
        void fillKeepingPath(const Rgb &c, double alpha) const;

        /** Strokes the path with `c` at opacity `alpha`, `width` image px wide, and clears it. */
        void stroke(const Rgb &c, double alpha, double width) const;

        /** As stroke(), dashed. */
        void dashedStroke(const Rgb &c, double alpha, double width) const;

    private:
        bool nearImage(const Vec2 &lo, const Vec2 &hi) const;

        cairo_t *cr_;
        ImageFrame frame_;
        int width_;
        int height_;
    };
}  // namespace twinmcs::detail
