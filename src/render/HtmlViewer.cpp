// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/render/HtmlViewer.h>

#include "RenderSupport.h"
#include "ViewerScript.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        /** A number as JSON: the shortest text that reads back the same (never NaN or infinity here). */
        std::string number(double v)
        {
            if (!std::isfinite(v))
                return "null";
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.17g", v);
            return buffer;
        }

        std::string point(const Vec2 &p)
        {
            return "[" + number(p.x()) + "," + number(p.y()) + "]";
        }

        /** `text` as a JSON string that is also safe inside a <script> element. */
        std::string jsonString(const std::string &text)
        {
            std::string out = "\"";
            for (const unsigned char c : text)
            {
                if (c == '"' || c == '\\')
                    out += std::string("\\") + static_cast<char>(c);
                else if (c < 0x20 || c == '<' || c == '>' || c == '&')
                {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
                    out += buffer;
                }
                else
                    out += static_cast<char>(c);
            }
            return out + "\"";
        }

        /** `text` for HTML element content. */
        std::string html(const std::string &text)
        {
            std::string out;
            for (const char c : text)
                out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
            return out;
        }

        std::string colour(const detail::Rgb &c)
        {
            char buffer[16];
            std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<int>(std::lround(c.r * 255.0)),
                          static_cast<int>(std::lround(c.g * 255.0)), static_cast<int>(std::lround(c.b * 255.0)));
            return buffer;
        }

        std::string motionJson(const ObstacleMotion &m)
        {
            switch (m.type())
            {
                case ObstacleMotion::Type::Static:
                    return "{\"type\":\"static\"}";
                case ObstacleMotion::Type::Linear:
                    return "{\"type\":\"linear\",\"velocity\":" + point(m.velocity()) + "}";
                case ObstacleMotion::Type::Waypoints:
                    break;
            }
            std::string points;
            for (const Vec2 &p : m.points())
                points += (points.empty() ? "" : ",") + point(p);
            const char *cycle = m.cycle() == ObstacleMotion::Cycle::Loop       ? "loop"
                                : m.cycle() == ObstacleMotion::Cycle::PingPong ? "pingpong"
                                                                               : "stop";
            return "{\"type\":\"waypoints\",\"points\":[" + points + "],\"speed\":" + number(m.speed()) +
                   ",\"cycle\":\"" + cycle + "\"}";
        }

        std::string obstacleJson(const Obstacle &o)
        {
            if (o.shape() == Obstacle::Shape::Circle)
                return "{\"type\":\"circle\",\"c\":" + point(o.center()) + ",\"r\":" + number(o.radius()) +
                       ",\"motion\":" + motionJson(o.motion()) + "}";
            std::string points;
            for (const Vec2 &p : o.outline())
                points += (points.empty() ? "" : ",") + point(p);
            return "{\"type\":\"polygon\",\"points\":[" + points + "],\"motion\":" + motionJson(o.motion()) + "}";
        }

        std::string placementJson(const PairPlacement &p)
        {
            return "[" + point(p.i) + "," + point(p.j) + "]";
        }

        const PairSpec *specOf(const Scenario &scenario, const std::string &name)
        {
            for (const PairSpec &spec : scenario.pairs())
                if (spec.name() == name)
                    return &spec;
            return nullptr;
        }

        /** The metrics table: one column per pair, one row per metric any pair has. */
        std::string metricsTable(const Plan &plan, const std::vector<detail::PlannedPair> &pairs)
        {
            std::vector<std::string> keys;
            for (const auto &[pair, values] : plan.metrics)
                for (const auto &[key, value] : values)
                    if (std::find(keys.begin(), keys.end(), key) == keys.end())
                        keys.push_back(key);
            std::ostringstream out;
            out << "<table id=\"metrics\"><tr><th>metric</th>";
            for (const detail::PlannedPair &pair : pairs)
                out << "<th><span class=\"swatch\" style=\"background:" << colour(pair.colour) << "\"></span>"
                    << html(pair.name) << "</th>";
            out << "</tr>\n";
            for (const std::string &key : keys)
            {
                out << "<tr><td>" << html(key) << "</td>";
                for (const detail::PlannedPair &pair : pairs)
                {
                    const auto found = plan.metrics.find(pair.name);
                    out << "<td>";
                    if (found != plan.metrics.end() && found->second.count(key))
                        out << html(detail::printfNumber("%.6g", found->second.at(key)));
                    else
                        out << "&ndash;";
                    out << "</td>";
                }
                out << "</tr>\n";
            }
            out << "</table>\n";
            return out.str();
        }
    }  // namespace

    std::string writeHtmlViewer(const Scenario &scenario, const Plan &plan)
    {
        const std::vector<detail::PlannedPair> planned = detail::plannedPairs(scenario, &plan);
        const bool moving = scenario.hasMovingObstacles();
        double duration = 0.0;
        for (const detail::PlannedPair &p : planned)
            duration = std::max(duration, p.trajectory.endTime());
        if (duration <= 0.0 && moving)
            duration = detail::kDefaultTrackDuration;

        const WorldBounds &b = scenario.bounds();
        std::ostringstream json;
        json << "{\"bounds\":[" << number(b.xmin()) << "," << number(b.ymin()) << "," << number(b.xmax()) << ","
             << number(b.ymax()) << "],\"robot\":{\"radius\":" << number(scenario.robot().radius())
             << "},\"stick\":{\"width\":" << number(scenario.stick().width()) << "},\"duration\":" << number(duration)
             << ",\"obstacles\":[";
        for (std::size_t k = 0; k < scenario.obstacles().size(); ++k)
            json << (k ? "," : "") << obstacleJson(scenario.obstacles()[k]);
        json << "],\"pairs\":[";
        for (std::size_t k = 0; k < planned.size(); ++k)
        {
            const detail::PlannedPair &p = planned[k];
            const detail::Rgb light{0.6 + 0.4 * p.colour.r, 0.6 + 0.4 * p.colour.g, 0.6 + 0.4 * p.colour.b};
            json << (k ? "," : "") << "{\"name\":" << jsonString(p.name) << ",\"colour\":\"" << colour(p.colour)
                 << "\",\"light\":\"" << colour(light) << "\",\"waypoints\":[";
            const std::vector<Waypoint> &ws = p.trajectory.waypoints();
            for (std::size_t w = 0; w < ws.size(); ++w)
            {
                json << (w ? "," : "") << "[";
                for (std::size_t c = 0; c < 5; ++c)
                    json << (c ? "," : "") << number(ws[w][c]);
                json << "]";
            }
            json << "]";
            if (const PairSpec *spec = specOf(scenario, p.name))
                json << ",\"start\":" << placementJson(spec->start()) << ",\"goal\":" << placementJson(spec->goal());
            json << "}";
        }
        json << "]}";

        std::ostringstream page;
        page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>twinmcs: "
             << html(scenario.name()) << "</title>\n<style>" << detail::kViewerStyle << "</style>\n</head>\n<body>\n"
             << "<h1>" << html(scenario.name()) << "</h1>\n<div>planner " << html(plan.planner) << ", seed "
             << plan.seed << ", status " << toString(plan.status) << ", planning time "
             << html(detail::printfNumber("%.3f", plan.planningTime)) << " s"
             << (plan.message.empty() ? "" : ": " + html(plan.message)) << "</div>\n"
             << "<div id=\"controls\"><button id=\"play\">Play</button>"
             << "<input id=\"time\" type=\"range\" min=\"0\" max=\"" << number(duration)
             << "\" step=\"any\" value=\"0\"><span id=\"clock\">0.00 s</span><span>of "
             << html(detail::printfNumber("%.2f", duration)) << " s</span><label>speed <select id=\"speed\">";
        for (const char *speed : {"0.25", "0.5", "1", "2", "4", "8"})
            page << "<option" << (std::string(speed) == "1" ? " selected" : "") << ">" << speed << "</option>";
        page << "</select></label></div>\n<canvas id=\"world\"></canvas>\n"
             << metricsTable(plan, planned) << "<pre id=\"state\"></pre>\n"
             << "<script id=\"data\" type=\"application/json\">" << json.str() << "</script>\n"
             << "<script>" << detail::kViewerScript << "</script>\n</body>\n</html>\n";
        return page.str();
    }
}  // namespace twinmcs
