// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/io/PlanJson.h>

#include <twinmcs/files/AtomicFile.h>
#include <twinmcs/model/NumberText.h>

#include "InputText.h"
#include "MessageText.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <utility>
#include <vector>

namespace twinmcs
{
    namespace
    {
        using Json = nlohmann::ordered_json;

        constexpr const char *kFormat = "twinmcs-plan/1";
        constexpr const char *kWriterSource = "<plan>";
        // Integral metrics below this magnitude are written as JSON integers; they read back exactly.
        constexpr double kExactIntegerLimit = 9007199254740992.0;  // 2^53

        // Longest user text (a key, a name, a string value) quoted in a message.
        constexpr std::size_t kMaxQuoted = 60;

        // A key path: `key` is user text (a pair's name, a metric's), shown as messageText() shows it.
        std::string join(const std::string &path, const std::string &key)
        {
            const std::string shown = messageText(key, kMaxQuoted);
            return path.empty() ? shown : path + "." + shown;
        }

        std::string index(const std::string &path, std::size_t k)
        {
            return path + "[" + std::to_string(k) + "]";
        }

        const char *typeName(const Json &value)
        {
            return value.type_name();
        }

        // A JSON string; invalid UTF-8 is replaced by U+FFFD rather than refused.
        std::string quoted(const std::string &text)
        {
            return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
        }

        bool isIntegralMetric(double value)
        {
            return std::isfinite(value) && std::floor(value) == value && std::abs(value) < kExactIntegerLimit &&
                   !(value == 0.0 && std::signbit(value));
        }

        // The checks shared by the writer and the reader on a plan's content, so that the writer never
        // writes what the reader refuses.
        void checkContent(const Plan &plan, const std::string &source)
        {
            if (plan.format != kFormat)
                throw PlanError(source, "format",
                                "must be \"" + std::string(kFormat) + "\", got \"" +
                                    messageText(plan.format, kMaxQuoted) + "\"");
            if (!std::isfinite(plan.planningTime) || plan.planningTime < 0.0)
                throw PlanError(source, "planning_time", "must be a finite number >= 0, got " +
                                                             formatNumber(plan.planningTime));
            const bool carriesPaths = plan.status == PlanStatus::Exact || plan.status == PlanStatus::Approximate;
            if (carriesPaths && plan.pairs.empty())
                throw PlanError(source, "pairs", std::string("must not be empty for status ") + toString(plan.status));
            for (std::size_t p = 0; p < plan.pairs.size(); ++p)
            {
                const PlanPair &pair = plan.pairs[p];
                const std::string path = index("pairs", p);
                if (pair.waypoints.empty())
                    throw PlanError(source, path + ".waypoints", "must hold at least one waypoint");
                for (std::size_t k = 0; k < pair.waypoints.size(); ++k)
                    for (std::size_t c = 0; c < pair.waypoints[k].size(); ++c)
                        if (!std::isfinite(pair.waypoints[k][c]))
                            throw PlanError(source, index(index(path + ".waypoints", k), c),
                                            "must be a finite number, got " + formatNumber(pair.waypoints[k][c]));
                const auto metrics = plan.metrics.find(pair.name);
                if (metrics == plan.metrics.end())
                    throw PlanError(source, join("metrics", pair.name),
                                    "every pair needs metrics (path_length, steps, turns)");
                for (const char *required : {"path_length", "steps", "turns"})
                    if (metrics->second.count(required) == 0)
                        throw PlanError(source, join(join("metrics", pair.name), required), "is required");
            }
            for (const auto &[name, values] : plan.metrics)
                for (const auto &[key, value] : values)
                {
                    const std::string path = join(join("metrics", name), key);
                    if (!std::isfinite(value))
                        throw PlanError(source, path, "must be a finite number, got " + formatNumber(value));
                    const bool count = key == "steps" || key == "turns";
                    if (count && (!isIntegralMetric(value) || value < 0.0))
                        throw PlanError(source, path, "must be a non-negative integer, got " + formatNumber(value));
                    if (key == "path_length" && value < 0.0)
                        throw PlanError(source, path, "must be >= 0, got " + formatNumber(value));
                }
        }

        // --- Reading -------------------------------------------------------------------------------------

        class Reader
        {
        public:
            explicit Reader(std::string source) : source_(std::move(source))
            {
            }

            [[noreturn]] void fail(const std::string &path, const std::string &reason) const
            {
                throw PlanError(source_, path, reason);
            }

            const Json &member(const Json &object, const std::string &path, const char *key) const
            {
                const auto it = object.find(key);
                if (it == object.end())
                    fail(join(path, key), "is required");
                return *it;
            }

            std::string string(const Json &value, const std::string &path) const
            {
                if (!value.is_string())
                    fail(path, std::string("must be a string, got ") + typeName(value));
                return value.get<std::string>();
            }

            double finiteNumber(const Json &value, const std::string &path) const
            {
                if (!value.is_number())
                    fail(path, std::string("must be a number, got ") + typeName(value));
                const double number = value.get<double>();
                if (!std::isfinite(number))
                    fail(path, "must be a finite number, got " + formatNumber(number));
                return number;
            }

            std::uint64_t unsignedInteger(const Json &value, const std::string &path) const
            {
                if (value.is_number_unsigned())
                    return value.get<std::uint64_t>();
                if (value.is_number_integer())
                    fail(path, "must be a non-negative integer, got " + std::to_string(value.get<std::int64_t>()));
                if (value.is_number())
                    fail(path, "must be a non-negative integer that fits 64 bits, got " +
                                   formatNumber(value.get<double>()));
                fail(path, std::string("must be a non-negative integer, got ") + typeName(value));
            }

            const Json &array(const Json &value, const std::string &path) const
            {
                if (!value.is_array())
                    fail(path, std::string("must be an array, got ") + typeName(value));
                return value;
            }

            const Json &object(const Json &value, const std::string &path) const
            {
                if (!value.is_object())
                    fail(path, std::string("must be an object, got ") + typeName(value));
                return value;
            }

            Waypoint waypoint(const Json &value, const std::string &path) const
            {
                array(value, path);
                if (value.size() != 5)
                    fail(path, "must hold exactly 5 numbers [t, x_i, y_i, x_j, y_j], got " +
                                   std::to_string(value.size()) + " values");
                Waypoint w{};
                for (std::size_t c = 0; c < 5; ++c)
                    w[c] = finiteNumber(value[c], index(path, c));
                return w;
            }

            PlanPair pair(const Json &value, const std::string &path) const
            {
                object(value, path);
                PlanPair pair;
                pair.name = string(member(value, path, "name"), join(path, "name"));
                const std::string wpath = join(path, "waypoints");
                const Json &waypoints = array(member(value, path, "waypoints"), wpath);
                if (waypoints.empty())
                    fail(wpath, "must hold at least one waypoint");
                pair.waypoints.reserve(waypoints.size());
                for (std::size_t k = 0; k < waypoints.size(); ++k)
                    pair.waypoints.push_back(waypoint(waypoints[k], index(wpath, k)));
                return pair;
            }

            Plan plan(const Json &root) const
            {
                object(root, "");
                Plan plan;
                plan.format = string(member(root, "", "format"), "format");
                if (plan.format != kFormat)
                    fail("format", "must be \"" + std::string(kFormat) + "\", got \"" +
                                    messageText(plan.format, kMaxQuoted) + "\"");
                if (const auto version = root.find("twinmcs_version"); version != root.end())
                    plan.version = string(*version, "twinmcs_version");
                plan.scenario = string(member(root, "", "scenario"), "scenario");
                plan.planner = string(member(root, "", "planner"), "planner");
                plan.seed = unsignedInteger(member(root, "", "seed"), "seed");
                const std::string status = string(member(root, "", "status"), "status");
                const auto parsed = planStatusFromString(status);
                if (!parsed)
                    fail("status", "must be one of exact, approximate, invalid_start, invalid_goal, timeout, "
                                   "error; got \"" + messageText(status, kMaxQuoted) + "\"");
                plan.status = *parsed;
                plan.planningTime = finiteNumber(member(root, "", "planning_time"), "planning_time");
                if (plan.planningTime < 0.0)
                    fail("planning_time", "must be >= 0, got " + formatNumber(plan.planningTime));
                if (const auto message = root.find("message"); message != root.end())
                    plan.message = string(*message, "message");
                const Json &pairs = array(member(root, "", "pairs"), "pairs");
                for (std::size_t p = 0; p < pairs.size(); ++p)
                    plan.pairs.push_back(pair(pairs[p], index("pairs", p)));
                const Json &metrics = object(member(root, "", "metrics"), "metrics");
                for (const auto &[name, values] : metrics.items())
                {
                    const std::string path = join("metrics", name);
                    object(values, path);
                    auto &into = plan.metrics[name];
                    for (const auto &[key, value] : values.items())
                        into[key] = finiteNumber(value, join(path, key));
                }
                checkContent(plan, source_);
                return plan;
            }

        private:
            std::string source_;
        };

        // Refuses duplicate keys (nlohmann keeps the last one silently, which would hide a mistake).
        Json parseStrict(const std::string &text, const std::string &source)
        {
            std::vector<std::set<std::string>> keys;
            const auto callback = [&](int, Json::parse_event_t event, Json &parsed) {
                switch (event)
                {
                    case Json::parse_event_t::object_start:
                        keys.emplace_back();
                        break;
                    case Json::parse_event_t::object_end:
                        keys.pop_back();
                        break;
                    case Json::parse_event_t::key:
                        if (!keys.back().insert(parsed.get<std::string>()).second)
                            throw PlanError(source, "", "duplicate key \"" +
                                                             messageText(parsed.get<std::string>(), kMaxQuoted) + "\"");
                        break;
                    default:
                        break;
                }
                return true;
            };
            try
            {
                return Json::parse(text, callback);
            }
            catch (const Json::exception &e)
            {
                // parse_error, or out_of_range for a number too large for a double (1e999).
                std::string what = e.what();
                const std::size_t end = what.find("] ");
                if (what.rfind("[json.exception", 0) == 0 && end != std::string::npos)
                    what = what.substr(end + 2);
                throw PlanError(source, "", "not valid JSON: " + what);
            }
        }

    }  // namespace

    std::string writePlanJson(const Plan &plan)
    {
        checkContent(plan, kWriterSource);
        // Written by hand around nlohmann's scalar output (shortest text that reads back bit-exactly), so
        // that each waypoint and each pair's metrics take one line, as in FORMATS.md.
        std::string out = "{\n";
        out += "  \"format\": " + quoted(plan.format) + ",\n";
        if (!plan.version.empty())
            out += "  \"twinmcs_version\": " + quoted(plan.version) + ",\n";
        out += "  \"scenario\": " + quoted(plan.scenario) + ",\n";
        out += "  \"planner\": " + quoted(plan.planner) + ",\n";
        out += "  \"seed\": " + Json(plan.seed).dump() + ",\n";
        out += "  \"status\": " + quoted(toString(plan.status)) + ",\n";
        out += "  \"planning_time\": " + Json(plan.planningTime).dump() + ",\n";
        if (!plan.message.empty())
            out += "  \"message\": " + quoted(plan.message) + ",\n";
        out += "  \"pairs\": [";
        for (std::size_t p = 0; p < plan.pairs.size(); ++p)
        {
            const PlanPair &pair = plan.pairs[p];
            out += p == 0 ? "\n" : ",\n";
            out += "    {\"name\": " + quoted(pair.name) + ", \"waypoints\": [";
            for (std::size_t k = 0; k < pair.waypoints.size(); ++k)
            {
                out += k == 0 ? "\n      [" : ",\n      [";
                for (std::size_t c = 0; c < pair.waypoints[k].size(); ++c)
                    out += (c == 0 ? "" : ", ") + Json(pair.waypoints[k][c]).dump();
                out += "]";
            }
            out += "\n    ]}";
        }
        out += plan.pairs.empty() ? "],\n" : "\n  ],\n";
        out += "  \"metrics\": {";
        bool firstPair = true;
        for (const auto &[name, values] : plan.metrics)
        {
            out += firstPair ? "\n    " : ",\n    ";
            firstPair = false;
            out += quoted(name) + ": {";
            bool firstValue = true;
            for (const auto &[key, value] : values)
            {
                out += firstValue ? "" : ", ";
                firstValue = false;
                const Json number = isIntegralMetric(value) ? Json(static_cast<std::int64_t>(value)) : Json(value);
                out += quoted(key) + ": " + number.dump();
            }
            out += "}";
        }
        out += plan.metrics.empty() ? "}\n" : "\n  }\n";
        out += "}\n";
        return out;
    }

    void writePlanFile(const Plan &plan, const std::string &path)
    {
        writeFileAtomically(path, writePlanJson(plan), "");
    }

    Plan readPlanJson(const std::string &text, const std::string &sourceName)
    {
        if (text.size() > kMaxPlanBytes)
            throw PlanError(sourceName, "", "larger than the limit of " + std::to_string(kMaxPlanBytes) + " bytes");
        const Json root = parseStrict(text, sourceName);
        return Reader(sourceName).plan(root);
    }

    Plan readPlan(std::istream &in, const std::string &sourceName)
    {
        std::string text;
        switch (readCapped(in, kMaxPlanBytes, text))
        {
            case CappedRead::Failed:
                throw PlanError(sourceName, "", "cannot read: input error");
            case CappedRead::TooLarge:
                throw PlanError(sourceName, "", "larger than the limit of " + std::to_string(kMaxPlanBytes) + " bytes");
            case CappedRead::Whole:
                break;
        }
        return readPlanJson(text, sourceName);
    }

    Plan readPlanFile(const std::string &path)
    {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec))
            throw PlanError(path, "", "cannot read: it is a directory");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw PlanError(path, "", std::string("cannot open: ") + std::strerror(errno));
        return readPlan(in, path);
    }
}  // namespace twinmcs
