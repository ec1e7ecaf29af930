// SPDX-License-Identifier: BSD-3-Clause
#include "Worlds.h"

#include <twinmcs/io/ScenarioWriter.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace twinmcs
{
    namespace
    {
        // The paper's robots and sticks. A pair's footprint is a capsule of radius 5 around the segment between
        // its robot centres: 30 px long, 10 px wide, inside a disc of radius 15 around the stick centre.
        constexpr double kRobotRadius = 5.0;
        constexpr double kMaxSpeed = 20.0;
        constexpr double kStickLength = 20.0;
        constexpr double kStickWidth = 10.0;
        constexpr double kStickTolerance = 0.5;
        constexpr double kGoalTolerance = 2.0;
        constexpr double kHalfStick = kStickLength / 2.0;
        constexpr double kReach = kHalfStick + kRobotRadius;

        // Circle fields.
        constexpr double kMinCircleRadius = 8.0;
        constexpr double kMaxCircleRadius = 20.0;
        /** Least gap between two circles, and between a circle and the bounds, px. */
        constexpr double kCircleGap = 12.0;
        /** Least clearance of a field query's start and goal footprints, px. */
        constexpr double kQueryClearance = 3.0;
        /** Least distance between a field query's start and goal stick centres, px. */
        constexpr double kQueryDistance = 250.0;
        /** Least number of circles that block the straight line of a field query. */
        constexpr std::size_t kBlockingCircles = 2;
        constexpr std::size_t kQueriesPerField = 3;
        /** Attempt budget of every rejection loop (a loop that runs out is a generator bug). */
        constexpr int kMaxAttempts = 1000000;

        // Maze: square cells of kCorridor px, walls kWall px thick between them.
        constexpr double kCorridor = 44.0;
        constexpr double kWall = 6.0;
        constexpr double kCellPitch = kCorridor + kWall;
        constexpr int kMazeColumns = 11;
        constexpr int kMazeRows = 8;

        /** Longest comment line of a world file, characters. */
        constexpr std::size_t kCommentWidth = 100;

        /**
         * std::mt19937_64 with our own conversions, whose results are fixed by the engine's output alone
         * (the standard distributions' are implementation-defined).
         */
        class WorldRandom
        {
        public:
            explicit WorldRandom(std::uint64_t seed) : engine_(seed) {}

            /** Uniform in [0, 1): the top 53 bits of one engine output, times 2^-53 (exact). */
            double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

            /** Uniform in [lo, hi). */
            double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

            /** An integer in [0, n), n > 0 (modulo: the bias is below 2^-60). */
            std::size_t below(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }

            /**
             * A random unit vector, by rejection in the unit disc and one square root (exactly rounded, so the
             * result is the same wherever IEEE arithmetic is; sin and cos are not).
             */
            Vec2 direction()
            {
                for (;;)
                {
                    const double u = uniform(-1.0, 1.0);
                    const double v = uniform(-1.0, 1.0);
                    const double s = u * u + v * v;
                    if (s > 0.0625 && s <= 1.0)
                    {
                        const double n = std::sqrt(s);
                        return {u / n, v / n};
                    }
                }
            }

        private:
            std::mt19937_64 engine_;
        };

        /** v rounded to 0.1 px. */
        double tenth(double v)
        {
            return std::round(v * 10.0) / 10.0;
        }

        Vec2 tenth(const Vec2 &p)
        {
            return {tenth(p.x()), tenth(p.y())};
        }

        /** "12.3": v with one decimal, for the descriptions. */
        std::string oneDecimal(double v)
        {
            std::array<char, 64> buffer{};
            const auto result =
                std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::fixed, 1);
            return std::string(buffer.data(), result.ptr);
        }

        double distance(const Vec2 &a, const Vec2 &b)
        {
            const double dx = a.x() - b.x(), dy = a.y() - b.y();
            return std::sqrt(dx * dx + dy * dy);
        }

        /** Distance from p to the segment [a, b], px. */
        double segmentDistance(const Vec2 &p, const Vec2 &a, const Vec2 &b)
        {
            const double ex = b.x() - a.x(), ey = b.y() - a.y();
            const double length2 = ex * ex + ey * ey;
            double t = length2 > 0.0 ? ((p.x() - a.x()) * ex + (p.y() - a.y()) * ey) / length2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            return distance(p, Vec2(a.x() + t * ex, a.y() + t * ey));
        }

        Vec2 stickCenter(const PairPlacement &p)
        {
            return {(p.i.x() + p.j.x()) / 2.0, (p.i.y() + p.j.y()) / 2.0};
        }

        /** An axis-aligned rectangle obstacle from its corners, px. */
        Obstacle box(double x0, double y0, double x1, double y1)
        {
            return Obstacle::rectangle(Vec2((x0 + x1) / 2.0, (y0 + y1) / 2.0), Vec2(x1 - x0, y1 - y0), 0.0);
        }

        /**
         * A U-shaped polygon that opens toward -x: outer box [x0, x1] x [y0, y1], arms `arm` px thick (in y),
         * the closed back `back` px thick (in x); its pocket is [x0, x1 - back] x [y0 + arm, y1 - arm].
         */
        Obstacle uShape(double x0, double y0, double x1, double y1, double arm, double back)
        {
            return Obstacle::polygon({Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1), Vec2(x0, y1 - arm),
                                      Vec2(x1 - back, y1 - arm), Vec2(x1 - back, y0 + arm), Vec2(x0, y0 + arm)});
        }

        /** A pair placement with the stick centred at c along the unit vector d (i behind, j ahead). */
        PairPlacement along(const Vec2 &c, const Vec2 &d)
        {
            return {Vec2(c.x() - kHalfStick * d.x(), c.y() - kHalfStick * d.y()),
                    Vec2(c.x() + kHalfStick * d.x(), c.y() + kHalfStick * d.y())};
        }

        const Vec2 kEast(1.0, 0.0);
        const Vec2 kWest(-1.0, 0.0);

        WorldBounds paperBounds()
        {
            return {0.0, 0.0, 550.0, 400.0};
        }

        GeneratedWorld makeWorld(const std::string &name, std::string description, const WorldBounds &bounds,
                                 std::vector<Obstacle> obstacles, std::vector<PairSpec> pairs, bool solvable = true)
        {
            return {name + ".yaml", name + ": " + std::move(description),
                    Scenario(name, bounds, RobotSpec(kRobotRadius, kMaxSpeed),
                             StickSpec(kStickLength, kStickWidth, kStickTolerance), kGoalTolerance,
                             std::move(obstacles), std::move(pairs)),
                    solvable};
        }

        // Circle fields.

        struct Circle
        {
            Vec2 center;
            double radius;
        };

        double boundsGap(const Circle &c, const WorldBounds &b)
        {
            return std::min({c.center.x() - b.xmin(), b.xmax() - c.center.x(), c.center.y() - b.ymin(),
                             b.ymax() - c.center.y()}) -
                   c.radius;
        }

        /**
         * `count` circles by random sequential placement: radius and centre drawn uniformly and rounded to 0.1 px,
         * kept if at least kCircleGap from every circle kept so far and from the bounds.
         */
        std::vector<Circle> circleField(std::size_t count, std::uint64_t seed, const WorldBounds &b)
        {
            WorldRandom random(seed);
            std::vector<Circle> circles;
            for (int attempt = 0; circles.size() < count; ++attempt)
            {
                if (attempt == kMaxAttempts)
                    throw std::runtime_error("make_worlds: could not place " + std::to_string(count) + " circles");
                const double r = tenth(random.uniform(kMinCircleRadius, kMaxCircleRadius));
                const double x = tenth(random.uniform(b.xmin() + r + kCircleGap, b.xmax() - r - kCircleGap));
                const double y = tenth(random.uniform(b.ymin() + r + kCircleGap, b.ymax() - r - kCircleGap));
                const Circle c{Vec2(x, y), r};
                const bool apart = std::all_of(circles.begin(), circles.end(), [&](const Circle &o) {
                    return distance(c.center, o.center) - c.radius - o.radius >= kCircleGap;
                });
                if (apart && boundsGap(c, b) >= kCircleGap)
                    circles.push_back(c);
            }
            return circles;
        }

        /** The clearance of the pair's footprint at p from the circles and the bounds, px. */
        double footprintClearance(const PairPlacement &p, const std::vector<Circle> &circles, const WorldBounds &b)
        {
            double clearance = std::numeric_limits<double>::infinity();
            for (const Vec2 &robot : {p.i, p.j})
                clearance = std::min({clearance, robot.x() - b.xmin(), b.xmax() - robot.x(), robot.y() - b.ymin(),
                                      b.ymax() - robot.y()});
            clearance -= kRobotRadius;
            for (const Circle &c : circles)
                clearance = std::min(clearance, segmentDistance(c.center, p.i, p.j) - kRobotRadius - c.radius);
            return clearance;
        }

        /** A footprint at a random place with a random heading, at least kQueryClearance clear. */
        PairPlacement randomPose(WorldRandom &random, const std::vector<Circle> &circles, const WorldBounds &b)
        {
            for (int attempt = 0; attempt < kMaxAttempts; ++attempt)
            {
                const double x = random.uniform(b.xmin() + kReach, b.xmax() - kReach);
                const double y = random.uniform(b.ymin() + kReach, b.ymax() - kReach);
                const PairPlacement raw = along(Vec2(x, y), random.direction());
                const PairPlacement p{tenth(raw.i), tenth(raw.j)};
                if (footprintClearance(p, circles, b) >= kQueryClearance)
                    return p;
            }
            throw std::runtime_error("make_worlds: no free pose in the circle field");
        }

        /** Circles that the straight line between the stick centres meets once grown by the pair's half-width. */
        std::size_t blockingCircles(const PairPlacement &start, const PairPlacement &goal,
                                    const std::vector<Circle> &circles)
        {
            const Vec2 a = stickCenter(start), b = stickCenter(goal);
            return static_cast<std::size_t>(std::count_if(circles.begin(), circles.end(), [&](const Circle &c) {
                return segmentDistance(c.center, a, b) < c.radius + kStickWidth / 2.0;
            }));
        }

        /** Three worlds on one random field of `count` circles, one query each. */
        void addFieldWorlds(std::vector<GeneratedWorld> &worlds, std::size_t count, std::uint64_t seed)
        {
            const WorldBounds bounds = paperBounds();
            const std::vector<Circle> circles = circleField(count, seed, bounds);
            std::vector<Obstacle> obstacles;
            for (const Circle &c : circles)
                obstacles.push_back(Obstacle::circle(c.center, c.radius));
            // The queries come from their own generator, so that the field does not depend on them.
            WorldRandom random(seed + 1000);
            for (std::size_t q = 1; q <= kQueriesPerField; ++q)
            {
                PairPlacement start{}, goal{};
                for (int attempt = 0;; ++attempt)
                {
                    if (attempt == kMaxAttempts)
                        throw std::runtime_error("make_worlds: no query in the circle field");
                    start = randomPose(random, circles, bounds);
                    goal = randomPose(random, circles, bounds);
                    if (distance(stickCenter(start), stickCenter(goal)) >= kQueryDistance &&
                        blockingCircles(start, goal, circles) >= kBlockingCircles)
                        break;
                }
                const std::string name = "field-" + std::to_string(count) + "-q" + std::to_string(q);
                const std::string n = std::to_string(count);
                std::string text = n + " random circles (seed " + std::to_string(seed) +
                                   "), radius 8-20 px, every two at least 12 px apart and every one at least 12 px "
                                   "from the bounds, so that the 10 px wide pair fits between any two (end-first). "
                                   "Query " + std::to_string(q) + " of 3 on this field (field-" + n +
                                   "-q1..q3 share the circles): start and goal with random headings, stick centres " +
                                   oneDecimal(distance(stickCenter(start), stickCenter(goal))) + " px apart, " +
                                   oneDecimal(footprintClearance(start, circles, bounds)) + " and " +
                                   oneDecimal(footprintClearance(goal, circles, bounds)) +
                                   " px clear. The straight line between them crosses " +
                                   std::to_string(blockingCircles(start, goal, circles)) +
                                   " circles grown by the pair's half-width: a greedy planner runs into obstacles.";
                worlds.push_back(makeWorld(name, std::move(text), bounds, obstacles,
                                           {PairSpec("pair1", start, goal)}));
            }
        }

        // Cups and U-traps.

        void addCupWorlds(std::vector<GeneratedWorld> &worlds)
        {
            worlds.push_back(makeWorld(
                "cup-1pair",
                "a U-shaped polygon (outer x = 220..320, y = 130..270, walls 15 px) in front of the "
                "start, its pocket (x = 220..305, y = 145..255) opening toward the start. The goal is straight "
                "behind the cup: moving greedily toward it the pair drives into the pocket and stops against the "
                "cup's bottom (front robot at x = 300); it has to back out and go round.",
                paperBounds(), {uShape(220.0, 130.0, 320.0, 270.0, 15.0, 15.0)},
                {PairSpec("pair1", along(Vec2(90.0, 200.0), kEast), along(Vec2(460.0, 200.0), kEast))}));
            worlds.push_back(makeWorld(
                "cup-2pairs",
                "two cups like cup-1pair's (outer x = 220..320, y = 40..160 and 240..360, walls 15 "
                "px; pockets y = 55..145 and 255..345, 80 px apart), each opening toward one pair's start, each "
                "pair's goal straight behind its cup. Both pairs run into a cup's bottom if greedy, and must "
                "go round without meeting each other (planned jointly).",
                paperBounds(),
                {uShape(220.0, 40.0, 320.0, 160.0, 15.0, 15.0), uShape(220.0, 240.0, 320.0, 360.0, 15.0, 15.0)},
                {PairSpec("pair1", along(Vec2(90.0, 100.0), kEast), along(Vec2(460.0, 100.0), kEast)),
                 PairSpec("pair2", along(Vec2(90.0, 300.0), kEast), along(Vec2(460.0, 300.0), kEast))}));
            worlds.push_back(makeWorld(
                "utrap-1pair",
                "a deep U-trap (a polygon, outer x = 150..380, y = 130..270; arms 30 px thick, back "
                "20 px) whose pocket (x = 150..360, y = 160..240: 210 px deep, 80 px wide) opens to the left, away "
                "from the goal. The pair starts deep in the pocket facing the goal, which is straight behind "
                "the back wall: to leave it has to drive about 200 px away from the goal, then go round. Like "
                "scenarios/concave-trap.yaml (pocket 90 px deep) but deeper and with longer arms.",
                paperBounds(), {uShape(150.0, 130.0, 380.0, 270.0, 30.0, 20.0)},
                {PairSpec("pair1", along(Vec2(330.0, 200.0), kEast), along(Vec2(480.0, 200.0), kEast))}));
            worlds.push_back(makeWorld(
                "utrap-2pairs",
                "one deep U-trap (a polygon, outer x = 130..400, y = 100..300; arms 30 px, back 20 px) "
                "whose pocket (x = 130..380, y = 130..270: 250 px deep, 140 px wide) opens to the left, away from "
                "the goals. Both pairs start side by side deep in the pocket facing their goals, which are "
                "straight behind the back wall: both have to leave through the one opening and go round.",
                paperBounds(), {uShape(130.0, 100.0, 400.0, 300.0, 30.0, 20.0)},
                {PairSpec("pair1", along(Vec2(340.0, 165.0), kEast), along(Vec2(480.0, 165.0), kEast)),
                 PairSpec("pair2", along(Vec2(340.0, 235.0), kEast), along(Vec2(480.0, 235.0), kEast))}));
        }

        // The maze.

        /** A perfect maze on a grid of cells: which walls between neighbouring cells stand. */
        struct Maze
        {
            int columns{0}, rows{0};
            /** eastWall[r * columns + c]: the wall between cells (c, r) and (c + 1, r). */
            std::vector<bool> eastWall;
            /** northWall[r * columns + c]: the wall between cells (c, r) and (c, r + 1). */
            std::vector<bool> northWall;
        };

        /** A perfect maze (a spanning tree of the grid) by randomised depth-first search from cell (0, 0). */
        Maze perfectMaze(int columns, int rows, std::uint64_t seed)
        {
            Maze maze{columns, rows, std::vector<bool>(columns * rows, true), std::vector<bool>(columns * rows, true)};
            WorldRandom random(seed);
            std::vector<bool> visited(columns * rows, false);
            std::vector<int> stack{0};
            visited[0] = true;
            while (!stack.empty())
            {
                const int cell = stack.back(), c = cell % columns, r = cell / columns;
                std::vector<int> next;
                if (c + 1 < columns && !visited[cell + 1])
                    next.push_back(cell + 1);
                if (r + 1 < rows && !visited[cell + columns])
                    next.push_back(cell + columns);
                if (c > 0 && !visited[cell - 1])
                    next.push_back(cell - 1);
                if (r > 0 && !visited[cell - columns])
                    next.push_back(cell - columns);
                if (next.empty())
                {
                    stack.pop_back();
                    continue;
                }
                const int to = next[random.below(next.size())];
                if (to == cell + 1)
                    maze.eastWall[cell] = false;
                else if (to == cell - 1)
                    maze.eastWall[to] = false;
                else if (to == cell + columns)
                    maze.northWall[cell] = false;
                else
                    maze.northWall[to] = false;
                visited[to] = true;
                stack.push_back(to);
            }
            return maze;
        }

        /** The number of cells on the maze's path from cell `from` to cell `to` (breadth-first search). */
        int mazePathCells(const Maze &maze, int from, int to)
        {
            const int columns = maze.columns;
            std::vector<int> depth(maze.columns * maze.rows, -1);
            std::vector<int> queue{from};
            depth[from] = 1;
            for (std::size_t k = 0; k < queue.size(); ++k)
            {
                const int cell = queue[k], c = cell % columns, r = cell / columns;
                const std::array<std::pair<bool, int>, 4> moves{
                    {{c + 1 < columns && !maze.eastWall[cell], cell + 1},
                     {c > 0 && !maze.eastWall[cell - 1], cell - 1},
                     {r + 1 < maze.rows && !maze.northWall[cell], cell + columns},
                     {r > 0 && !maze.northWall[cell - columns], cell - columns}}};
                for (const auto &[open, next] : moves)
                    if (open && depth[next] < 0)
                    {
                        depth[next] = depth[cell] + 1;
                        queue.push_back(next);
                    }
            }
            return depth[to];
        }

        /** Low edge of the wall band after cell index k (x or y), px: cell k spans [k * pitch, k * pitch + 44]. */
        double wallLow(int k)
        {
            return k * kCellPitch + kCorridor;
        }

        /**
         * The maze's walls as rectangles: each run of standing walls along one grid line is one rectangle,
         * which also covers the wall posts at both of its ends (every post touches a standing wall, since a
         * perfect maze has no cycle round a post, so no post is left open).
         */
        std::vector<Obstacle> mazeWalls(const Maze &maze, double width, double height)
        {
            std::vector<Obstacle> walls;
            // Start of a run along cells k..: the post below cell k (none below the first cell).
            const auto runLow = [](int k) { return k == 0 ? 0.0 : k * kCellPitch - kWall; };
            const auto runHigh = [](int k, int cells, double extent) {
                return k == cells - 1 ? extent : k * kCellPitch + kCellPitch;
            };
            for (int c = 0; c + 1 < maze.columns; ++c)
                for (int r = 0; r < maze.rows;)
                {
                    if (!maze.eastWall[r * maze.columns + c])
                    {
                        ++r;
                        continue;
                    }
                    int last = r;
                    while (last + 1 < maze.rows && maze.eastWall[(last + 1) * maze.columns + c])
                        ++last;
                    walls.push_back(box(wallLow(c), runLow(r), wallLow(c) + kWall, runHigh(last, maze.rows, height)));
                    r = last + 1;
                }
            for (int r = 0; r + 1 < maze.rows; ++r)
                for (int c = 0; c < maze.columns;)
                {
                    if (!maze.northWall[r * maze.columns + c])
                    {
                        ++c;
                        continue;
                    }
                    int last = c;
                    while (last + 1 < maze.columns && maze.northWall[r * maze.columns + last + 1])
                        ++last;
                    walls.push_back(box(runLow(c), wallLow(r), runHigh(last, maze.columns, width), wallLow(r) + kWall));
                    c = last + 1;
                }
            return walls;
        }

        void addMazeWorld(std::vector<GeneratedWorld> &worlds)
        {
            constexpr std::uint64_t seed = 44;
            const double width = kMazeColumns * kCellPitch - kWall, height = kMazeRows * kCellPitch - kWall;
            const Maze maze = perfectMaze(kMazeColumns, kMazeRows, seed);
            const int goalCell = kMazeColumns * kMazeRows - 1;
            std::vector<Obstacle> walls = mazeWalls(maze, width, height);
            const auto cellCenter = [](int c, int r) {
                return Vec2(c * kCellPitch + kCorridor / 2.0, r * kCellPitch + kCorridor / 2.0);
            };
            const std::string count = std::to_string(walls.size());
            worlds.push_back(makeWorld(
                "maze-44",
                "a perfect maze (randomised depth-first search, seed 44) on 11 x 8 square cells of 44 "
                "px, with walls 6 px thick between them (" + count + " rectangles, each a run of walls with its "
                "posts); the world bounds, 544 x 394 px, are the outer wall, so every corridor is 44 px wide. Start "
                "in the lower left cell, goal in the upper right one; the maze's path between them passes " +
                    std::to_string(mazePathCells(maze, 0, goalCell)) + " "
                "cells. The pair (30 px long) turns in any cell: its 15 px disc fits a 44 px cell with 7 px spare.",
                WorldBounds(0.0, 0.0, width, height), std::move(walls),
                {PairSpec("pair1", along(cellCenter(0, 0), kEast),
                          along(cellCenter(kMazeColumns - 1, kMazeRows - 1), kEast))}));
        }

        // Doors, a parked pair, a sealed goal.

        void addDoorWorlds(std::vector<GeneratedWorld> &worlds)
        {
            worlds.push_back(makeWorld(
                "door-narrow",
                "a horizontal wall across the world (y = 250..266, 16 px thick) with one door "
                "off-centre at x = 368.5..391.5 (23 px: narrower than the pair's 30 px length, wider than its "
                "10 px width). Start (below) and goal (above) have the stick horizontal, parallel to the wall: "
                "the pair must turn its stick upright, pass end-first with 6.5 px to spare on either side and "
                "turn back. Like scenarios/narrow-gap.yaml, with the wall elsewhere and the door off-centre.",
                paperBounds(), {box(0.0, 250.0, 368.5, 266.0), box(391.5, 250.0, 550.0, 266.0)},
                {PairSpec("pair1", along(Vec2(160.0, 120.0), kEast), along(Vec2(440.0, 330.0), kEast))}));
            worlds.push_back(makeWorld(
                "door-swap-2pairs",
                "a wall at x = 300..324 (24 px thick) with one door, y = 241..259 (18 px), off-centre. "
                "pair1 goes left to right, pair2 right to left, on the door's line y = 250, each to the "
                "other's start: they meet head-on. A pair passes end-first with 4 px to spare on either side; "
                "two pairs side by side need more than 20 px, so only one pair at a time fits in the door and "
                "the other must make way. (At 40-50 px, two 10 px wide pairs would pass each other in it.)",
                paperBounds(), {box(300.0, 0.0, 324.0, 241.0), box(300.0, 259.0, 324.0, 400.0)},
                {PairSpec("pair1", along(Vec2(70.0, 250.0), kEast), along(Vec2(490.0, 250.0), kEast)),
                 PairSpec("pair2", along(Vec2(490.0, 250.0), kWest), along(Vec2(70.0, 250.0), kWest))}));
        }

        void addParkedWorld(std::vector<GeneratedWorld> &worlds)
        {
            worlds.push_back(makeWorld(
                "parked-2pairs",
                "a block x = 200..350 across the world, pierced by one corridor y = 191..209 "
                "(18 px: one pair end-first, 4 px to spare on either side; two pairs cannot pass each other in "
                "it), with a side niche above it at x = 265..315, y = 209..227. pair2 is parked in the corridor: "
                "its start (stick centre x = 235) and goal (x = 241) are 6 px apart. pair1 crosses from the "
                "left room to the right one through the corridor, its only route: it can only pass if pair2 "
                "moves aside, into the niche (or out of the corridor) and back.",
                paperBounds(),
                {box(200.0, 0.0, 350.0, 191.0), box(200.0, 209.0, 265.0, 400.0), box(265.0, 227.0, 315.0, 400.0),
                 box(315.0, 209.0, 350.0, 400.0)},
                {PairSpec("pair1", along(Vec2(70.0, 200.0), kEast), along(Vec2(480.0, 200.0), kEast)),
                 PairSpec("pair2", along(Vec2(235.0, 200.0), kEast), along(Vec2(241.0, 200.0), kEast))}));
        }

        void addSealedWorld(std::vector<GeneratedWorld> &worlds)
        {
            worlds.push_back(makeWorld(
                "sealed-goal",
                "the goal lies inside a closed ring of four rectangles 15 px thick (outer box "
                "x = 365..485, y = 135..265; inner box x = 380..470, y = 150..250), each overlapping its two "
                "neighbours at the corners, so the ring has no gap at all. The start is outside: no plan can "
                "reach the goal (unsolvable by construction): a planner can return no plan or an approximate "
                "one, never an exact one (rrtconnect gives an approximate plan after its time limit).",
                paperBounds(),
                {box(365.0, 135.0, 485.0, 150.0), box(470.0, 135.0, 485.0, 265.0), box(365.0, 250.0, 485.0, 265.0),
                 box(365.0, 135.0, 380.0, 265.0)},
                {PairSpec("pair1", along(Vec2(100.0, 200.0), kEast), along(Vec2(425.0, 200.0), kEast))},
                false));
        }
    }  // namespace

    std::vector<GeneratedWorld> makeWorlds()
    {
        std::vector<GeneratedWorld> worlds;
        addFieldWorlds(worlds, 50, 50);
        addFieldWorlds(worlds, 75, 75);
        addFieldWorlds(worlds, 100, 100);
        addCupWorlds(worlds);
        addMazeWorld(worlds);
        addDoorWorlds(worlds);
        addParkedWorld(worlds);
        addSealedWorld(worlds);
        return worlds;
    }

    std::string worldFileText(const GeneratedWorld &world)
    {
        // The description's words wrapped into comment lines of at most kCommentWidth characters.
        std::string text, line;
        std::istringstream words(world.description);
        for (std::string word; words >> word;)
        {
            if (!line.empty() && 2 + line.size() + 1 + word.size() > kCommentWidth)
            {
                text += "# " + line + "\n";
                line.clear();
            }
            line += (line.empty() ? "" : " ") + word;
        }
        text += "# " + line + "\n";
        text += "# Generated by tools/make_worlds.cpp; do not edit (regenerate as docs/scenarios.md says).\n";
        return text + writeScenarioYaml(world.scenario);
    }
}  // namespace twinmcs
