// SPDX-License-Identifier: BSD-3-Clause
#include "Legend.h"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace twinmcs::detail
{
    namespace
    {
        // Pairs listed by name in the legend; the others are counted.
        constexpr std::size_t kLegendPairs = 10;
        constexpr std::size_t kLegendTextLength = 48;

        std::string printable(const std::string &text)
        {
            std::string result;
            for (const char c : text.substr(0, kLegendTextLength))
                result += (c >= 0x20 && c < 0x7f) ? c : '?';
            if (text.size() > kLegendTextLength)
                result += "...";
            return result;
        }

        // `clock`: the widest text of the clock line to keep room for, or empty for none.
        std::vector<Legend::Line> linesOf(const Scenario &scenario, const Plan *plan, const RenderOptions &options,
                                          const std::string &clock)
        {
            std::vector<Legend::Line> lines;
            lines.push_back({printable(scenario.name()), Legend::Line::Kind::Title, std::nullopt});
            if (plan != nullptr)
                lines.push_back({"planner: " + printable(plan->planner) + "   status: " + toString(plan->status),
                                 Legend::Line::Kind::Text, std::nullopt});
            if (!clock.empty())
                lines.push_back({clock, Legend::Line::Kind::Clock, std::nullopt});
            else if (options.time >= 0.0)
                lines.push_back(
                    {"t = " + printfNumber("%.2f", options.time) + " s", Legend::Line::Kind::Text, std::nullopt});

            std::vector<std::string> names;
            for (const PairSpec &spec : scenario.pairs())
                names.push_back(spec.name());
            if (plan != nullptr)
                for (const PlanPair &pair : plan->pairs)
                    if (std::find(names.begin(), names.end(), pair.name) == names.end())
                        names.push_back(pair.name);
            for (std::size_t k = 0; k < names.size() && k < kLegendPairs; ++k)
            {
                std::string text = printable(names[k]);
                if (plan != nullptr)
                {
                    const auto metrics = plan->metrics.find(names[k]);
                    if (metrics != plan->metrics.end())
                    {
                        const auto length = metrics->second.find("path_length");
                        if (length != metrics->second.end())
                            text += "   path " + printfNumber("%.1f", length->second) + " px";
                    }
                }
                lines.push_back({text, Legend::Line::Kind::Text, pairColour(k)});
            }
            if (names.size() > kLegendPairs)
                lines.push_back({"and " + std::to_string(names.size() - kLegendPairs) + " more pairs",
                                 Legend::Line::Kind::Text, std::nullopt});
            lines.push_back({"start: hollow   goal: filled", Legend::Line::Kind::Note, std::nullopt});
            return lines;
        }

        void selectFont(cairo_t *cr, const Legend::Line &line, double fontSize)
        {
            const bool bold = line.kind == Legend::Line::Kind::Title;
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                                   bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(cr, fontSize);
        }

        // Parts of the picture the legend should not hide: obstacles and start and goal markers count
        // kSolidWeight each, a sample point of a path 1.
        std::vector<Legend::Landmark> landmarksOf(const Scenario &scenario, const std::vector<PlannedPair> &planned,
                                                  const RenderOptions &options)
        {
            constexpr double kSolidWeight = 20.0;
            constexpr int kSamples = 32;
            std::vector<Legend::Landmark> result;
            const double obstacleTime = std::max(options.time, 0.0);
            for (const Obstacle &obstacle : scenario.obstacles())
            {
                const Vec2 d = obstacle.motion().displacementAt(obstacleTime);
                Legend::Landmark landmark{{obstacle.center() + d}, kSolidWeight};
                for (const Vec2 &p : obstacle.outline())
                    landmark.points.push_back(p + d);
                if (obstacle.shape() == Obstacle::Shape::Circle)
                    for (const Vec2 &offset : {Vec2(1.0, 0.0), Vec2(-1.0, 0.0), Vec2(0.0, 1.0), Vec2(0.0, -1.0)})
                        landmark.points.push_back(obstacle.center() + d + obstacle.radius() * offset);
                result.push_back(std::move(landmark));
            }
            for (const PairSpec &spec : scenario.pairs())
                for (const PairPlacement &placement : {spec.start(), spec.goal()})
                    result.push_back({{placement.i, placement.j, 0.5 * (placement.i + placement.j)}, kSolidWeight});
            for (const PlannedPair &pair : planned)
            {
                const double start = pair.trajectory.startTime();
                const double span = pair.trajectory.endTime() - start;
                for (int k = 0; k <= kSamples; ++k)
                    result.push_back({{pair.trajectory.poseAt(start + span * k / kSamples).center}, 1.0});
            }
            return result;
        }
    }  // namespace

    Legend::Legend(const Scenario &scenario, const Plan *plan, const std::vector<PlannedPair> &planned,
                   const RenderOptions &options, const std::string &clock)
      : lines_(linesOf(scenario, plan, options, clock)), landmarks_(landmarksOf(scenario, planned, options))
    {
    }

    std::optional<ClockSlot> Legend::draw(const Canvas &canvas) const
    {
        cairo_t *cr = canvas.cr();
        const double fontSize = std::clamp(5.5 * canvas.scale(), 10.0, 14.0);
        const double lineHeight = 1.4 * fontSize;
        const double pad = 0.6 * fontSize;
        const double swatch = 0.8 * fontSize;
        const double boxWidth = widestLine(cr, fontSize) + 2.0 * pad;
        const double boxHeight = lines_.size() * lineHeight + 2.0 * pad - 0.3 * fontSize;
        const Vec2 corner = leastHidingCorner(canvas, boxWidth, boxHeight);
        const double x = corner.x();
        const double y = corner.y();
        cairo_rectangle(cr, x, y, boxWidth, boxHeight);
        canvas.fillKeepingPath(kBackground, 0.85);
        canvas.stroke(kFrame, 1.0, 1.0);
        std::optional<ClockSlot> clock;
        for (std::size_t k = 0; k < lines_.size(); ++k)
        {
            const Line &line = lines_[k];
            const double baseline = y + pad + k * lineHeight + fontSize;
            double textX = x + pad;
            if (line.kind == Line::Kind::Clock)
            {
                clock = ClockSlot{Vec2(textX, baseline), fontSize};
                continue;
            }
            if (line.swatch)
            {
                cairo_rectangle(cr, textX, baseline - swatch, swatch, swatch);
                canvas.fill(*line.swatch, 1.0);
                textX += swatch + 0.5 * fontSize;
            }
            selectFont(cr, line, fontSize);
            const Rgb &colour = line.kind == Line::Kind::Note ? kMutedText : kText;
            cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
            cairo_move_to(cr, textX, baseline);
            cairo_show_text(cr, line.text.c_str());
        }
        return clock;
    }

    double Legend::widestLine(cairo_t *cr, double fontSize) const
    {
        const double swatch = 0.8 * fontSize;
        double textWidth = 0.0;
        for (const Line &line : lines_)
        {
            selectFont(cr, line, fontSize);
            cairo_text_extents_t extents;
            cairo_text_extents(cr, line.text.c_str(), &extents);
            textWidth = std::max(textWidth, extents.x_advance + (line.swatch ? swatch + 0.5 * fontSize : 0.0));
        }
        return textWidth;
    }

    Vec2 Legend::leastHidingCorner(const Canvas &canvas, double boxWidth, double boxHeight) const
    {
        const double inset = kFrameWidth + 4.0;
        const std::array<Vec2, 4> corners{{{inset, inset},
                                           {canvas.width() - inset - boxWidth, inset},
                                           {inset, canvas.height() - inset - boxHeight},
                                           {canvas.width() - inset - boxWidth, canvas.height() - inset - boxHeight}}};
        std::size_t best = 0;
        double least = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < corners.size(); ++c)
        {
            const Vec2 lo = corners[c] - Vec2(Canvas::kMargin, Canvas::kMargin);
            const Vec2 hi = corners[c] + Vec2(boxWidth + Canvas::kMargin, boxHeight + Canvas::kMargin);
            const auto hidden = [&](const Vec2 &p) {
                const Vec2 q = canvas.toImage(p);
                return q.x() >= lo.x() && q.x() <= hi.x() && q.y() >= lo.y() && q.y() <= hi.y();
            };
            double weight = 0.0;
            for (const Landmark &landmark : landmarks_)
                if (std::any_of(landmark.points.begin(), landmark.points.end(), hidden))
                    weight += landmark.weight;
            if (weight < least)
            {
                least = weight;
                best = c;
            }
        }
        return corners[best];
    }
}  // namespace twinmcs::detail
