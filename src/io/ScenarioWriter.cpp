// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/io/ScenarioWriter.h>

#include <array>
#include <charconv>
#include <cstddef>
#include <sstream>
#include <vector>

namespace twinmcs
{
    namespace
    {
        // The shortest digits that read back as `value`; fixed notation (the loader's plain decimal form)
        // unless that needs more than the buffer, as for 1e-300, where the exponent form is used.
        std::string number(double value)
        {
            std::array<char, 64> buffer{};
            auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed);
            if (result.ec != std::errc())
                result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
            return std::string(buffer.data(), result.ptr);
        }

        std::string point(const Vec2 &p)
        {
            return "[" + number(p.x()) + ", " + number(p.y()) + "]";
        }

        std::string points(const std::vector<Vec2> &list)
        {
            std::string out = "[";
            for (std::size_t k = 0; k < list.size(); ++k)
                out += (k == 0 ? "" : ", ") + point(list[k]);
            return out + "]";
        }

        // Names are [A-Za-z0-9_.-]+; one that YAML would not read as that plain string (null, a number) is quoted.
        std::string name(const std::string &text)
        {
            const bool letterFirst = !text.empty() && ((text.front() >= 'A' && text.front() <= 'Z') ||
                                                       (text.front() >= 'a' && text.front() <= 'z'));
            const bool nullWord = text == "null" || text == "Null" || text == "NULL";
            return letterFirst && !nullWord ? text : "\"" + text + "\"";
        }

        const char *cycleName(ObstacleMotion::Cycle cycle)
        {
            switch (cycle)
            {
                case ObstacleMotion::Cycle::Loop:
                    return "loop";
                case ObstacleMotion::Cycle::PingPong:
                    return "pingpong";
                case ObstacleMotion::Cycle::Stop:
                    break;
            }
            return "stop";
        }

        // ", motion: {...}" for a moving obstacle, nothing for a static one.
        std::string motion(const ObstacleMotion &m)
        {
            switch (m.type())
            {
                case ObstacleMotion::Type::Static:
                    break;
                case ObstacleMotion::Type::Linear:
                    return ", motion: {type: linear, velocity: " + point(m.velocity()) + "}";
                case ObstacleMotion::Type::Waypoints:
                {
                    // A loop's points end with its first point again, which the model appended.
                    std::vector<Vec2> track = m.points();
                    if (m.cycle() == ObstacleMotion::Cycle::Loop)
                        track.pop_back();
                    return ", motion: {type: waypoints, points: " + points(track) + ", speed: " + number(m.speed()) +
                           ", cycle: " + cycleName(m.cycle()) + "}";
                }
            }
            return "";
        }

        std::string obstacle(const Obstacle &o)
        {
            switch (o.shape())
            {
                case Obstacle::Shape::Circle:
                    return "{type: circle, center: " + point(o.center()) + ", radius: " + number(o.radius()) +
                           motion(o.motion()) + "}";
                case Obstacle::Shape::Rectangle:
                    return "{type: rectangle, center: " + point(o.center()) + ", size: " + point(o.size()) +
                           (o.angle() == 0.0 ? std::string() : ", angle: " + number(o.angle())) +
                           motion(o.motion()) + "}";
                case Obstacle::Shape::Polygon:
                    break;
            }
            return "{type: polygon, points: " + points(o.outline()) + motion(o.motion()) + "}";
        }
    }  // namespace

    std::string writeScenarioYaml(const Scenario &scenario)
    {
        std::ostringstream out;
        const WorldBounds &b = scenario.bounds();
        out << "name: " << name(scenario.name()) << "\n"
            << "world:\n"
            << "  bounds: [" << number(b.xmin()) << ", " << number(b.ymin()) << ", " << number(b.xmax()) << ", "
            << number(b.ymax()) << "]\n"
            << "robot:\n"
            << "  radius: " << number(scenario.robot().radius()) << "\n"
            << "  max_speed: " << number(scenario.robot().maxSpeed()) << "\n"
            << "stick:\n"
            << "  length: " << number(scenario.stick().length()) << "\n"
            << "  width: " << number(scenario.stick().width()) << "\n"
            << "  tolerance: " << number(scenario.stick().tolerance()) << "\n"
            << "goal_tolerance: " << number(scenario.goalTolerance()) << "\n";
        if (scenario.obstacles().empty())
            out << "obstacles: []\n";
        else
        {
            out << "obstacles:\n";
            for (const Obstacle &o : scenario.obstacles())
                out << "  - " << obstacle(o) << "\n";
        }
        out << "pairs:\n";
        for (const PairSpec &p : scenario.pairs())
            out << "  - name: " << name(p.name()) << "\n"
                << "    start: {i: " << point(p.start().i) << ", j: " << point(p.start().j) << "}\n"
                << "    goal:  {i: " << point(p.goal().i) << ", j: " << point(p.goal().j) << "}\n";
        return out.str();
    }
}  // namespace twinmcs
