// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/io/ScenarioLoader.h>

#include "InputText.h"
#include "MessageText.h"
#include "PolygonCheck.h"
#include "YamlDocument.h"

#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/NumberText.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <utility>

namespace twinmcs
{
    namespace
    {
        using Kind = YamlValue::Kind;

        // Longest user text (a value or an unknown key) quoted in a message.
        constexpr std::size_t maxQuoted = 40;

        std::string truncated(const std::string &text)
        {
            return messageText(text, maxQuoted);
        }

        std::string formatPoint(const Vec2 &p)
        {
            return "[" + formatNumber(p.x()) + ", " + formatNumber(p.y()) + "]";
        }

        std::string plural(std::size_t n, const char *noun)
        {
            return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
        }

        // How a node reads in a message: "null", "'abc'", "a sequence of 3 items", "a mapping".
        std::string describe(const YamlValue &value)
        {
            switch (value.kind)
            {
                case Kind::Null:
                    return "null";
                case Kind::Scalar:
                    return (value.style == YamlValue::Style::Quoted ? "the quoted string '" : "'") +
                           truncated(value.scalar) + "'";
                case Kind::Sequence:
                    return "a sequence of " + plural(value.items.size(), "item");
                case Kind::Map:
                    return "a mapping";
            }
            return "?";
        }

        std::string join(const std::string &path, const std::string &key)
        {
            if (path.empty())
                return key;
            if (key.empty())
                return path;
            return key.front() == '[' ? path + key : path + "." + key;
        }

        std::string index(const std::string &path, std::size_t k)
        {
            return path + "[" + std::to_string(k) + "]";
        }

        std::string listOf(std::initializer_list<const char *> words)
        {
            std::string text;
            for (const char *w : words)
                text += (text.empty() ? "" : ", ") + std::string(w);
            return text;
        }

        bool isNonFiniteSpelling(std::string text)
        {
            if (!text.empty() && (text.front() == '+' || text.front() == '-'))
                text.erase(0, 1);
            if (!text.empty() && text.front() == '.')
                text.erase(0, 1);
            std::transform(text.begin(), text.end(), text.begin(),
                           [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c); });
            return text == "inf" || text == "infinity" || text == "nan";
        }

        // True if text is a decimal number: [-+]?(digits[.digits?]|.digits)([eE][-+]?digits)?
        bool isDecimal(std::string_view text)
        {
            std::size_t k = 0;
            const auto digits = [&]() {
                const std::size_t from = k;
                while (k < text.size() && text[k] >= '0' && text[k] <= '9')
                    ++k;
                return k - from;
            };
            if (k < text.size() && (text[k] == '+' || text[k] == '-'))
                ++k;
            std::size_t mantissa = digits();
            if (k < text.size() && text[k] == '.')
            {
                ++k;
                mantissa += digits();
            }
            if (mantissa == 0)
                return false;
            if (k < text.size() && (text[k] == 'e' || text[k] == 'E'))
            {
                ++k;
                if (k < text.size() && (text[k] == '+' || text[k] == '-'))
                    ++k;
                if (digits() == 0)
                    return false;
            }
            return k == text.size();
        }

        /** A mapping's entries, checked against the keys allowed at its place. */
        class Fields
        {
        public:
            void add(std::string key, const YamlValue *value)
            {
                entries_.emplace_back(std::move(key), value);
            }

            const YamlValue *find(std::string_view key) const
            {
                for (const auto &entry : entries_)
                    if (entry.first == key)
                        return entry.second;
                return nullptr;
            }

        private:
            std::vector<std::pair<std::string, const YamlValue *>> entries_;
        };

        /** Walks the YAML tree in a fixed order and builds the model values; throws at the first problem. */
        class Reader
        {
        public:
            explicit Reader(const std::string &sourceName) : sourceName_(sourceName)
            {
            }

            Scenario scenario(const YamlValue &root) const
            {
                if (root.kind != Kind::Map)
                    fail("", "the top level must be a mapping of scenario keys, got " + describe(root));
                const Fields top =
                    fields(root, "", {"name", "world", "robot", "stick", "goal_tolerance", "obstacles", "pairs"});

                const std::string name = text(required(top, "", "name"), "name");
                if (!isValidName(name))
                    fail("name", "must match [A-Za-z0-9_.-]+, got '" + truncated(name) + "'");
                const WorldBounds bounds = world(required(top, "", "world"));
                const RobotSpec robot = robotSpec(required(top, "", "robot"));
                const StickSpec stick = stickSpec(required(top, "", "stick"));
                const YamlValue *goalTolerance = top.find("goal_tolerance");
                const double tolerance = goalTolerance ? number(*goalTolerance, "goal_tolerance") : 2.0;

                std::vector<Obstacle> obstacles;
                if (const YamlValue *list = top.find("obstacles"))
                {
                    const auto &items = sequence(*list, "obstacles", ScenarioLimits::maxObstacles, "obstacle");
                    obstacles.reserve(items.size());
                    for (std::size_t k = 0; k < items.size(); ++k)
                        obstacles.push_back(obstacle(*items[k], index("obstacles", k)));
                }

                const auto &pairItems = sequence(required(top, "", "pairs"), "pairs", ScenarioLimits::maxPairs, "pair");
                std::vector<PairSpec> pairs;
                pairs.reserve(pairItems.size());
                for (std::size_t k = 0; k < pairItems.size(); ++k)
                    pairs.push_back(pair(*pairItems[k], index("pairs", k)));

                return build("", [&] {
                    return Scenario(name, bounds, robot, stick, tolerance, std::move(obstacles), std::move(pairs));
                });
            }

        private:
            [[noreturn]] void fail(const std::string &path, const std::string &reason) const
            {
                throw ScenarioError(sourceName_, path, reason);
            }

            // Runs a model constructor; a ModelError becomes a ScenarioError at path + its field.
            template <typename Make>
            auto build(const std::string &path, Make &&make) const -> decltype(make())
            {
                try
                {
                    return make();
                }
                catch (const ModelError &e)
                {
                    fail(join(path, e.field()), e.reason());
                }
            }

            Fields fields(const YamlValue &value, const std::string &path,
                          std::initializer_list<const char *> allowed) const
            {
                if (value.kind != Kind::Map)
                    fail(path, "expected a mapping, got " + describe(value));
                Fields result;
                for (std::size_t k = 0; k + 1 < value.items.size(); k += 2)
                {
                    const YamlValue &key = *value.items[k];
                    if (key.kind != Kind::Scalar)
                        fail(path, "a key must be a plain name, got " + describe(key));
                    const std::string keyPath = join(path, truncated(key.scalar));
                    if (std::none_of(allowed.begin(), allowed.end(),
                                     [&](const char *a) { return key.scalar == a; }))
                        fail(keyPath, "unknown key (expected one of: " + listOf(allowed) + ")");
                    if (result.find(key.scalar))
                        fail(keyPath, "duplicate key");
                    result.add(key.scalar, value.items[k + 1].get());
                }
                return result;
            }

            const YamlValue &required(const Fields &fields, const std::string &path, const char *key) const
            {
                const YamlValue *value = fields.find(key);
                if (!value)
                    fail(join(path, key), "missing required key");
                return *value;
            }

            // The value of key `type` in a mapping, read before the other keys (they depend on it).
            std::string typeOf(const YamlValue &value, const std::string &path) const
            {
                if (value.kind != Kind::Map)
                    fail(path, "expected a mapping, got " + describe(value));
                for (std::size_t k = 0; k + 1 < value.items.size(); k += 2)
                {
                    const YamlValue &key = *value.items[k];
                    if (key.kind == Kind::Scalar && key.scalar == "type")
                        return text(*value.items[k + 1], join(path, "type"));
                }
                fail(join(path, "type"), "missing required key");
            }

            double number(const YamlValue &value, const std::string &path) const
            {
                if (value.kind != Kind::Scalar)
                    fail(path, "expected a number, got " + describe(value));
                if (value.style != YamlValue::Style::Plain && value.style != YamlValue::Style::NumberTag)
                    fail(path, "expected a number, got " + describe(value));
                if (isNonFiniteSpelling(value.scalar))
                    fail(path, "must be finite, got " + value.scalar);
                if (!isDecimal(value.scalar))
                    fail(path, "expected a number, got " + describe(value));
                const char *first = value.scalar.data();
                const char *last = first + value.scalar.size();
                if (*first == '+')
                    ++first;
                double result = 0.0;
                const auto parsed = std::from_chars(first, last, result);
                if (parsed.ec == std::errc::result_out_of_range)
                {
                    // Underflow to zero is harmless; overflow would be infinite.
                    const auto e = value.scalar.find_first_of("eE");
                    if (e != std::string::npos && value.scalar.compare(e + 1, 1, "-") == 0)
                        return 0.0;
                    fail(path, "must be finite, got " + truncated(value.scalar) + " (too large for a double)");
                }
                if (parsed.ec != std::errc() || parsed.ptr != last)
                    fail(path, "expected a number, got " + describe(value));
                return result;
            }

            Vec2 point(const YamlValue &value, const std::string &path) const
            {
                if (value.kind != Kind::Sequence || value.items.size() != 2)
                    fail(path, "a point is exactly two numbers [x, y], got " + describe(value));
                return {number(*value.items[0], index(path, 0)), number(*value.items[1], index(path, 1))};
            }

            std::string text(const YamlValue &value, const std::string &path) const
            {
                if (value.kind != Kind::Scalar)
                    fail(path, "expected a string, got " + describe(value));
                return value.scalar;
            }

            // A sequence's items; null reads as empty. Refuses more than maxCount items.
            const std::vector<std::shared_ptr<const YamlValue>> &sequence(const YamlValue &value,
                                                                          const std::string &path,
                                                                          std::size_t maxCount,
                                                                          const char *noun) const
            {
                static const std::vector<std::shared_ptr<const YamlValue>> none;
                if (value.kind == Kind::Null)
                    return none;
                if (value.kind != Kind::Sequence)
                    fail(path, "expected a sequence, got " + describe(value));
                if (value.items.size() > maxCount)
                    fail(path, "too many: " + plural(value.items.size(), noun) + " (at most " +
                                   std::to_string(maxCount) + ")");
                return value.items;
            }

            std::vector<Vec2> points(const YamlValue &value, const std::string &path, std::size_t maxCount) const
            {
                if (value.kind != Kind::Sequence)
                    fail(path, "expected a sequence of points, got " + describe(value));
                const auto &items = sequence(value, path, maxCount, "point");
                std::vector<Vec2> result;
                result.reserve(items.size());
                for (std::size_t k = 0; k < items.size(); ++k)
                    result.push_back(point(*items[k], index(path, k)));
                return result;
            }

            WorldBounds world(const YamlValue &value) const
            {
                const Fields f = fields(value, "world", {"bounds"});
                const YamlValue &b = required(f, "world", "bounds");
                if (b.kind != Kind::Sequence || b.items.size() != 4)
                    fail("world.bounds", "expected four numbers [xmin, ymin, xmax, ymax], got " + describe(b));
                double v[4];
                for (std::size_t k = 0; k < 4; ++k)
                    v[k] = number(*b.items[k], index("world.bounds", k));
                return build("world.bounds", [&] { return WorldBounds(v[0], v[1], v[2], v[3]); });
            }

            RobotSpec robotSpec(const YamlValue &value) const
            {
                const Fields f = fields(value, "robot", {"radius", "max_speed"});
                const double radius = number(required(f, "robot", "radius"), "robot.radius");
                const YamlValue *speed = f.find("max_speed");
                const double maxSpeed = speed ? number(*speed, "robot.max_speed") : RobotSpec::kDefaultMaxSpeed;
                return build("robot", [&] { return RobotSpec(radius, maxSpeed); });
            }

            StickSpec stickSpec(const YamlValue &value) const
            {
                const Fields f = fields(value, "stick", {"length", "width", "tolerance"});
                const double length = number(required(f, "stick", "length"), "stick.length");
                const double width = number(required(f, "stick", "width"), "stick.width");
                const YamlValue *tol = f.find("tolerance");
                const double tolerance = tol ? number(*tol, "stick.tolerance") : StickSpec::kDefaultTolerance;
                return build("stick", [&] { return StickSpec(length, width, tolerance); });
            }

            /** A parsed motion and, for waypoints, where it starts. */
            struct Motion
            {
                ObstacleMotion motion;
                std::optional<Vec2> start;
            };

            Motion motion(const YamlValue &value, const std::string &path) const
            {
                const std::string type = typeOf(value, path);
                if (type == "linear")
                {
                    const Fields f = fields(value, path, {"type", "velocity"});
                    const Vec2 velocity = point(required(f, path, "velocity"), join(path, "velocity"));
                    return {build(path, [&] { return ObstacleMotion::linear(velocity); }), std::nullopt};
                }
                if (type == "waypoints")
                {
                    const Fields f = fields(value, path, {"type", "points", "speed", "cycle"});
                    std::vector<Vec2> pts =
                        points(required(f, path, "points"), join(path, "points"), ScenarioLimits::maxMotionPoints);
                    const double speed = number(required(f, path, "speed"), join(path, "speed"));
                    const std::string cycleText = text(required(f, path, "cycle"), join(path, "cycle"));
                    ObstacleMotion::Cycle cycle = ObstacleMotion::Cycle::Stop;
                    if (cycleText == "loop")
                        cycle = ObstacleMotion::Cycle::Loop;
                    else if (cycleText == "pingpong")
                        cycle = ObstacleMotion::Cycle::PingPong;
                    else if (cycleText != "stop")
                        fail(join(path, "cycle"),
                             "unknown cycle '" + truncated(cycleText) + "' (expected loop, pingpong or stop)");
                    const std::optional<Vec2> start =
                        pts.empty() ? std::nullopt : std::optional<Vec2>(pts.front());
                    return {build(path, [&] { return ObstacleMotion::waypoints(std::move(pts), speed, cycle); }),
                            start};
                }
                fail(join(path, "type"),
                     "unknown motion type '" + truncated(type) + "' (expected linear or waypoints)");
            }

            // A waypoints motion must start at the obstacle's reference point.
            void checkMotionStart(const Motion &m, const Vec2 &reference, const char *referenceName,
                                  const std::string &path) const
            {
                if (m.start && *m.start != reference)
                    fail(join(path, "motion.points[0]"),
                         "must equal the obstacle's " + std::string(referenceName) + " " + formatPoint(reference) +
                             " (a waypoints motion starts where the obstacle is), got " + formatPoint(*m.start));
            }

            // Circle and rectangle centre: required, except that a waypoints motion may give it instead.
            Vec2 center(const Fields &f, const Motion &m, const std::string &path) const
            {
                if (const YamlValue *c = f.find("center"))
                {
                    const Vec2 result = point(*c, join(path, "center"));
                    checkMotionStart(m, result, "center", path);
                    return result;
                }
                if (m.start)
                    return *m.start;
                fail(join(path, "center"), "missing required key");
            }

            Motion optionalMotion(const Fields &f, const std::string &path) const
            {
                const YamlValue *m = f.find("motion");
                return m ? motion(*m, join(path, "motion")) : Motion{};
            }

            Obstacle obstacle(const YamlValue &value, const std::string &path) const
            {
                const std::string type = typeOf(value, path);
                if (type == "circle")
                {
                    const Fields f = fields(value, path, {"type", "center", "radius", "motion"});
                    const double radius = number(required(f, path, "radius"), join(path, "radius"));
                    Motion m = optionalMotion(f, path);
                    const Vec2 c = center(f, m, path);
                    return build(path, [&] { return Obstacle::circle(c, radius, std::move(m.motion)); });
                }
                if (type == "rectangle")
                {
                    const Fields f = fields(value, path, {"type", "center", "size", "angle", "motion"});
                    const Vec2 size = point(required(f, path, "size"), join(path, "size"));
                    const YamlValue *a = f.find("angle");
                    const double angle = a ? number(*a, join(path, "angle")) : 0.0;
                    Motion m = optionalMotion(f, path);
                    const Vec2 c = center(f, m, path);
                    return build(path, [&] { return Obstacle::rectangle(c, size, angle, std::move(m.motion)); });
                }
                if (type == "polygon")
                {
                    const Fields f = fields(value, path, {"type", "points", "motion"});
                    const std::string pointsPath = join(path, "points");
                    std::vector<Vec2> pts = points(required(f, path, "points"), pointsPath,
                                                   ScenarioLimits::maxPolygonPoints);
                    if (pts.size() >= 4 && pts.front() == pts.back())
                        fail(pointsPath,
                             "the last point repeats the first; a polygon closes by itself, so leave it out");
                    Motion m = optionalMotion(f, path);
                    if (!pts.empty())
                        checkMotionStart(m, pts.front(), "first vertex points[0]", path);
                    Obstacle result = build(path, [&] { return Obstacle::polygon(pts, std::move(m.motion)); });
                    if (const auto problem = polygonProblem(pts))
                        fail(pointsPath, *problem);
                    return result;
                }
                fail(join(path, "type"),
                     "unknown obstacle type '" + truncated(type) + "' (expected circle, rectangle or polygon)");
            }

            PairPlacement placement(const YamlValue &value, const std::string &path) const
            {
                const Fields f = fields(value, path, {"i", "j"});
                const Vec2 i = point(required(f, path, "i"), join(path, "i"));
                const Vec2 j = point(required(f, path, "j"), join(path, "j"));
                return {i, j};
            }

            PairSpec pair(const YamlValue &value, const std::string &path) const
            {
                const Fields f = fields(value, path, {"name", "start", "goal"});
                const std::string name = text(required(f, path, "name"), join(path, "name"));
                const PairPlacement start = placement(required(f, path, "start"), join(path, "start"));
                const PairPlacement goal = placement(required(f, path, "goal"), join(path, "goal"));
                return build(path, [&] { return PairSpec(name, start, goal); });
            }

            const std::string &sourceName_;
        };
    }  // namespace

    Scenario parseScenario(const std::string &text, const std::string &sourceName)
    {
        const std::shared_ptr<const YamlValue> root = parseYamlDocument(text, sourceName);
        if (!root || root->kind == Kind::Null)
            throw ScenarioError(sourceName, "", "empty document (expected a mapping of scenario keys)");
        return Reader(sourceName).scenario(*root);
    }

    Scenario readScenario(std::istream &in, const std::string &sourceName)
    {
        std::string text;
        switch (readCapped(in, ScenarioLimits::maxBytes, text))
        {
            case CappedRead::Failed:
                throw ScenarioError(sourceName, "", "cannot read: input error");
            case CappedRead::TooLarge:
                throw ScenarioError(sourceName, "", "file too large: more than " +
                                                        std::to_string(ScenarioLimits::maxBytes) + " bytes");
            case CappedRead::Whole:
                break;
        }
        return parseScenario(text, sourceName);
    }

    Scenario loadScenario(const std::string &path)
    {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec))
            throw ScenarioError(path, "", "cannot read: it is a directory");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw ScenarioError(path, "", std::string("cannot open: ") + std::strerror(errno));
        return readScenario(in, path);
    }
}  // namespace twinmcs
