// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_io_plan_json
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/PlanJson.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <thread>

using namespace twinmcs;

namespace
{
    // The example of FORMATS.md section 2, verbatim.
    const std::string kFormatsExample = R"({
  "format": "twinmcs-plan/1",
  "scenario": "paper-static-10",
  "planner": "twin-mcs",
  "seed": 7,
  "status": "exact",
  "planning_time": 0.0421,
  "pairs": [
    {"name": "pair1",
     "waypoints": [[0.0, 40, 60, 60, 60], [0.6, 51.2, 63.0, 71.1, 62.4]]}
  ],
  "metrics": {"pair1": {"path_length": 451.2, "steps": 31, "turns": 9}}
})";

    bool sameBits(double a, double b)
    {
        return std::memcmp(&a, &b, sizeof a) == 0;
    }

    // A plan whose numbers need all 17 digits, with a negative zero and a huge seed.
    Plan awkwardPlan()
    {
        Plan plan;
        plan.version = "0.1.0";
        plan.scenario = "round-trip.v2";
        plan.planner = "rrtconnect";
        plan.seed = std::numeric_limits<std::uint64_t>::max();
        plan.status = PlanStatus::Approximate;
        plan.planningTime = 0.1 + 0.2;
        plan.message = "best effort: \"goal\" unreachable\n(second line) \u00e9";
        plan.pairs.push_back({"pair1",
                              {{0.0, 40.0, 60.0, 60.0, 60.0},
                               {1.0 / 3.0, 40.000000000000007, -0.0, 1e-300, 5e-324},
                               {2.5, std::nextafter(100.0, 200.0), 1e300, -123.456789012345678, 7.0}}});
        plan.pairs.push_back({"pair-2", {{0.0, 1.0, 2.0, 3.0, 4.0}}});
        plan.metrics["pair1"] = {{"path_length", 451.20000000000005}, {"steps", 2}, {"turns", 0},
                                 {"deviation", -0.0}, {"performance", 1.0 / 7.0}};
        plan.metrics["pair-2"] = {{"path_length", 0.0}, {"steps", 0}, {"turns", 0}};
        return plan;
    }

    void checkSame(const Plan &a, const Plan &b)
    {
        BOOST_CHECK_EQUAL(a.format, b.format);
        BOOST_CHECK_EQUAL(a.version, b.version);
        BOOST_CHECK_EQUAL(a.scenario, b.scenario);
        BOOST_CHECK_EQUAL(a.planner, b.planner);
        BOOST_CHECK_EQUAL(a.seed, b.seed);
        BOOST_CHECK(a.status == b.status);
        BOOST_CHECK(sameBits(a.planningTime, b.planningTime));
        BOOST_CHECK_EQUAL(a.message, b.message);
        BOOST_REQUIRE_EQUAL(a.pairs.size(), b.pairs.size());
        for (std::size_t p = 0; p < a.pairs.size(); ++p)
        {
            BOOST_CHECK_EQUAL(a.pairs[p].name, b.pairs[p].name);
            BOOST_REQUIRE_EQUAL(a.pairs[p].waypoints.size(), b.pairs[p].waypoints.size());
            for (std::size_t k = 0; k < a.pairs[p].waypoints.size(); ++k)
                for (std::size_t c = 0; c < 5; ++c)
                    BOOST_CHECK_MESSAGE(sameBits(a.pairs[p].waypoints[k][c], b.pairs[p].waypoints[k][c]),
                                        "pairs[" << p << "].waypoints[" << k << "][" << c << "] differs");
        }
        BOOST_REQUIRE_EQUAL(a.metrics.size(), b.metrics.size());
        for (const auto &[name, values] : a.metrics)
        {
            BOOST_REQUIRE(b.metrics.count(name) == 1);
            const auto &other = b.metrics.at(name);
            BOOST_REQUIRE_EQUAL(values.size(), other.size());
            for (const auto &[key, value] : values)
            {
                BOOST_REQUIRE(other.count(key) == 1);
                BOOST_CHECK_MESSAGE(sameBits(value, other.at(key)), "metrics." << name << "." << key << " differs");
            }
        }
    }

    // Replaces the first occurrence of `from` in the FORMATS.md example by `to`.
    std::string exampleWith(const std::string &from, const std::string &to)
    {
        std::string text = kFormatsExample;
        const std::size_t at = text.find(from);
        BOOST_REQUIRE_MESSAGE(at != std::string::npos, "test bug: '" << from << "' not in the example");
        return text.replace(at, from.size(), to);
    }

    // Checks that reading `text` throws one PlanError, at `keyPath`, for exactly `reason`, with the message
    // "bad.json: KEYPATH: REASON" ("bad.json: REASON" for the plan as a whole).
    void checkRefused(const std::string &text, const std::string &keyPath, const std::string &reason)
    {
        try
        {
            readPlanJson(text, "bad.json");
            BOOST_ERROR("accepted a plan that should be refused at '" << keyPath << "'");
        }
        catch (const PlanError &e)
        {
            BOOST_CHECK_EQUAL(e.file(), "bad.json");
            BOOST_CHECK_EQUAL(e.keyPath(), keyPath);
            BOOST_CHECK_EQUAL(e.reason(), reason);
            BOOST_CHECK_EQUAL(std::string(e.what()),
                              (keyPath.empty() ? "bad.json: " : "bad.json: " + keyPath + ": ") + reason);
        }
    }

    struct TempDir
    {
        TempDir()
        {
            std::string pattern = (std::filesystem::temp_directory_path() / "twinmcs-plan-json-XXXXXX").string();
            BOOST_REQUIRE(::mkdtemp(pattern.data()) != nullptr);
            path = pattern;
        }
        ~TempDir()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
        std::filesystem::path path;
    };
}  // namespace

BOOST_AUTO_TEST_CASE(formats_example_reads)
{
    const Plan plan = readPlanJson(kFormatsExample, "example.json");
    BOOST_CHECK_EQUAL(plan.format, "twinmcs-plan/1");
    BOOST_CHECK_EQUAL(plan.scenario, "paper-static-10");
    BOOST_CHECK_EQUAL(plan.planner, "twin-mcs");
    BOOST_CHECK_EQUAL(plan.seed, 7u);
    BOOST_CHECK(plan.status == PlanStatus::Exact);
    BOOST_CHECK_EQUAL(plan.planningTime, 0.0421);
    BOOST_CHECK(plan.message.empty());
    // Written before twinmcs_version existed: no version, and still a plan.
    BOOST_CHECK(plan.version.empty());
    BOOST_REQUIRE_EQUAL(plan.pairs.size(), 1u);
    BOOST_CHECK_EQUAL(plan.pairs[0].name, "pair1");
    BOOST_REQUIRE_EQUAL(plan.pairs[0].waypoints.size(), 2u);
    const Waypoint second{0.6, 51.2, 63.0, 71.1, 62.4};
    for (std::size_t c = 0; c < 5; ++c)
        BOOST_CHECK_EQUAL(plan.pairs[0].waypoints[1][c], second[c]);
    BOOST_CHECK_EQUAL(plan.pairs[0].waypoints[0][1], 40.0);
    BOOST_CHECK_EQUAL(plan.metrics.at("pair1").at("path_length"), 451.2);
    BOOST_CHECK_EQUAL(plan.metrics.at("pair1").at("steps"), 31.0);
    BOOST_CHECK_EQUAL(plan.metrics.at("pair1").at("turns"), 9.0);
}

BOOST_AUTO_TEST_CASE(round_trip_is_bit_exact)
{
    const Plan plan = awkwardPlan();
    const std::string text = writePlanJson(plan);
    checkSame(plan, readPlanJson(text, "text"));
    // Writing what was read gives the same text again.
    BOOST_CHECK_EQUAL(writePlanJson(readPlanJson(text, "text")), text);
}

BOOST_AUTO_TEST_CASE(writer_layout_follows_formats)
{
    Plan plan = readPlanJson(kFormatsExample, "example.json");
    const std::string text = writePlanJson(plan);
    // Keys in the documented order, message absent when empty, counts written as integers.
    const char *order[] = {"\"format\"", "\"scenario\"", "\"planner\"", "\"seed\"", "\"status\"",
                           "\"planning_time\"", "\"pairs\"", "\"metrics\""};
    std::size_t last = 0;
    for (const char *key : order)
    {
        const std::size_t at = text.find(key);
        BOOST_REQUIRE_MESSAGE(at != std::string::npos, key << " missing");
        BOOST_CHECK_MESSAGE(at >= last, key << " out of order");
        last = at;
    }
    BOOST_CHECK(text.find("\"message\"") == std::string::npos);
    BOOST_CHECK(text.find("\"steps\": 31") != std::string::npos);
    BOOST_CHECK(text.find("\"steps\": 31.") == std::string::npos);
    BOOST_CHECK(text.find("\"status\": \"exact\"") != std::string::npos);

    plan.status = PlanStatus::Timeout;
    plan.message = "no path within 10 s";
    plan.pairs.clear();
    plan.metrics.clear();
    const std::string timeout = writePlanJson(plan);
    BOOST_CHECK(timeout.find("\"message\": \"no path within 10 s\"") != std::string::npos);
    const Plan back = readPlanJson(timeout, "timeout.json");
    BOOST_CHECK(back.status == PlanStatus::Timeout);
    BOOST_CHECK(back.pairs.empty());
    BOOST_CHECK_EQUAL(back.message, plan.message);
}

BOOST_AUTO_TEST_CASE(every_status_round_trips)
{
    for (PlanStatus status : {PlanStatus::Exact, PlanStatus::Approximate, PlanStatus::InvalidStart,
                              PlanStatus::InvalidGoal, PlanStatus::Timeout, PlanStatus::Error})
    {
        Plan plan = readPlanJson(kFormatsExample, "example.json");
        plan.status = status;
        BOOST_CHECK(readPlanJson(writePlanJson(plan), "x").status == status);
    }
}

BOOST_AUTO_TEST_CASE(writer_refuses_what_the_reader_refuses)
{
    const Plan good = readPlanJson(kFormatsExample, "example.json");
    const auto refusedAt = [](const Plan &plan, const std::string &keyPath) {
        BOOST_CHECK_EXCEPTION(writePlanJson(plan), PlanError,
                              [&](const PlanError &e) { return e.keyPath() == keyPath; });
    };
    Plan plan = good;
    plan.pairs[0].waypoints[1][3] = std::nan("");
    refusedAt(plan, "pairs[0].waypoints[1][3]");
    plan = good;
    plan.planningTime = -1.0;
    refusedAt(plan, "planning_time");
    plan = good;
    plan.metrics.clear();
    refusedAt(plan, "metrics.pair1");
    plan = good;
    plan.metrics["pair1"]["steps"] = 2.5;
    refusedAt(plan, "metrics.pair1.steps");
    plan = good;
    plan.pairs.clear();
    refusedAt(plan, "pairs");
    plan = good;
    plan.pairs[0].waypoints.clear();
    refusedAt(plan, "pairs[0].waypoints");
}

BOOST_AUTO_TEST_CASE(malformed_plans_are_refused_naming_the_key)
{
    checkRefused("{\"format\": ", "",
                 "not valid JSON: parse error at line 1, column 12: syntax error while parsing value - unexpected "
                 "end of input; expected '[', '{', or a literal");
    checkRefused("[1, 2]", "", "must be an object, got array");
    checkRefused(kFormatsExample + " trailing", "",
                 "not valid JSON: parse error at line 13, column 5: syntax error while parsing value - invalid "
                 "literal; last read: '9}}<U+000A>} tra'; expected end of input");
    checkRefused(exampleWith("\"twinmcs-plan/1\"", "\"twinmcs-plan/2\""), "format",
                 "must be \"twinmcs-plan/1\", got \"twinmcs-plan/2\"");
    checkRefused(exampleWith("\"format\": \"twinmcs-plan/1\",", ""), "format", "is required");
    checkRefused(exampleWith("\"scenario\": \"paper-static-10\"", "\"scenario\": 10"), "scenario",
                 "must be a string, got number");
    checkRefused(exampleWith("\"planner\": \"twin-mcs\",", ""), "planner", "is required");
    checkRefused(exampleWith("\"seed\": 7", "\"seed\": -7"), "seed", "must be a non-negative integer, got -7");
    checkRefused(exampleWith("\"seed\": 7", "\"seed\": 7.5"), "seed",
                 "must be a non-negative integer that fits 64 bits, got 7.5");
    checkRefused(exampleWith("\"seed\": 7", "\"seed\": \"7\""), "seed", "must be a non-negative integer, got string");
    checkRefused(exampleWith("\"exact\"", "\"Exact\""), "status",
                 "must be one of exact, approximate, invalid_start, invalid_goal, timeout, error; got \"Exact\"");
    checkRefused(exampleWith("\"exact\"", "\"success\""), "status",
                 "must be one of exact, approximate, invalid_start, invalid_goal, timeout, error; got \"success\"");
    checkRefused(exampleWith("0.0421", "-0.5"), "planning_time", "must be >= 0, got -0.5");
    checkRefused(exampleWith("0.0421", "null"), "planning_time", "must be a number, got null");
    checkRefused(exampleWith("\"status\": \"exact\",", "\"status\": \"exact\", \"message\": 3,"), "message",
                 "must be a string, got number");
    checkRefused(exampleWith("\"pairs\": [", "\"pairs\": 1, \"x\": ["), "pairs", "must be an array, got number");
    checkRefused(exampleWith("{\"name\": \"pair1\",", "{"), "pairs[0].name", "is required");
    checkRefused(exampleWith("{\"name\": \"pair1\",", "{\"name\": [],"), "pairs[0].name",
                 "must be a string, got array");
    checkRefused(exampleWith("\"waypoints\": [[0.0, 40, 60, 60, 60], [0.6, 51.2, 63.0, 71.1, 62.4]]",
                             "\"waypoints\": []"),
                 "pairs[0].waypoints", "must hold at least one waypoint");
    checkRefused(exampleWith("[0.6, 51.2, 63.0, 71.1, 62.4]", "[0.6, 51.2, 63.0, 71.1]"),
                 "pairs[0].waypoints[1]", "must hold exactly 5 numbers [t, x_i, y_i, x_j, y_j], got 4 values");
    checkRefused(exampleWith("[0.6, 51.2, 63.0, 71.1, 62.4]", "[0.6, 51.2, 63.0, 71.1, 62.4, 1]"),
                 "pairs[0].waypoints[1]", "must hold exactly 5 numbers [t, x_i, y_i, x_j, y_j], got 6 values");
    checkRefused(exampleWith("[0.6, 51.2, 63.0, 71.1, 62.4]", "[0.6, 51.2, \"63\", 71.1, 62.4]"),
                 "pairs[0].waypoints[1][2]", "must be a number, got string");
    checkRefused(exampleWith("[0.6, 51.2, 63.0, 71.1, 62.4]", "[0.6, 51.2, 1e999, 71.1, 62.4]"),
                 "", "not valid JSON: number overflow parsing '1e999'");
    checkRefused(exampleWith("[0.0, 40, 60, 60, 60]", "{\"t\": 0}"), "pairs[0].waypoints[0]",
                 "must be an array, got object");
    checkRefused(exampleWith("\"pairs\": [", "\"pairs\": [7, "), "pairs[0]", "must be an object, got number");
    checkRefused(exampleWith(",\n  \"metrics\": {\"pair1\": {\"path_length\": 451.2, \"steps\": 31, \"turns\": 9}}",
                             ""),
                 "metrics", "is required");
    checkRefused(exampleWith("\"metrics\": {\"pair1\"", "\"metrics\": {\"pair9\""), "metrics.pair1",
                 "every pair needs metrics (path_length, steps, turns)");
    checkRefused(exampleWith("\"steps\": 31, ", ""), "metrics.pair1.steps", "is required");
    checkRefused(exampleWith("\"steps\": 31", "\"steps\": 31.5"), "metrics.pair1.steps",
                 "must be a non-negative integer, got 31.5");
    checkRefused(exampleWith("\"turns\": 9", "\"turns\": \"nine\""), "metrics.pair1.turns",
                 "must be a number, got string");
    checkRefused(exampleWith("\"path_length\": 451.2", "\"path_length\": -1"), "metrics.pair1.path_length",
                 "must be >= 0, got -1");
    checkRefused(exampleWith("\"pairs\": [\n    {\"name\": \"pair1\",\n     \"waypoints\": [[0.0, 40, 60, 60, 60], "
                             "[0.6, 51.2, 63.0, 71.1, 62.4]]}\n  ]",
                             "\"pairs\": []"),
                 "pairs", "must not be empty for status exact");
    checkRefused(exampleWith("\"seed\": 7,", "\"seed\": 7, \"seed\": 8,"), "", "duplicate key \"seed\"");
}

BOOST_AUTO_TEST_CASE(unknown_keys_are_accepted)
{
    const std::string text = exampleWith("\"seed\": 7,", "\"seed\": 7, \"x-extension\": {\"a\": [1, 2]},");
    const Plan plan =
        readPlanJson(exampleWith("{\"name\": \"pair1\",", "{\"name\": \"pair1\", \"colour\": \"red\","), "x");
    BOOST_CHECK_EQUAL(plan.pairs.at(0).name, "pair1");
    BOOST_CHECK_EQUAL(readPlanJson(text, "x").seed, 7u);
    const Plan extraMetric =
        readPlanJson(exampleWith("\"turns\": 9", "\"turns\": 9, \"deviation\": 0.25"), "x");
    BOOST_CHECK_EQUAL(extraMetric.metrics.at("pair1").at("deviation"), 0.25);
}

BOOST_AUTO_TEST_CASE(oversized_text_is_refused)
{
    const std::string huge(kMaxPlanBytes + 1, ' ');
    checkRefused(huge, "", "larger than the limit of 67108864 bytes");
}

BOOST_AUTO_TEST_CASE(files_round_trip_and_are_replaced_whole)
{
    const TempDir dir;
    const std::string path = (dir.path / "plan.json").string();
    const Plan plan = awkwardPlan();
    writePlanFile(plan, path);
    checkSame(plan, readPlanFile(path));

    // Overwriting replaces the file, and no temporary file is left behind.
    Plan other = readPlanJson(kFormatsExample, "example.json");
    writePlanFile(other, path);
    BOOST_CHECK_EQUAL(readPlanFile(path).scenario, "paper-static-10");
    std::size_t entries = 0;
    for (const auto &entry : std::filesystem::directory_iterator(dir.path))
    {
        (void)entry;
        ++entries;
    }
    BOOST_CHECK_EQUAL(entries, 1u);

    // A plan the writer refuses leaves the old file untouched.
    other.planningTime = std::numeric_limits<double>::infinity();
    BOOST_CHECK_THROW(writePlanFile(other, path), PlanError);
    BOOST_CHECK_EQUAL(readPlanFile(path).scenario, "paper-static-10");

    // A directory that does not exist: an error, and nothing created.
    BOOST_CHECK_THROW(writePlanFile(plan, (dir.path / "missing" / "plan.json").string()), ompl::Exception);
}

BOOST_AUTO_TEST_CASE(unreadable_files_are_refused)
{
    const TempDir dir;
    BOOST_CHECK_EXCEPTION(readPlanFile((dir.path / "none.json").string()), PlanError, [&](const PlanError &e) {
        return e.file() == (dir.path / "none.json").string() && e.reason() == "cannot open: No such file or directory";
    });
    const std::string bad = (dir.path / "bad.json").string();
    std::ofstream(bad) << "{\"format\": \"twinmcs-plan/1\"}";
    BOOST_CHECK_EXCEPTION(readPlanFile(bad), PlanError,
                          [&](const PlanError &e) { return std::string(e.what()) == bad + ": scenario: is required"; });
}

BOOST_AUTO_TEST_CASE(streams_and_pipes_are_read_under_their_names)
{
    std::istringstream good(kFormatsExample);
    BOOST_CHECK_EQUAL(readPlan(good, "<stdin>").scenario, "paper-static-10");
    std::istringstream bad(exampleWith("\"seed\": 7", "\"seed\": -7"));
    BOOST_CHECK_EXCEPTION(readPlan(bad, "<stdin>"), PlanError, [](const PlanError &e) {
        return std::string(e.what()) == "<stdin>: seed: must be a non-negative integer, got -7";
    });
    std::istringstream huge(std::string(kMaxPlanBytes + 1, ' '));
    BOOST_CHECK_EXCEPTION(readPlan(huge, "<stdin>"), PlanError, [](const PlanError &e) {
        return std::string(e.what()) == "<stdin>: larger than the limit of 67108864 bytes";
    });

    // A FIFO (what a shell's <(...) gives) has no size to ask for: it is read to its end.
    const TempDir dir;
    const std::string fifo = (dir.path / "plan.fifo").string();
    BOOST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    std::thread writer([&] { std::ofstream(fifo) << kFormatsExample; });
    const Plan plan = readPlanFile(fifo);
    writer.join();
    BOOST_CHECK_EQUAL(plan.scenario, "paper-static-10");

    BOOST_CHECK_EXCEPTION(readPlanFile(dir.path.string()), PlanError, [&](const PlanError &e) {
        return std::string(e.what()) == dir.path.string() + ": cannot read: it is a directory";
    });
}

BOOST_AUTO_TEST_CASE(write_errors_name_the_file_not_the_function)
{
    const TempDir dir;
    const std::string path = (dir.path / "missing" / "plan.json").string();
    BOOST_CHECK_EXCEPTION(writePlanFile(awkwardPlan(), path), ompl::Exception, [&](const ompl::Exception &e) {
        return std::string(e.what()) == path + ": cannot create a temporary file: No such file or directory";
    });
}

BOOST_AUTO_TEST_CASE(twinmcs_version_is_optional_and_a_string)
{
    const std::string versioned = exampleWith("\"scenario\"", "\"twinmcs_version\": \"0.1.0\",\n  \"scenario\"");
    const Plan plan = readPlanJson(versioned, "versioned.json");
    BOOST_CHECK_EQUAL(plan.version, "0.1.0");
    // Written right after format, and only when known.
    const std::string text = writePlanJson(plan);
    BOOST_CHECK(text.find("\"format\": \"twinmcs-plan/1\",\n  \"twinmcs_version\": \"0.1.0\",\n") !=
                std::string::npos);
    BOOST_CHECK(writePlanJson(readPlanJson(kFormatsExample, "example.json")).find("twinmcs_version") ==
                std::string::npos);
    checkRefused(exampleWith("\"scenario\"", "\"twinmcs_version\": 1,\n  \"scenario\""), "twinmcs_version",
                 "must be a string, got number");
    checkRefused(exampleWith("\"scenario\"", "\"twinmcs_version\": null,\n  \"scenario\""), "twinmcs_version",
                 "must be a string, got null");
}
