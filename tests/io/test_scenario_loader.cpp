// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE scenario_loader
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
namespace utf = boost::unit_test;
using twinmcs::Obstacle;
using twinmcs::ObstacleMotion;
using twinmcs::Scenario;
using twinmcs::ScenarioError;

namespace
{
    // The example of FORMATS.md section 1, verbatim.
    const std::string formatsExample = R"(name: paper-static-10            # required, [A-Za-z0-9_.-]+
world:
  bounds: [0, 0, 550, 400]       # required: xmin, ymin, xmax, ymax. The paper's area is 400 x 550 px
robot:
  radius: 5                      # disc radius of every robot (paper: 5 px)
  max_speed: 20                  # px/s, the speed limit of each robot's centre (default 20)
stick:
  length: 20                     # distance between the two robots' centres (l_stick; paper: 20 px)
  width: 10                      # the stick is the rectangle between the centres, this wide (paper: 10 px)
  tolerance: 0.5                 # |C_i - C_j| may differ from length by at most this (px, default 0.5)
goal_tolerance: 2                # a pair has arrived when both robots are within this of their goals (px, default 2)
obstacles:                       # may be empty
  - {type: circle, center: [300, 100], radius: 20}
  - {type: rectangle, center: [120, 200], size: [40, 60], angle: 0.3}   # size = [width along its x, height]
  - {type: polygon, points: [[400, 50], [460, 60], [430, 120]]}         # simple polygon, either winding
  - type: circle                 # any obstacle may move; without `motion` it is static
    center: [200, 300]
    radius: 15
    motion: {type: linear, velocity: [3, -2]}       # position(t) = center + velocity * t
  - type: rectangle
    center: [350, 250]
    size: [30, 30]
    motion: {type: waypoints, points: [[350, 250], [350, 150]], speed: 10, cycle: pingpong}
pairs:                           # one or more robot pairs, each carrying its own stick
  - name: pair1                  # [A-Za-z0-9_.-]+, unique within the file
    start: {i: [40, 60], j: [60, 60]}    # centres of robot i and robot j
    goal:  {i: [480, 330], j: [500, 330]}
  - name: pair2
    start: {i: [40, 340], j: [60, 340]}
    goal:  {i: [480, 80], j: [500, 80]}
)";

    // The same scenario as JSON.
    const std::string formatsExampleJson = R"({
  "name": "paper-static-10",
  "world": {"bounds": [0, 0, 550, 400]},
  "robot": {"radius": 5, "max_speed": 20},
  "stick": {"length": 20, "width": 10, "tolerance": 0.5},
  "goal_tolerance": 2,
  "obstacles": [
    {"type": "circle", "center": [300, 100], "radius": 20},
    {"type": "rectangle", "center": [120, 200], "size": [40, 60], "angle": 0.3},
    {"type": "polygon", "points": [[400, 50], [460, 60], [430, 120]]},
    {"type": "circle", "center": [200, 300], "radius": 15, "motion": {"type": "linear", "velocity": [3, -2]}},
    {"type": "rectangle", "center": [350, 250], "size": [30, 30],
     "motion": {"type": "waypoints", "points": [[350, 250], [350, 150]], "speed": 10, "cycle": "pingpong"}}
  ],
  "pairs": [
    {"name": "pair1", "start": {"i": [40, 60], "j": [60, 60]}, "goal": {"i": [480, 330], "j": [500, 330]}},
    {"name": "pair2", "start": {"i": [40, 340], "j": [60, 340]}, "goal": {"i": [480, 80], "j": [500, 80]}}
  ]
}
)";

    // Only the required keys.
    const std::string minimal = R"(name: minimal
world: {bounds: [0, 0, 100, 50]}
robot: {radius: 2}
stick: {length: 10, width: 3}
pairs:
  - {name: p, start: {i: [10, 10], j: [20, 10]}, goal: {i: [80, 40], j: [90, 40]}}
)";

    // The message parseScenario() throws for text, or "(no error)".
    std::string errorFor(const std::string &text, const std::string &source = "test.yaml")
    {
        try
        {
            twinmcs::parseScenario(text, source);
        }
        catch (const ScenarioError &e)
        {
            return e.what();
        }
        return "(no error)";
    }

    bool contains(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    // What each shipped scenario holds, by file stem.
    struct Shipped
    {
        std::size_t obstacles;
        std::size_t pairs;
        bool moving;
        bool paperWorld;
    };
    const std::map<std::string, Shipped> shipped = {
        {"paper-static-8", {8, 2, false, true}},     {"paper-static-10", {10, 2, false, true}},
        {"paper-static-12", {12, 2, false, true}},   {"paper-static-15", {15, 2, false, true}},
        {"paper-dynamic-8", {8, 2, true, true}},     {"paper-dynamic-10", {10, 2, true, true}},
        {"paper-dynamic-12", {12, 2, true, true}},   {"paper-dynamic-15", {15, 2, true, true}},
        {"open", {0, 1, false, true}},               {"narrow-gap", {2, 1, false, true}},
        {"concave-trap", {1, 1, false, true}},       {"corridor-sweep", {3, 1, true, false}},
        {"two-pairs-opening", {2, 2, false, false}},
    };

    void checkPaperWorld(const Scenario &s)
    {
        BOOST_TEST(s.bounds().xmin() == 0.0);
        BOOST_TEST(s.bounds().ymin() == 0.0);
        BOOST_TEST(s.bounds().xmax() == 550.0);
        BOOST_TEST(s.bounds().ymax() == 400.0);
        BOOST_TEST(s.robot().radius() == 5.0);
        BOOST_TEST(s.robot().maxSpeed() == 20.0);
        BOOST_TEST(s.stick().length() == 20.0);
        BOOST_TEST(s.stick().width() == 10.0);
        BOOST_TEST(s.stick().tolerance() == 0.5);
        BOOST_TEST(s.goalTolerance() == 2.0);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(shipped_scenarios_load)
{
    std::set<std::string> seen;
    for (const auto &entry : fs::directory_iterator("scenarios"))
    {
        if (entry.path().extension() != ".yaml")
            continue;
        const std::string stem = entry.path().stem().string();
        BOOST_TEST_CONTEXT(entry.path().string())
        {
            const Scenario s = twinmcs::loadScenario(entry.path().string());
            BOOST_TEST(s.name() == stem);
            const auto expected = shipped.find(stem);
            BOOST_TEST_REQUIRE((expected != shipped.end()), "no expected contents for " << stem);
            if (expected->second.paperWorld)
                checkPaperWorld(s);
            BOOST_TEST(s.obstacles().size() == expected->second.obstacles);
            BOOST_TEST(s.pairs().size() == expected->second.pairs);
            BOOST_TEST(s.hasMovingObstacles() == expected->second.moving);
            seen.insert(stem);
        }
    }
    BOOST_TEST(seen.size() == shipped.size());
}

BOOST_AUTO_TEST_CASE(paper_scenarios_grow_by_adding_obstacles)
{
    const Scenario s15 = twinmcs::loadScenario("scenarios/paper-static-15.yaml");
    std::set<Obstacle::Shape> shapes;
    for (const auto &o : s15.obstacles())
        shapes.insert(o.shape());
    BOOST_TEST(shapes.size() == 3u);
    for (const char *name : {"paper-static-8", "paper-static-10", "paper-static-12"})
    {
        const Scenario s = twinmcs::loadScenario(std::string("scenarios/") + name + ".yaml");
        for (std::size_t k = 0; k < s.obstacles().size(); ++k)
        {
            BOOST_TEST_CONTEXT(name << " obstacle " << k)
            {
                const Obstacle &a = s.obstacles()[k], &b = s15.obstacles()[k];
                BOOST_TEST((a.shape() == b.shape()));
                BOOST_TEST((a.center() == b.center()));
                BOOST_TEST(a.radius() == b.radius());
                BOOST_TEST((a.outline() == b.outline()));
            }
        }
        for (std::size_t k = 0; k < s.pairs().size(); ++k)
        {
            BOOST_TEST((s.pairs()[k].start().i == s15.pairs()[k].start().i));
            BOOST_TEST((s.pairs()[k].goal().j == s15.pairs()[k].goal().j));
        }
    }
}

BOOST_AUTO_TEST_CASE(formats_example_loads)
{
    const Scenario s = twinmcs::parseScenario(formatsExample, "example.yaml");
    BOOST_TEST(s.name() == "paper-static-10");
    checkPaperWorld(s);
    BOOST_TEST_REQUIRE(s.obstacles().size() == 5u);
    const auto &o = s.obstacles();
    BOOST_TEST((o[0].shape() == Obstacle::Shape::Circle));
    BOOST_TEST(o[0].radius() == 20.0);
    BOOST_TEST((o[1].shape() == Obstacle::Shape::Rectangle));
    BOOST_TEST(o[1].angle() == 0.3);
    BOOST_TEST((o[1].size() == twinmcs::Vec2(40, 60)));
    BOOST_TEST((o[2].shape() == Obstacle::Shape::Polygon));
    BOOST_TEST(o[2].outline().size() == 3u);
    BOOST_TEST((o[2].center() == twinmcs::Vec2(400, 50)));
    BOOST_TEST((o[3].motion().type() == ObstacleMotion::Type::Linear));
    BOOST_TEST((o[3].motion().velocity() == twinmcs::Vec2(3, -2)));
    BOOST_TEST((o[4].motion().type() == ObstacleMotion::Type::Waypoints));
    BOOST_TEST((o[4].motion().cycle() == ObstacleMotion::Cycle::PingPong));
    BOOST_TEST(o[4].motion().speed() == 10.0);
    BOOST_TEST(s.hasMovingObstacles());
    BOOST_TEST_REQUIRE(s.pairs().size() == 2u);
    BOOST_TEST(s.pairs()[0].name() == "pair1");
    BOOST_TEST((s.pairs()[1].goal().j == twinmcs::Vec2(500, 80)));
}

BOOST_AUTO_TEST_CASE(json_form_loads)
{
    const Scenario yaml = twinmcs::parseScenario(formatsExample, "example.yaml");
    const Scenario json = twinmcs::parseScenario(formatsExampleJson, "example.json");
    BOOST_TEST(json.name() == yaml.name());
    BOOST_TEST(json.stick().tolerance() == yaml.stick().tolerance());
    BOOST_TEST_REQUIRE(json.obstacles().size() == yaml.obstacles().size());
    for (std::size_t k = 0; k < json.obstacles().size(); ++k)
    {
        BOOST_TEST((json.obstacles()[k].shape() == yaml.obstacles()[k].shape()));
        BOOST_TEST((json.obstacles()[k].outline() == yaml.obstacles()[k].outline()));
        BOOST_TEST((json.obstacles()[k].motion().type() == yaml.obstacles()[k].motion().type()));
    }
    BOOST_TEST(json.pairs().size() == yaml.pairs().size());
    // Compact JSON, without blanks after the colons, too.
    BOOST_TEST(twinmcs::parseScenario(R"({"name":"c","world":{"bounds":[0,0,10,10]},"robot":{"radius":1},)"
                                      R"("stick":{"length":2,"width":1},"obstacles":[],)"
                                      R"("pairs":[{"name":"p","start":{"i":[1,1],"j":[3,1]},)"
                                      R"("goal":{"i":[6,6],"j":[8,6]}}]})",
                                      "compact.json")
                   .pairs()
                   .size() == 1u);
}

BOOST_AUTO_TEST_CASE(defaults_applied)
{
    const Scenario s = twinmcs::parseScenario(minimal, "minimal.yaml");
    BOOST_TEST(s.robot().maxSpeed() == 20.0);
    BOOST_TEST(s.stick().tolerance() == 0.5);
    BOOST_TEST(s.goalTolerance() == 2.0);
    BOOST_TEST(s.obstacles().empty());
    BOOST_TEST(twinmcs::parseScenario(minimal + "obstacles:\n", "null.yaml").obstacles().empty());
    BOOST_TEST(twinmcs::parseScenario(minimal + "obstacles: []\n", "empty.yaml").obstacles().empty());

    // A rectangle's angle defaults to 0; a waypoints motion may stand in for the centre.
    const Scenario moving = twinmcs::parseScenario(
        minimal + "obstacles:\n"
                  "  - {type: rectangle, center: [50, 25], size: [4, 6]}\n"
                  "  - type: circle\n"
                  "    radius: 3\n"
                  "    motion: {type: waypoints, points: [[30, 20], [40, 20], [40, 30]], speed: 2, cycle: loop}\n"
                  "  - type: polygon\n"
                  "    points: [[60, 10], [70, 10], [65, 15]]\n"
                  "    motion: {type: waypoints, points: [[60, 10], [60, 30]], speed: 1, cycle: stop}\n",
        "moving.yaml");
    BOOST_TEST_REQUIRE(moving.obstacles().size() == 3u);
    BOOST_TEST(moving.obstacles()[0].angle() == 0.0);
    BOOST_TEST((moving.obstacles()[1].center() == twinmcs::Vec2(30, 20)));
    BOOST_TEST((moving.obstacles()[1].motion().cycle() == ObstacleMotion::Cycle::Loop));
    BOOST_TEST((moving.obstacles()[2].motion().cycle() == ObstacleMotion::Cycle::Stop));
}

BOOST_AUTO_TEST_CASE(yaml_features_accepted)
{
    // A UTF-8 byte order mark, CRLF line ends, non-ASCII comments, quoted strings, explicit number tags and
    // anchors (within the alias budget) are all fine.
    std::string crlf;
    for (char c : minimal)
    {
        if (c == '\n')
            crlf += '\r';
        crlf += c;
    }
    BOOST_TEST(twinmcs::parseScenario("\xEF\xBB\xBF" + crlf, "bom.yaml").name() == "minimal");
    BOOST_TEST(twinmcs::parseScenario("# caf\xC3\xA9 \xE2\x9C\x93\n" + minimal, "utf8.yaml").name() == "minimal");
    const Scenario s = twinmcs::parseScenario(R"(name: 'quoted'
world: {bounds: [0, 0, !!float 100, 50]}
robot: {radius: +2.0e0}
stick: {length: 10, width: 3}
pairs:
  - {name: "p", start: &here {i: [10, 10], j: [20, 10]}, goal: *here}
)",
                                              "features.yaml");
    BOOST_TEST(s.name() == "quoted");
    BOOST_TEST(s.bounds().xmax() == 100.0);
    BOOST_TEST(s.robot().radius() == 2.0);
    BOOST_TEST((s.pairs()[0].goal().i == twinmcs::Vec2(10, 10)));
}

BOOST_AUTO_TEST_CASE(bad_fixtures_refused)
{
    // Every file in tests/data/bad/ -> the whole message after "tests/data/bad/<file>: ".
    const std::map<std::string, std::string> expected = {
        {"bad-pair-name.yaml", "pairs[1].name: must match [A-Za-z0-9_.-]+, got 'pair/2'"},
        {"bad-scenario-name.yaml", "name: must match [A-Za-z0-9_.-]+, got 'paper static'"},
        {"bounds-three-numbers.yaml",
         "world.bounds: expected four numbers [xmin, ymin, xmax, ymax], got a sequence of 3 items"},
        {"bounds-xmin-ge-xmax.yaml", "world.bounds: xmin must be less than xmax, got xmin 550 >= xmax 0"},
        {"bounds-ymin-ge-ymax.yaml", "world.bounds: ymin must be less than ymax, got ymin 400 >= ymax 400"},
        {"comments-only.yaml", "empty file: no YAML document (expected a mapping of scenario keys)"},
        {"complex-key.yaml", "a key must be a plain name, got a sequence of 2 items"},
        {"control-character.yaml", "not a YAML text file: control character 0x07 at line 1, column 11"},
        {"cyclic-alias.yaml", "an alias refers to a node that contains it (cyclic alias) (at line 3)"},
        {"duplicate-key.yaml", "stick.width: duplicate key"},
        {"duplicate-pair-names.yaml", "pairs[1].name: duplicate pair name 'pair1'"},
        {"empty-pairs.yaml", "pairs: must list at least one pair"},
        {"empty.yaml", "empty file: no YAML document (expected a mapping of scenario keys)"},
        {"goal-not-stick-length.yaml",
         "pairs[1].goal: robot centres are 19 apart, but the stick length is 20 within 0.5"},
        {"huge-number.yaml", "obstacles[1].angle: must be finite, got 1e999 (too large for a double)"},
        {"inf-bounds.yaml", "world.bounds[2]: must be finite, got .inf"},
        {"json-quoted-number.json", "robot.radius: expected a number, got the quoted string '5'"},
        {"latin1.yaml", "not a YAML text file: invalid UTF-8 byte 0xe9 at line 2, column 10"},
        {"missing-bounds.yaml", "world.bounds: missing required key"},
        {"missing-circle-center.yaml", "obstacles[3].center: missing required key"},
        {"missing-motion-cycle.yaml", "obstacles[4].motion.cycle: missing required key"},
        {"missing-name.yaml", "name: missing required key"},
        {"missing-obstacle-type.yaml", "obstacles[0].type: missing required key"},
        {"missing-pair-goal.yaml", "pairs[0].goal: missing required key"},
        {"missing-pair-name.yaml", "pairs[1].name: missing required key"},
        {"missing-pairs.yaml", "pairs: missing required key"},
        {"missing-robot-radius.yaml", "robot.radius: missing required key"},
        {"missing-start-j.yaml", "pairs[0].start.j: missing required key"},
        {"missing-stick-length.yaml", "stick.length: missing required key"},
        {"missing-stick-width.yaml", "stick.width: missing required key"},
        {"missing-world.yaml", "world: missing required key"},
        {"motion-one-point.yaml", "obstacles[4].motion.points: needs at least 2 points, got 1"},
        {"multi-document.yaml", "more than one YAML document (a scenario file holds one) (at line 3)"},
        {"name-not-string.yaml", "name: expected a string, got a sequence of 1 item"},
        {"nan-radius.yaml", "obstacles[0].radius: must be finite, got .nan"},
        {"negative-max-speed.yaml", "robot.max_speed: must be positive, got -1"},
        {"negative-obstacle-radius.yaml", "obstacles[3].radius: must be positive, got -3"},
        {"negative-stick-width.yaml", "stick.width: must be positive, got -10"},
        {"not-yaml.yaml", "not valid YAML: end of sequence flow not found at line 3, column 6"},
        {"nul-bytes.yaml", "not a YAML text file: NUL byte at line 1, column 8"},
        {"null-document.yaml", "empty document (expected a mapping of scenario keys)"},
        {"number-hex.yaml", "robot.max_speed: expected a number, got '0x14'"},
        {"number-null.yaml", "robot.radius: expected a number, got null"},
        {"number-quoted.yaml", "obstacles[0].radius: expected a number, got the quoted string '20'"},
        {"obstacles-not-sequence.yaml", "obstacles: expected a sequence, got 'none'"},
        {"pairs-not-sequence.yaml", "pairs: expected a sequence, got a mapping"},
        {"point-as-string.yaml",
         "obstacles[0].center: a point is exactly two numbers [x, y], got the quoted string '300, 100'"},
        {"point-not-number.yaml", "obstacles[0].center[1]: expected a number, got 'abc'"},
        {"point-three-numbers.yaml",
         "pairs[1].start.i: a point is exactly two numbers [x, y], got a sequence of 3 items"},
        {"polygon-closed.yaml",
         "obstacles[2].points: the last point repeats the first; a polygon closes by itself, so leave it out"},
        {"polygon-collinear.yaml", "obstacles[2].points: edges 0 and 2 overlap"},
        {"polygon-repeated-vertex.yaml", "obstacles[2].points: repeats vertex 1 as vertex 2"},
        {"polygon-self-crossing.yaml", "obstacles[2].points: crosses itself: edge 1 meets edge 3"},
        {"polygon-two-points.yaml", "obstacles[2].points: a polygon needs at least 3 points, got 2"},
        {"polygon-waypoints-mismatch.yaml",
         "obstacles[2].motion.points[0]: must equal the obstacle's first vertex points[0] [400, 50] (a waypoints "
         "motion starts where the obstacle is), got [430, 120]"},
        {"polygon-with-center.yaml", "obstacles[2].center: unknown key (expected one of: type, points, motion)"},
        {"robot-not-mapping.yaml", "robot: expected a mapping, got '5'"},
        {"start-not-stick-length.yaml",
         "pairs[0].start: robot centres are 30 apart, but the stick length is 20 within 0.5"},
        {"tab-indent.yaml", "not valid YAML: illegal map value at line 4, column 8"},
        {"tolerance-too-large.yaml", "stick.tolerance: must be less than the stick length 20, got 25"},
        {"top-level-scalar.yaml", "the top level must be a mapping of scenario keys, got 'hello'"},
        {"top-level-sequence.yaml", "the top level must be a mapping of scenario keys, got a sequence of 2 items"},
        {"unknown-cycle.yaml", "obstacles[4].motion.cycle: unknown cycle 'bounce' (expected loop, pingpong or stop)"},
        {"unknown-motion-key.yaml", "obstacles[3].motion.acceleration: unknown key (expected one of: type, velocity)"},
        {"unknown-motion-type.yaml",
         "obstacles[3].motion.type: unknown motion type 'static' (expected linear or waypoints)"},
        {"unknown-obstacle-key.yaml",
         "obstacles[1].colour: unknown key (expected one of: type, center, size, angle, motion)"},
        {"unknown-obstacle-type.yaml",
         "obstacles[2].type: unknown obstacle type 'triangle' (expected circle, rectangle or polygon)"},
        {"unknown-pair-key.yaml", "pairs[1].speed: unknown key (expected one of: name, start, goal)"},
        {"unknown-placement-key.yaml", "pairs[1].start.k: unknown key (expected one of: i, j)"},
        {"unknown-robot-key.yaml", "robot.maxSpeed: unknown key (expected one of: radius, max_speed)"},
        {"unknown-top-key.yaml",
         "colour: unknown key (expected one of: name, world, robot, stick, goal_tolerance, obstacles, pairs)"},
        {"unknown-world-key.yaml", "world.size: unknown key (expected one of: bounds)"},
        {"utf16.yaml", "not a YAML text file: invalid UTF-8 byte 0xff at line 1, column 1"},
        {"waypoints-center-mismatch.yaml",
         "obstacles[4].motion.points[0]: must equal the obstacle's center [350, 250] (a waypoints motion starts "
         "where the obstacle is), got [350, 251]"},
        {"zero-goal-tolerance.yaml", "goal_tolerance: must be positive, got 0"},
        {"zero-motion-speed.yaml", "obstacles[4].motion.speed: must be positive, got 0"},
        {"zero-rectangle-size.yaml", "obstacles[1].size[1]: must be positive, got 0"},
        {"zero-robot-radius.yaml", "robot.radius: must be positive, got 0"},
        {"zero-stick-length.yaml", "stick.length: must be positive, got 0"},
        {"zero-stick-tolerance.yaml", "stick.tolerance: must be positive, got 0"},
    };
    std::set<std::string> seen;
    for (const auto &entry : fs::directory_iterator("tests/data/bad"))
    {
        const std::string file = entry.path().filename().string();
        const std::string path = "tests/data/bad/" + file;
        BOOST_TEST_CONTEXT(path)
        {
            const auto want = expected.find(file);
            BOOST_TEST_REQUIRE((want != expected.end()), "no expected message for " << file);
            std::string message = "(no error)";
            try
            {
                twinmcs::loadScenario(path);
            }
            catch (const ScenarioError &e)
            {
                message = e.what();
                BOOST_TEST(e.file() == path);
            }
            BOOST_TEST(message == path + ": " + want->second);
            seen.insert(file);
        }
    }
    BOOST_TEST(seen.size() == expected.size());
}

BOOST_AUTO_TEST_CASE(error_parts)
{
    try
    {
        twinmcs::loadScenario("tests/data/bad/negative-obstacle-radius.yaml");
        BOOST_FAIL("no error");
    }
    catch (const ScenarioError &e)
    {
        BOOST_TEST(e.file() == "tests/data/bad/negative-obstacle-radius.yaml");
        BOOST_TEST(e.keyPath() == "obstacles[3].radius");
        BOOST_TEST(e.reason() == "must be positive, got -3");
        BOOST_TEST(e.message() == std::string(e.what()));
        const ompl::Exception &base = e;
        BOOST_TEST(contains(base.what(), "obstacles[3].radius: must be positive, got -3"));
    }
    // Only the first problem is reported.
    BOOST_TEST(errorFor("name: 'a b'\nworld: 3\n") == "test.yaml: name: must match [A-Za-z0-9_.-]+, got 'a b'");
}

BOOST_AUTO_TEST_CASE(unreadable_files)
{
    BOOST_TEST(contains(errorFor("", "x.yaml"), "x.yaml: empty file"));
    BOOST_CHECK_EXCEPTION(twinmcs::loadScenario("tests/data/no-such-file.yaml"), ScenarioError,
                          [](const ScenarioError &e) {
                              return std::string(e.what()) ==
                                     "tests/data/no-such-file.yaml: cannot open: No such file or directory";
                          });
    BOOST_CHECK_EXCEPTION(twinmcs::loadScenario("scenarios"), ScenarioError, [](const ScenarioError &e) {
        return std::string(e.what()) == "scenarios: cannot read: it is a directory";
    });
}

BOOST_AUTO_TEST_CASE(billion_laughs, *utf::timeout(20))
{
    std::string text = "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
    for (char c = 'b'; c <= 'i'; ++c)
    {
        text += std::string(1, c) + ": &" + c + " [";
        for (int k = 0; k < 9; ++k)
            text += std::string(k ? ", *" : "*") + static_cast<char>(c - 1);
        text += "]\n";
    }
    BOOST_TEST(errorFor(text) ==
               "test.yaml: more than 500000 YAML nodes once aliases are expanded (an alias bomb?) (at line 6)");
    // Used as the value of a known key, after a good scenario.
    BOOST_TEST(contains(errorFor("obstacles: &o []\n" + minimal.substr(0, minimal.find("pairs")) + text +
                                 "pairs: *i\n"),
                        "once aliases are expanded"));
}

BOOST_AUTO_TEST_CASE(deep_nesting, *utf::timeout(20))
{
    const std::size_t n = 100000;
    BOOST_TEST(errorFor(std::string(n, '[') + std::string(n, ']')) ==
               "test.yaml: nested deeper than 64 levels at line 1, column 64");
    std::string map;
    for (std::size_t k = 0; k < n; ++k)
        map += "{a: ";
    map += "1" + std::string(n, '}');
    BOOST_TEST(contains(errorFor(map), "nested deeper than 64 levels"));
    std::string dashes;
    for (std::size_t k = 0; k < n; ++k)
        dashes += "- ";
    BOOST_TEST(contains(errorFor(dashes + "x\n"), "nested deeper than 64 levels"));
    std::string indented;
    for (std::size_t k = 0; k < 1000; ++k)
        indented += std::string(k, ' ') + "a:\n";
    BOOST_TEST(errorFor(indented) == "test.yaml: nested deeper than 64 levels at line 65, column 65");
    // Brackets inside quotes, comments and block scalars do not count.
    const std::string quoted = "'" + std::string(200, '[') + "'";
    BOOST_TEST(contains(errorFor("x: " + quoted + "\n# " + std::string(200, '{') + "\ny: |\n  " +
                                 std::string(200, '[') + "\n"),
                        "test.yaml: x: unknown key"));
}

BOOST_AUTO_TEST_CASE(random_bytes, *utf::timeout(30))
{
    std::mt19937 rng(20240611u);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int round = 0; round < 20; ++round)
    {
        std::string text(4096, '\0');
        for (char &c : text)
            c = static_cast<char>(byte(rng));
        BOOST_CHECK_EXCEPTION(twinmcs::parseScenario(text, "noise.bin"), ScenarioError, [](const ScenarioError &e) {
            return contains(e.what(), "noise.bin: not a YAML text file: ");
        });
    }
    // Noise made of YAML's own punctuation is valid text, but never a scenario.
    const std::string alphabet = "ab01:-[]{},'\"&*!|>#?%@` \n\n  ";
    std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
    for (int round = 0; round < 300; ++round)
    {
        std::string text(1 + round * 7, ' ');
        for (char &c : text)
            c = alphabet[pick(rng)];
        BOOST_CHECK_THROW(twinmcs::parseScenario(text, "noise.yaml"), ScenarioError);
    }
}

BOOST_AUTO_TEST_CASE(oversized_input, *utf::timeout(60))
{
    const std::string big = "name: big\n# " + std::string(5u << 20, 'x') + "\n";
    BOOST_TEST(errorFor(big) == "test.yaml: file too large: " + std::to_string(big.size()) +
                                    " bytes (at most 4194304)");
    const fs::path file = fs::temp_directory_path() / "twinmcs-test-io-5mib.yaml";
    {
        std::ofstream out(file, std::ios::binary);
        out << big;
    }
    BOOST_CHECK_EXCEPTION(twinmcs::loadScenario(file.string()), ScenarioError, [&](const ScenarioError &e) {
        return std::string(e.what()) == file.string() + ": file too large: more than 4194304 bytes";
    });
    fs::remove(file);

    // Under the size cap, but too many nodes, or one flow collection too long for yaml-cpp's scanner.
    std::string items;
    for (int k = 0; k < 500001; ++k)
        items += "- 0\n";
    BOOST_TEST(errorFor(items) ==
               "test.yaml: more than 500000 YAML nodes once aliases are expanded (an alias bomb?) (at line 500000)");
    std::string flow = "[0";
    for (int k = 0; k < 300000; ++k)
        flow += ",0";
    BOOST_TEST(contains(errorFor(flow + "]"),
                        "test.yaml: a flow collection ([...] or {...}) has more than 250000 items"));
}

BOOST_AUTO_TEST_CASE(too_many_obstacles, *utf::timeout(30))
{
    // 50001 aliases of one circle: within the node budget (9 nodes each), over the obstacle cap.
    std::string text = minimal + "obstacles:\n  - &c {type: circle, center: [50, 25], radius: 1}\n";
    for (int k = 0; k < 50000; ++k)
        text += "  - *c\n";
    BOOST_TEST(errorFor(text) == "test.yaml: obstacles: too many: 50001 obstacles (at most 50000)");
}

BOOST_AUTO_TEST_CASE(whole_file_shapes)
{
    BOOST_TEST(errorFor("- 1\n- 2\n") ==
               "test.yaml: the top level must be a mapping of scenario keys, got a sequence of 2 items");
    BOOST_TEST(errorFor("just text") == "test.yaml: the top level must be a mapping of scenario keys, got 'just text'");
    BOOST_TEST(errorFor("   \n\n") == "test.yaml: empty file: no YAML document (expected a mapping of scenario keys)");
    BOOST_TEST(errorFor(std::string("name: a\0b", 9)) ==
               "test.yaml: not a YAML text file: NUL byte at line 1, column 8");
    BOOST_TEST(errorFor("name: \xC0\xAF\n") ==
               "test.yaml: not a YAML text file: invalid UTF-8 byte 0xc0 at line 1, column 7");
    BOOST_TEST(errorFor("name: \xED\xA0\x80\n") ==
               "test.yaml: not a YAML text file: invalid UTF-8 byte 0xed at line 1, column 7");
    BOOST_TEST(errorFor("a: &x [*x]\n") ==
               "test.yaml: an alias refers to a node that contains it (cyclic alias) (at line 1)");
}

BOOST_AUTO_TEST_CASE(streams_are_read_under_the_name_given)
{
    std::istringstream good(minimal);
    BOOST_TEST(twinmcs::readScenario(good, "<stdin>").name() == "minimal");
    std::istringstream bad("name: minimal\nworld: {bounds: [0, 0, 10]}\n");
    BOOST_CHECK_EXCEPTION(twinmcs::readScenario(bad, "<stdin>"), ScenarioError, [](const ScenarioError &e) {
        return e.file() == "<stdin>" && e.keyPath() == "world.bounds" &&
               std::string(e.what()).rfind("<stdin>: world.bounds: ", 0) == 0;
    });
    std::istringstream big(std::string(twinmcs::ScenarioLimits::maxBytes + 1, '#'));
    BOOST_CHECK_EXCEPTION(twinmcs::readScenario(big, "<stdin>"), ScenarioError, [](const ScenarioError &e) {
        return std::string(e.what()) == "<stdin>: file too large: more than 4194304 bytes";
    });
}
