// SPDX-License-Identifier: BSD-3-Clause
#include "Picture.h"

#include <twinmcs/model/ObstacleMotion.h>
#include <twinmcs/model/PairTrajectory.h>

#include <ompl/util/Exception.h>

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace twinmcs::detail
{
    namespace
    {
        // Instants drawn between a pair's start and end.
        constexpr int kGhostCount = 4;
        // Largest step when sampling a segment of a plan: heading (rad) and robot travel (world px).
        constexpr double kMaxHeadingStep = 3.0 * kPi / 180.0;
        constexpr double kMaxTravelStep = 2.0;
        constexpr int kMaxSamplesPerSegment = 256;
        // Image coordinates are kept within this (px) before they reach cairo, whose fixed-point range is
        // about +-8e6; shapes wholly outside the image (grown by kMargin) are not drawn.
        constexpr double kSafeCoordinate = 1.0e6;
        constexpr double kMargin = 16.0;
        // Pairs listed by name in the legend; the others are counted.
        constexpr std::size_t kLegendPairs = 10;
        constexpr std::size_t kLegendTextLength = 48;

        struct CairoDeleter
        {
            void operator()(cairo_t *cr) const
            {
                cairo_destroy(cr);
            }
            void operator()(cairo_surface_t *surface) const
            {
                cairo_surface_destroy(surface);
            }
        };
        using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
        using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;

        cairo_status_t appendBytes(void *closure, const unsigned char *data, unsigned int length)
        {
            static_cast<std::string *>(closure)->append(reinterpret_cast<const char *>(data), length);
            return CAIRO_STATUS_SUCCESS;
        }

        /** Maps world points (px, y up) to image points (px, y down) and builds cairo paths from them. */
        class Canvas
        {
        public:
            Canvas(cairo_t *cr, const ImageFrame &frame, int width, int height)
              : cr_(cr), frame_(frame), width_(width), height_(height)
            {
            }

            cairo_t *cr() const
            {
                return cr_;
            }
            int width() const
            {
                return width_;
            }
            int height() const
            {
                return height_;
            }
            double scale() const
            {
                return frame_.scale();
            }

            Vec2 toImage(const Vec2 &p) const
            {
                return frame_.toImage(p);
            }

            void circlePath(const Vec2 &centre, double radius) const
            {
                const Vec2 c = toImage(centre);
                const double r = radius * scale();
                if (!nearImage(c - Vec2(r, r), c + Vec2(r, r)))
                    return;
                cairo_new_sub_path(cr_);
                cairo_arc(cr_, c.x(), c.y(), r, 0.0, 2.0 * kPi);
                cairo_close_path(cr_);
            }

            void polygonPath(const std::vector<Vec2> &points) const
            {
                std::vector<Vec2> image;
                image.reserve(points.size());
                for (const Vec2 &p : points)
                    image.push_back(toImage(p));
                if (image.empty() || !nearImage(lowerCorner(image), upperCorner(image)))
                    return;
                cairo_new_sub_path(cr_);
                for (const Vec2 &p : image)
                {
                    const Vec2 q = clamped(p);
                    cairo_line_to(cr_, q.x(), q.y());
                }
                cairo_close_path(cr_);
            }

            /** An open polyline; segments beyond the safe range are clipped to it. */
            void polylinePath(const std::vector<Vec2> &points) const
            {
                if (points.size() < 2)
                    return;
                bool joined = false;
                Vec2 last = Vec2::Zero();
                for (std::size_t k = 1; k < points.size(); ++k)
                {
                    Vec2 a = toImage(points[k - 1]);
                    Vec2 b = toImage(points[k]);
                    if (!clip(a, b))
                    {
                        joined = false;
                        continue;
                    }
                    if (!joined || (last - a).norm() > 1e-9)
                        cairo_move_to(cr_, a.x(), a.y());
                    cairo_line_to(cr_, b.x(), b.y());
                    last = b;
                    joined = true;
                }
            }

            void fill(const Rgb &c, double alpha) const
            {
                cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
                cairo_fill(cr_);
            }

            void fillKeepingPath(const Rgb &c, double alpha) const
            {
                cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
                cairo_fill_preserve(cr_);
            }

            void stroke(const Rgb &c, double alpha, double width) const
            {
                cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
                cairo_set_line_width(cr_, width);
                cairo_stroke(cr_);
            }

            void dashedStroke(const Rgb &c, double alpha, double width) const
            {
                const double dashes[] = {4.0, 3.0};
                cairo_set_dash(cr_, dashes, 2, 0.0);
                stroke(c, alpha, width);
                cairo_set_dash(cr_, nullptr, 0, 0.0);
            }

        private:
            static Vec2 lowerCorner(const std::vector<Vec2> &points)
            {
                Vec2 lo = points.front();
                for (const Vec2 &p : points)
                    lo = lo.cwiseMin(p);
                return lo;
            }

            static Vec2 upperCorner(const std::vector<Vec2> &points)
            {
                Vec2 hi = points.front();
                for (const Vec2 &p : points)
                    hi = hi.cwiseMax(p);
                return hi;
            }

            bool nearImage(const Vec2 &lo, const Vec2 &hi) const
            {
                return hi.x() >= -kMargin && hi.y() >= -kMargin && lo.x() <= width_ + kMargin &&
                       lo.y() <= height_ + kMargin;
            }

            static Vec2 clamped(const Vec2 &p)
            {
                return p.cwiseMax(Vec2(-kSafeCoordinate, -kSafeCoordinate))
                    .cwiseMin(Vec2(kSafeCoordinate, kSafeCoordinate));
            }

            // Liang-Barsky: cuts segment ab to the safe square; false if nothing of it is left.
            static bool clip(Vec2 &a, Vec2 &b)
            {
                const Vec2 d = b - a;
                double lo = 0.0;
                double hi = 1.0;
                for (int axis = 0; axis < 2; ++axis)
                {
                    const double p[2] = {-d[axis], d[axis]};
                    const double q[2] = {a[axis] + kSafeCoordinate, kSafeCoordinate - a[axis]};
                    for (int side = 0; side < 2; ++side)
                    {
                        if (p[side] == 0.0)
                        {
                            if (q[side] < 0.0)
                                return false;
                            continue;
                        }
                        const double r = q[side] / p[side];
                        if (p[side] < 0.0)
                            lo = std::max(lo, r);
                        else
                            hi = std::min(hi, r);
                    }
                }
                if (lo > hi)
                    return false;
                const Vec2 start = a;
                a = start + lo * d;
                b = start + hi * d;
                return true;
            }

            cairo_t *cr_;
            ImageFrame frame_;
            int width_;
            int height_;
        };

        // ---- obstacles ----

        void obstaclePath(const Canvas &canvas, const Obstacle &obstacle, const Vec2 &displacement)
        {
            if (obstacle.shape() == Obstacle::Shape::Circle)
            {
                canvas.circlePath(obstacle.center() + displacement, obstacle.radius());
                return;
            }
            std::vector<Vec2> points;
            points.reserve(obstacle.outline().size());
            for (const Vec2 &p : obstacle.outline())
                points.push_back(p + displacement);
            canvas.polygonPath(points);
        }

        // The point a track follows: the centre of a circle or rectangle, a polygon's area centroid (t = 0).
        Vec2 visualCentre(const Obstacle &obstacle)
        {
            const std::vector<Vec2> &points = obstacle.outline();
            if (obstacle.shape() != Obstacle::Shape::Polygon || points.size() < 3)
                return obstacle.center();
            double area = 0.0;
            Vec2 sum = Vec2::Zero();
            const Vec2 &origin = points.front();
            for (std::size_t k = 0; k < points.size(); ++k)
            {
                const Vec2 a = points[k] - origin;
                const Vec2 b = points[(k + 1) % points.size()] - origin;
                const double cross = a.x() * b.y() - a.y() * b.x();
                area += cross;
                sum += cross * (a + b);
            }
            if (std::abs(area) < 1e-12)
                return obstacle.center();
            return origin + sum / (3.0 * area);
        }

        void drawArrowHead(const Canvas &canvas, const Vec2 &from, const Vec2 &to)
        {
            const Vec2 a = canvas.toImage(from);
            const Vec2 b = canvas.toImage(to);
            const Vec2 d = b - a;
            if (d.norm() < 1e-9 || !b.allFinite() || b.cwiseAbs().maxCoeff() > kSafeCoordinate)
                return;
            const Vec2 u = d / d.norm();
            const Vec2 n(-u.y(), u.x());
            const Vec2 base = b - kArrowLength * u;
            cairo_t *cr = canvas.cr();
            cairo_move_to(cr, b.x(), b.y());
            cairo_line_to(cr, base.x() + 0.4 * kArrowLength * n.x(), base.y() + 0.4 * kArrowLength * n.y());
            cairo_line_to(cr, base.x() - 0.4 * kArrowLength * n.x(), base.y() - 0.4 * kArrowLength * n.y());
            cairo_close_path(cr);
            canvas.fill(kTrack, 1.0);
        }

        // A moving obstacle's track (dashed), with an arrow and an outline ghost where it ends.
        void drawTrack(const Canvas &canvas, const Obstacle &obstacle, double duration)
        {
            const ObstacleMotion &motion = obstacle.motion();
            const Vec2 centre = visualCentre(obstacle);
            std::vector<Vec2> track;
            Vec2 endDisplacement = Vec2::Zero();
            if (motion.type() == ObstacleMotion::Type::Linear)
            {
                endDisplacement = motion.velocity() * duration;
                track = {centre, centre + endDisplacement};
            }
            else if (motion.type() == ObstacleMotion::Type::Waypoints)
            {
                const Vec2 &first = motion.points().front();
                for (const Vec2 &p : motion.points())
                    track.push_back(centre + (p - first));
                endDisplacement = motion.points().back() - first;
            }
            if (track.size() < 2)
                return;
            canvas.polylinePath(track);
            canvas.dashedStroke(kTrack, 1.0, kTrackWidth);
            const bool loop =
                motion.type() == ObstacleMotion::Type::Waypoints && motion.cycle() == ObstacleMotion::Cycle::Loop;
            if (loop)
            {
                // The track ends where it starts, under the obstacle: arrows along the way instead.
                for (std::size_t k = 1; k < track.size(); ++k)
                    drawArrowHead(canvas, track[k - 1], 0.5 * (track[k - 1] + track[k]));
            }
            else
                drawArrowHead(canvas, track[track.size() - 2], track.back());
            if (endDisplacement.norm() * canvas.scale() > 1.0)
            {
                obstaclePath(canvas, obstacle, endDisplacement);
                canvas.dashedStroke(kTrack, 1.0, kTrackWidth);
            }
        }

        // ---- pairs ----

        enum class PoseStyle
        {
            Start,
            Goal,
            Ghost,
            Current
        };

        void stickPath(const Canvas &canvas, const PairPose &pose, double width)
        {
            const std::array<Vec2, 4> corners = stickCorners(pose, width);
            canvas.polygonPath({corners.begin(), corners.end()});
        }

        // The stick's two long sides outside the robot discs (the whole outline if the stick is wider).
        void ghostStickSides(const Canvas &canvas, const PairPose &pose, const Scenario &scenario)
        {
            const double radius = scenario.robot().radius();
            const double halfWidth = 0.5 * scenario.stick().width();
            if (halfWidth >= radius)
            {
                stickPath(canvas, pose, scenario.stick().width());
                return;
            }
            const double trim = std::sqrt(radius * radius - halfWidth * halfWidth);
            const double halfLength = 0.5 * pose.separation - trim;
            if (halfLength <= 0.0)
                return;
            const Vec2 a = halfLength * pose.axis();
            const Vec2 n = halfWidth * Vec2(-pose.axis().y(), pose.axis().x());
            canvas.polylinePath({pose.center - a - n, pose.center + a - n});
            canvas.polylinePath({pose.center - a + n, pose.center + a + n});
        }

        void drawPose(const Canvas &canvas, const PairPose &pose, const Scenario &scenario, const Rgb &colour,
                      PoseStyle style)
        {
            const double radius = scenario.robot().radius();
            const auto robots = [&] {
                canvas.circlePath(pose.robotI(), radius);
                canvas.circlePath(pose.robotJ(), radius);
            };
            cairo_t *cr = canvas.cr();
            switch (style)
            {
                case PoseStyle::Start:
                    // Hollow: outlines over white, the stick's ends hidden under the robots.
                    stickPath(canvas, pose, scenario.stick().width());
                    canvas.fillKeepingPath(kBackground, 0.6);
                    canvas.stroke(colour, 1.0, kMarkerWidth);
                    robots();
                    canvas.fillKeepingPath(kBackground, 1.0);
                    canvas.stroke(colour, 1.0, kMarkerWidth);
                    break;
                case PoseStyle::Goal:
                    // Filled: the union of stick and robots in one translucent tone.
                    cairo_push_group(cr);
                    stickPath(canvas, pose, scenario.stick().width());
                    canvas.fill(colour, 1.0);
                    robots();
                    canvas.fill(colour, 1.0);
                    cairo_pop_group_to_source(cr);
                    cairo_paint_with_alpha(cr, 0.45);
                    break;
                case PoseStyle::Ghost:
                    // The outline of the union, faint: the stick's sides end where they enter the robots.
                    ghostStickSides(canvas, pose, scenario);
                    robots();
                    canvas.stroke(colour, 0.45, kGhostWidth);
                    break;
                case PoseStyle::Current:
                    stickPath(canvas, pose, scenario.stick().width());
                    canvas.fillKeepingPath(colour, kPoseStickAlpha);
                    canvas.stroke(darker(colour), 1.0, kPoseOutlineWidth);
                    robots();
                    canvas.fillKeepingPath(colour, 1.0);
                    canvas.stroke(darker(colour), 1.0, kPoseOutlineWidth);
                    // A light dot marks robot i, so that the stick's heading can be read.
                    canvas.circlePath(pose.robotI(), kRobotDotFraction * radius);
                    canvas.fill(kBackground, kRobotDotAlpha);
                    break;
            }
        }

        // The robots' traces along the interpolation, sampled finely enough that turns show as curves.
        void drawTraces(const Canvas &canvas, const PairTrajectory &trajectory, const Rgb &colour)
        {
            std::vector<Vec2> traceI{trajectory.poseAtWaypoint(0).robotI()};
            std::vector<Vec2> traceJ{trajectory.poseAtWaypoint(0).robotJ()};
            std::vector<Vec2> centres{trajectory.poseAtWaypoint(0).center};
            for (std::size_t k = 0; k < trajectory.segmentCount(); ++k)
            {
                const PairPose from = trajectory.poseAtWaypoint(k);
                const PairPose to = trajectory.poseAtWaypoint(k + 1);
                const double turn = std::abs(PairTrajectory::headingDelta(from.heading, to.heading));
                const double travel = (to.center - from.center).norm() +
                                      0.5 * std::max(from.separation, to.separation) * turn +
                                      std::abs(to.separation - from.separation);
                const double steps = std::ceil(std::max(turn / kMaxHeadingStep, travel / kMaxTravelStep));
                const int n = static_cast<int>(std::clamp(steps, 1.0, double(kMaxSamplesPerSegment)));
                for (int s = 1; s <= n; ++s)
                {
                    const PairPose pose = PairTrajectory::interpolate(from, to, double(s) / n);
                    traceI.push_back(pose.robotI());
                    traceJ.push_back(pose.robotJ());
                }
                centres.push_back(to.center);
            }
            canvas.polylinePath(traceI);
            canvas.polylinePath(traceJ);
            canvas.stroke(colour, 0.55, kTraceWidth);
            canvas.polylinePath(centres);
            canvas.stroke(colour, 1.0, kPathWidth);
        }

        // ---- legend ----

        std::string printable(const std::string &text)
        {
            std::string result;
            for (const char c : text.substr(0, kLegendTextLength))
                result += (c >= 0x20 && c < 0x7f) ? c : '?';
            if (text.size() > kLegendTextLength)
                result += "...";
            return result;
        }

        /** Something drawn, by some of its points (world px), and how much hiding it matters. */
        struct Landmark
        {
            std::vector<Vec2> points;
            double weight;
        };

        struct LegendLine
        {
            enum class Kind
            {
                Title,
                Text,
                Note,
                // Room for a clock that is drawn elsewhere: `text` is only measured.
                Clock
            };
            std::string text;
            Kind kind{Kind::Text};
            std::optional<Rgb> swatch;
        };

        // `clock`: the widest text of the clock line to keep room for, or empty for none.
        std::vector<LegendLine> legendLines(const Scenario &scenario, const Plan *plan, const RenderOptions &options,
                                            const std::string &clock)
        {
            std::vector<LegendLine> lines;
            lines.push_back({printable(scenario.name()), LegendLine::Kind::Title, std::nullopt});
            if (plan != nullptr)
                lines.push_back({"planner: " + printable(plan->planner) + "   status: " + toString(plan->status),
                                 LegendLine::Kind::Text, std::nullopt});
            if (!clock.empty())
                lines.push_back({clock, LegendLine::Kind::Clock, std::nullopt});
            else if (options.time >= 0.0)
                lines.push_back(
                    {"t = " + formatNumber("%.2f", options.time) + " s", LegendLine::Kind::Text, std::nullopt});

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
                            text += "   path " + formatNumber("%.1f", length->second) + " px";
                    }
                }
                lines.push_back({text, LegendLine::Kind::Text, pairColour(k)});
            }
            if (names.size() > kLegendPairs)
                lines.push_back({"and " + std::to_string(names.size() - kLegendPairs) + " more pairs",
                                 LegendLine::Kind::Text, std::nullopt});
            lines.push_back({"start: hollow   goal: filled", LegendLine::Kind::Note, std::nullopt});
            return lines;
        }

        void selectFont(cairo_t *cr, const LegendLine &line, double fontSize)
        {
            const bool bold = line.kind == LegendLine::Kind::Title;
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                                   bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(cr, fontSize);
        }

        // Draws the legend in the image corner where it hides the least weight of landmarks; returns where
        // its clock line is, if it has one.
        std::optional<ClockSlot> drawLegend(const Canvas &canvas, const std::vector<LegendLine> &lines,
                                            const std::vector<Landmark> &landmarks)
        {
            cairo_t *cr = canvas.cr();
            const double fontSize = std::clamp(5.5 * canvas.scale(), 10.0, 14.0);
            const double lineHeight = 1.4 * fontSize;
            const double pad = 0.6 * fontSize;
            const double swatch = 0.8 * fontSize;
            double textWidth = 0.0;
            for (const LegendLine &line : lines)
            {
                selectFont(cr, line, fontSize);
                cairo_text_extents_t extents;
                cairo_text_extents(cr, line.text.c_str(), &extents);
                textWidth = std::max(textWidth, extents.x_advance + (line.swatch ? swatch + 0.5 * fontSize : 0.0));
            }
            const double boxWidth = textWidth + 2.0 * pad;
            const double boxHeight = lines.size() * lineHeight + 2.0 * pad - 0.3 * fontSize;
            const double inset = kFrameWidth + 4.0;
            const std::array<Vec2, 4> corners{{{inset, inset},
                                               {canvas.width() - inset - boxWidth, inset},
                                               {inset, canvas.height() - inset - boxHeight},
                                               {canvas.width() - inset - boxWidth,
                                                canvas.height() - inset - boxHeight}}};
            std::size_t best = 0;
            double least = std::numeric_limits<double>::infinity();
            for (std::size_t c = 0; c < corners.size(); ++c)
            {
                const Vec2 lo = corners[c] - Vec2(kMargin, kMargin);
                const Vec2 hi = corners[c] + Vec2(boxWidth + kMargin, boxHeight + kMargin);
                const auto hidden = [&](const Vec2 &p) {
                    const Vec2 q = canvas.toImage(p);
                    return q.x() >= lo.x() && q.x() <= hi.x() && q.y() >= lo.y() && q.y() <= hi.y();
                };
                double weight = 0.0;
                for (const Landmark &landmark : landmarks)
                    if (std::any_of(landmark.points.begin(), landmark.points.end(), hidden))
                        weight += landmark.weight;
                if (weight < least)
                {
                    least = weight;
                    best = c;
                }
            }
            const double x = corners[best].x();
            const double y = corners[best].y();
            cairo_rectangle(cr, x, y, boxWidth, boxHeight);
            canvas.fillKeepingPath(kBackground, 0.85);
            canvas.stroke(kFrame, 1.0, 1.0);
            std::optional<ClockSlot> clock;
            for (std::size_t k = 0; k < lines.size(); ++k)
            {
                const LegendLine &line = lines[k];
                const double baseline = y + pad + k * lineHeight + fontSize;
                double textX = x + pad;
                if (line.kind == LegendLine::Kind::Clock)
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
                const Rgb &colour = line.kind == LegendLine::Kind::Note ? kMutedText : kText;
                cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
                cairo_move_to(cr, textX, baseline);
                cairo_show_text(cr, line.text.c_str());
            }
            return clock;
        }

        // ---- the whole picture ----

        // Parts of the picture the legend should not hide: obstacles and start and goal markers count
        // kSolidWeight each, a sample point of a path 1.
        std::vector<Landmark> landmarks(const Scenario &scenario, const std::vector<PlannedPair> &planned,
                                        const RenderOptions &options)
        {
            constexpr double kSolidWeight = 20.0;
            constexpr int kSamples = 32;
            std::vector<Landmark> result;
            const double obstacleTime = std::max(options.time, 0.0);
            for (const Obstacle &obstacle : scenario.obstacles())
            {
                const Vec2 d = obstacle.motion().displacementAt(obstacleTime);
                Landmark landmark{{obstacle.center() + d}, kSolidWeight};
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

        // The static drawing, one layer of it; returns the legend's clock slot, if it has one.
        std::optional<ClockSlot> draw(const Canvas &canvas, const Scenario &scenario, const Plan *plan,
                                      const RenderOptions &options, PictureLayer layer)
        {
            const std::vector<PlannedPair> planned = plannedPairs(scenario, plan);
            cairo_t *cr = canvas.cr();
            cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
            cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
            const double duration = std::max(displayDuration(planned), options.time);
            if (layer == PictureLayer::LegendWithClock)
            {
                const std::string widest = "t = " + formatNumber("%.2f", duration) + " s";
                return drawLegend(canvas, legendLines(scenario, plan, options, widest),
                                  landmarks(scenario, planned, options));
            }
            const bool whole = layer == PictureLayer::Whole;
            if (layer != PictureLayer::Marks)
            {
                cairo_set_source_rgb(cr, kBackground.r, kBackground.g, kBackground.b);
                cairo_paint(cr);
                const double obstacleTime = std::max(options.time, 0.0);
                for (const Obstacle &obstacle : scenario.obstacles())
                    if (!obstacle.motion().isStatic())
                        drawTrack(canvas, obstacle, duration);
                for (const Obstacle &obstacle : scenario.obstacles())
                    if (whole || obstacle.motion().isStatic())
                        obstaclePath(canvas, obstacle, obstacle.motion().displacementAt(obstacleTime));
                canvas.fill(kObstacle, 1.0);
                if (layer == PictureLayer::Ground)
                    return std::nullopt;
            }

            cairo_rectangle(cr, 0.5 * kFrameWidth, 0.5 * kFrameWidth, canvas.width() - kFrameWidth,
                            canvas.height() - kFrameWidth);
            canvas.stroke(kFrame, 1.0, kFrameWidth);

            for (std::size_t k = 0; k < scenario.pairs().size(); ++k)
            {
                const PairSpec &spec = scenario.pairs()[k];
                drawPose(canvas, PairPose::fromPlacement(spec.goal()), scenario, pairColour(k), PoseStyle::Goal);
                drawPose(canvas, PairPose::fromPlacement(spec.start()), scenario, pairColour(k), PoseStyle::Start);
            }
            for (const PlannedPair &pair : planned)
                drawTraces(canvas, pair.trajectory, pair.colour);

            if (options.time >= 0.0 || !whole)
            {
                // Every pair where it is at that time: on its plan, or at its start without one. The marks
                // of an animation have the pairs without a plan only: the others move.
                for (std::size_t k = 0; k < scenario.pairs().size(); ++k)
                {
                    const PairSpec &spec = scenario.pairs()[k];
                    if (!planHasPair(plan, spec.name()))
                        drawPose(canvas, PairPose::fromPlacement(spec.start()), scenario, pairColour(k),
                                 PoseStyle::Current);
                }
                if (!whole)
                    return std::nullopt;
                for (const PlannedPair &pair : planned)
                    drawPose(canvas, pair.trajectory.poseAt(options.time), scenario, pair.colour, PoseStyle::Current);
            }
            else
            {
                for (const PlannedPair &pair : planned)
                {
                    const double start = pair.trajectory.startTime();
                    const double span = pair.trajectory.endTime() - start;
                    for (int g = 1; g <= kGhostCount && span > 0.0; ++g)
                        drawPose(canvas, pair.trajectory.poseAt(start + span * g / (kGhostCount + 1)), scenario,
                                 pair.colour, PoseStyle::Ghost);
                }
                for (const PlannedPair &pair : planned)
                    drawPose(canvas, pair.trajectory.poseAt(pair.trajectory.endTime()), scenario, pair.colour,
                             PoseStyle::Current);
            }
            return drawLegend(canvas, legendLines(scenario, plan, options, ""), landmarks(scenario, planned, options));
        }

        void checkStatus(cairo_status_t status, const std::string &what)
        {
            if (status != CAIRO_STATUS_SUCCESS)
                throw ompl::Exception(what + ": cannot draw: " + cairo_status_to_string(status));
        }
    }  // namespace

    Picture drawPicture(const Scenario &scenario, const Plan *plan, const RenderOptions &options, int width,
                        int height, ImageFormat format, PictureLayer layer, const std::string &what)
    {
        const ImageFrame frame(scenario.bounds(), options.scale);
        Picture picture;
        if (format == ImageFormat::Png)
        {
            SurfacePtr surface(cairo_image_surface_create(
                layer == PictureLayer::Whole || layer == PictureLayer::Ground ? CAIRO_FORMAT_RGB24 : CAIRO_FORMAT_ARGB32,
                width, height));
            checkStatus(cairo_surface_status(surface.get()), what);
            {
                CairoPtr cr(cairo_create(surface.get()));
                picture.clock = draw(Canvas(cr.get(), frame, width, height), scenario, plan, options, layer);
                checkStatus(cairo_status(cr.get()), what);
            }
            checkStatus(cairo_surface_write_to_png_stream(surface.get(), appendBytes, &picture.bytes), what);
        }
        else
        {
            SurfacePtr surface(cairo_svg_surface_create_for_stream(appendBytes, &picture.bytes, width, height));
            checkStatus(cairo_surface_status(surface.get()), what);
            cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
            {
                CairoPtr cr(cairo_create(surface.get()));
                picture.clock = draw(Canvas(cr.get(), frame, width, height), scenario, plan, options, layer);
                checkStatus(cairo_status(cr.get()), what);
            }
            cairo_surface_finish(surface.get());
            checkStatus(cairo_surface_status(surface.get()), what);
        }
        return picture;
    }
}  // namespace twinmcs::detail
