// SPDX-License-Identifier: BSD-3-Clause
// The legend of a picture, placed where it hides the least (private to src/render).
#pragma once

#include "Canvas.h"
#include "Picture.h"
#include "RenderSupport.h"

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>
#include <twinmcs/render/Renderer.h>

#include <cairo.h>

#include <optional>
#include <string>
#include <vector>

namespace twinmcs::detail
{
    /**
     * The legend of a picture: the scenario's name, the plan's planner and status, the time, the pairs in
     * their colours (with their path lengths) and a note on the markers, in a box in the image corner where
     * it hides the least weight of landmarks (obstacles, start and goal markers, samples of the paths).
     */
    class Legend
    {
    public:
        /** One line of the legend. */
        struct Line
        {
            /** How the line is drawn. */
            enum class Kind
            {
                Title,
                Text,
                Note,
                /** Room for a clock that is drawn elsewhere: `text` is only measured. */
                Clock
            };
            /** The text, printable ASCII. */
            std::string text;
            /** How it is drawn. */
            Kind kind{Kind::Text};
            /** The colour of a swatch before the text, if any. */
            std::optional<Rgb> swatch;
        };

        /** Something drawn, by some of its points (world px), and how much hiding it matters. */
        struct Landmark
        {
            /** Where it is, world px. */
            std::vector<Vec2> points;
            /** How much hiding it matters. */
            double weight;
        };

        /**
         * The legend of `scenario` with `plan` (may be null) and its pairs `planned` (plannedPairs()) as
         * `options` show them. `clock`: the widest text of a clock line to keep room for (drawn elsewhere), or
         * empty for none.
         */
        Legend(const Scenario &scenario, const Plan *plan, const std::vector<PlannedPair> &planned,
               const RenderOptions &options, const std::string &clock);

        /** Draws the legend on `canvas`; returns where its clock line is, if it has one. */
        std::optional<ClockSlot> draw(const Canvas &canvas) const;

    private:
        // The width of the longest line with its swatch, image px.
        double widestLine(cairo_t *cr, double fontSize) const;
        // The top-left corner of the least-hiding place for a box `boxWidth` x `boxHeight` image px.
        Vec2 leastHidingCorner(const Canvas &canvas, double boxWidth, double boxHeight) const;

        std::vector<Line> lines_;
        std::vector<Landmark> landmarks_;
    };
}  // namespace twinmcs::detail
