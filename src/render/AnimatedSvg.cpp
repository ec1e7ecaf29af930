// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/render/AnimatedSvg.h>

#include "Picture.h"
#include "RenderSupport.h"

#include <twinmcs/files/AtomicFile.h>
#include <twinmcs/model/NumberText.h>
#include <twinmcs/render/Renderer.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace twinmcs
{
    namespace
    {
        using detail::ImageFrame;
        using detail::Rgb;

        // The shortest animation played, s: SMIL clock values have no exponent, and 6 decimals are printed.
        constexpr double kMinPlayDuration = 1e-3;

        // A coordinate or fraction for an attribute: 6 decimals, trailing zeros dropped.
        std::string number(double value)
        {
            char text[64];
            std::snprintf(text, sizeof text, "%.6f", value);
            std::string result = text;
            const std::size_t dot = result.find('.');
            if (dot != std::string::npos)
            {
                result.erase(result.find_last_not_of('0') + 1);
                if (result.back() == '.')
                    result.pop_back();
            }
            return result == "-0" ? "0" : result;
        }

        std::string point(const Vec2 &p)
        {
            return number(p.x()) + "," + number(p.y());
        }

        // As cairo writes colours in its SVG: rgb(12.2%,46.7%,70.6%).
        std::string colour(const Rgb &c)
        {
            return "rgb(" + detail::printfNumber("%.1f%%", 100.0 * c.r) + "," +
                   detail::printfNumber("%.1f%%", 100.0 * c.g) + "," + detail::printfNumber("%.1f%%", 100.0 * c.b) +
                   ")";
        }

        // Text for XML character data or an attribute: printable ASCII, markup characters escaped.
        std::string escaped(const std::string &text)
        {
            std::string result;
            for (const char c : text)
            {
                switch (c)
                {
                    case '&':
                        result += "&amp;";
                        break;
                    case '<':
                        result += "&lt;";
                        break;
                    case '>':
                        result += "&gt;";
                        break;
                    case '"':
                        result += "&quot;";
                        break;
                    default:
                        result += (c >= 0x20 && c < 0x7f) ? c : '?';
                }
            }
            return result;
        }

        void replaceAll(std::string &text, const std::string &from, const std::string &to)
        {
            for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
                text.replace(at, from.size(), to);
        }

        // A cairo SVG document as an element of ours: without its XML declaration, and with its ids (glyphs,
        // clips, groups) prefixed so that two documents in one file do not share any.
        std::string embedded(std::string svg, const std::string &prefix)
        {
            if (svg.rfind("<?xml", 0) == 0)
                svg.erase(0, svg.find("?>") + 2);
            replaceAll(svg, " id=\"", " id=\"" + prefix);
            replaceAll(svg, "href=\"#", "href=\"#" + prefix);
            replaceAll(svg, "url(#", "url(#" + prefix);
            return svg;
        }

        /** The key frames of an animation: their count, plan times and the attributes all animations share. */
        class Timeline
        {
        public:
            Timeline(double duration, double fps, double speed) : duration_(duration)
            {
                const double wanted = std::ceil(duration * fps) + 1.0;
                count_ = static_cast<int>(std::clamp(wanted, 2.0, double(kMaxAnimationFrames)));
                std::string keyTimes;
                for (int k = 0; k < count_; ++k)
                    keyTimes += (k > 0 ? ";" : "") + number(keyTime(k));
                timing_ = " dur=\"" + number(std::max(duration / speed, kMinPlayDuration)) +
                          "s\" repeatCount=\"indefinite\"";
                linear_ = " keyTimes=\"" + keyTimes + "\" calcMode=\"linear\"" + timing_;
            }

            int count() const
            {
                return count_;
            }
            /** The plan time of frame k, s. */
            double time(int k) const
            {
                return duration_ * k / (count_ - 1);
            }
            /** The key time of frame k, in [0, 1]. */
            double keyTime(int k) const
            {
                return double(k) / (count_ - 1);
            }
            /** keyTimes, calcMode linear, dur and repeatCount, as attributes. */
            const std::string &linearAttributes() const
            {
                return linear_;
            }
            /** dur and repeatCount, as attributes. */
            const std::string &timing() const
            {
                return timing_;
            }

        private:
            double duration_;
            int count_;
            std::string timing_;
            std::string linear_;
        };

        std::string translateAnimation(const std::string &values, const Timeline &timeline)
        {
            return "<animateTransform attributeName=\"transform\" type=\"translate\" values=\"" + values + "\"" +
                   timeline.linearAttributes() + "/>";
        }

        std::string movingObstacles(const Scenario &scenario, const ImageFrame &frame, const Timeline &timeline)
        {
            std::string svg = "<g id=\"twinmcs-moving-obstacles\" fill=\"" + colour(detail::kObstacle) + "\">\n";
            for (std::size_t o = 0; o < scenario.obstacles().size(); ++o)
            {
                const Obstacle &obstacle = scenario.obstacles()[o];
                if (obstacle.motion().isStatic())
                    continue;
                svg += "<g id=\"twinmcs-obstacle-" + std::to_string(o) + "\">";
                if (obstacle.shape() == Obstacle::Shape::Circle)
                {
                    const Vec2 c = frame.toImage(obstacle.center());
                    svg += "<circle cx=\"" + number(c.x()) + "\" cy=\"" + number(c.y()) + "\" r=\"" +
                           number(obstacle.radius() * frame.scale()) + "\"/>";
                }
                else
                {
                    std::string points;
                    for (const Vec2 &p : obstacle.outline())
                        points += (points.empty() ? "" : " ") + point(frame.toImage(p));
                    svg += "<polygon points=\"" + points + "\"/>";
                }
                std::string values;
                for (int k = 0; k < timeline.count(); ++k)
                    values += (k > 0 ? ";" : "") +
                              point(frame.toImageOffset(obstacle.motion().displacementAt(timeline.time(k))));
                svg += translateAnimation(values, timeline) + "</g>\n";
            }
            return svg + "</g>\n";
        }

        std::string stickPoints(const ImageFrame &frame, const PairPose &pose, double width)
        {
            std::string points;
            for (const Vec2 &corner : detail::stickCorners(pose, width))
                points += (points.empty() ? "" : " ") + point(frame.toImage(corner));
            return points;
        }

        // One plan pair, drawn as renderScenario() draws a pair at a given time, moving along its plan.
        std::string movingPair(const Scenario &scenario, const detail::PlannedPair &pair, std::size_t index,
                               const ImageFrame &frame, const Timeline &timeline)
        {
            std::string stick, robotI, robotJ;
            for (int k = 0; k < timeline.count(); ++k)
            {
                const PairPose pose = pair.trajectory.poseAt(timeline.time(k));
                const std::string separator = k > 0 ? ";" : "";
                stick += separator + stickPoints(frame, pose, scenario.stick().width());
                robotI += separator + point(frame.toImage(pose.robotI()));
                robotJ += separator + point(frame.toImage(pose.robotJ()));
            }
            const PairPose first = pair.trajectory.poseAt(timeline.time(0));
            const std::string id = "twinmcs-pair-" + std::to_string(index);
            const std::string fill = colour(pair.colour);
            const std::string radius = number(scenario.robot().radius() * frame.scale());
            std::string svg = "<g id=\"" + id + "\" stroke=\"" + colour(detail::darker(pair.colour)) +
                              "\" stroke-width=\"" + number(detail::kPoseOutlineWidth) + "\"><title>" +
                              escaped(pair.name) + "</title>\n";
            svg += "<polygon id=\"" + id + "-stick\" points=\"" +
                   stickPoints(frame, first, scenario.stick().width()) + "\" fill=\"" + fill + "\" fill-opacity=\"" +
                   number(detail::kPoseStickAlpha) + "\"><animate attributeName=\"points\" values=\"" + stick +
                   "\"" + timeline.linearAttributes() + "/></polygon>\n";
            svg += "<g id=\"" + id + "-robot-j\" transform=\"translate(" + point(frame.toImage(first.robotJ())) +
                   ")\"><circle r=\"" + radius + "\" fill=\"" + fill + "\"/>" + translateAnimation(robotJ, timeline) +
                   "</g>\n";
            svg += "<g id=\"" + id + "-robot-i\" transform=\"translate(" + point(frame.toImage(first.robotI())) +
                   ")\"><circle r=\"" + radius + "\" fill=\"" + fill + "\"/><circle r=\"" +
                   number(detail::kRobotDotFraction * scenario.robot().radius() * frame.scale()) + "\" fill=\"" +
                   colour(detail::kBackground) + "\" fill-opacity=\"" + number(detail::kRobotDotAlpha) +
                   "\" stroke=\"none\"/>" + translateAnimation(robotI, timeline) + "</g>\n";
            return svg + "</g>\n";
        }

        // One text per key frame, each visible for the half frame either side of it.
        std::string clock(const detail::ClockSlot &slot, const Timeline &timeline)
        {
            std::string svg = "<g id=\"twinmcs-clock\" transform=\"translate(" + point(slot.baseline) +
                              ")\" font-family=\"sans-serif\" font-size=\"" + number(slot.fontSize) + "\" fill=\"" +
                              colour(detail::kText) + "\">\n";
            const int last = timeline.count() - 1;
            for (int k = 0; k <= last; ++k)
            {
                const std::string from = number((k - 0.5) / last);
                const std::string to = number((k + 0.5) / last);
                std::string values, keyTimes;
                if (k == 0)
                {
                    values = "visible;hidden;hidden";
                    keyTimes = "0;" + to + ";1";
                }
                else if (k == last)
                {
                    values = "hidden;visible;visible";
                    keyTimes = "0;" + from + ";1";
                }
                else
                {
                    values = "hidden;visible;hidden;hidden";
                    keyTimes = "0;" + from + ";" + to + ";1";
                }
                svg += std::string("<text visibility=\"") + (k == 0 ? "visible" : "hidden") + "\">t = " +
                       detail::printfNumber("%.2f", timeline.time(k)) +
                       " s<animate attributeName=\"visibility\" values=\"" + values + "\" keyTimes=\"" + keyTimes +
                       "\" calcMode=\"discrete\"" + timeline.timing() + "/></text>\n";
            }
            return svg + "</g>\n";
        }

        void checkOptions(const AnimationOptions &options)
        {
            if (!(std::isfinite(options.scale) && options.scale > 0.0))
                throw ompl::Exception("the animation scale must be finite and positive, got " +
                                      formatNumber(options.scale));
            if (!(options.fps > 0.0 && options.fps <= kMaxAnimationFps))
                throw ompl::Exception("the animation fps must be in (0, " +
                                      formatNumber(kMaxAnimationFps) + "], got " +
                                      formatNumber(options.fps));
            if (!(options.speed > 0.0 && options.speed <= kMaxAnimationSpeed))
                throw ompl::Exception("the animation speed must be in (0, " +
                                      formatNumber(kMaxAnimationSpeed) + "], got " +
                                      formatNumber(options.speed));
        }
    }  // namespace

    std::string animatedSvg(const Scenario &scenario, const Plan &plan, const AnimationOptions &options,
                            const std::string &what)
    {
        checkOptions(options);
        const int width = detail::imageSide(scenario.bounds().width(), options.scale, "width");
        const int height = detail::imageSide(scenario.bounds().height(), options.scale, "height");
        const std::vector<detail::PlannedPair> planned = detail::plannedPairs(scenario, &plan);
        const ImageFrame frame(scenario.bounds(), options.scale);
        const Timeline timeline(detail::displayDuration(planned), options.fps, options.speed);

        RenderOptions still;
        still.scale = options.scale;
        const auto layer = [&](detail::PictureLayer which) {
            return detail::drawPicture(scenario, &plan, still, width, height, ImageFormat::Svg, which, what);
        };
        const detail::Picture ground = layer(detail::PictureLayer::Ground);
        const detail::Picture marks = layer(detail::PictureLayer::Marks);
        const detail::Picture legend = layer(detail::PictureLayer::LegendWithClock);

        const std::string w = std::to_string(width), h = std::to_string(height);
        std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                          "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
                          "width=\"" +
                          w + "px\" height=\"" + h + "px\" viewBox=\"0 0 " + w + " " + h + "\" version=\"1.1\">\n";
        svg += "<title>" + escaped(scenario.name() + ": " + plan.planner + " plan, " + toString(plan.status)) +
               "</title>\n";
        svg += "<desc>twinmcs animation: " + std::to_string(timeline.count()) + " key frames over " +
               detail::printfNumber("%.2f", timeline.time(timeline.count() - 1)) + " s of plan time, played at " +
               detail::printfNumber("%g", options.speed) + "x, repeating</desc>\n";
        svg += "<g id=\"twinmcs-ground\">\n" + embedded(ground.bytes, "twinmcs-ground-") + "</g>\n";
        svg += movingObstacles(scenario, frame, timeline);
        svg += "<g id=\"twinmcs-marks\">\n" + embedded(marks.bytes, "twinmcs-marks-") + "</g>\n";
        svg += "<g id=\"twinmcs-pairs\" stroke-linejoin=\"round\">\n";
        for (std::size_t p = 0; p < planned.size(); ++p)
            svg += movingPair(scenario, planned[p], p, frame, timeline);
        svg += "</g>\n";
        svg += "<g id=\"twinmcs-legend\">\n" + embedded(legend.bytes, "twinmcs-legend-") + "</g>\n";
        if (legend.clock)
            svg += clock(*legend.clock, timeline);
        svg += "</svg>\n";
        return svg;
    }

    void renderAnimatedSvg(const Scenario &scenario, const Plan &plan, const std::string &path,
                           const AnimationOptions &options)
    {
        if (detail::imageFormatOf(path) != ImageFormat::Svg)
            throw ompl::Exception(path + ": an animation is an SVG file; the path must end in \".svg\"");
        writeFileAtomically(path, animatedSvg(scenario, plan, options, path), "");
    }
}  // namespace twinmcs
