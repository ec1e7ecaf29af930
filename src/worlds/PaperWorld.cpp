// SPDX-License-Identifier: BSD-3-Clause
// The paper's layout drawn at random: two pairs crossing the 550 x 400 px world diagonally past 8-15 obstacles.
#include "WorldKinds.h"
#include "WorldSupport.h"

#include <limits>
#include <stdexcept>

namespace twinmcs::detail
{
    namespace
    {
        /** The 4 x 4 grid of cells the obstacles sit on (as in scenarios/paper-*.yaml), centres px. */
        constexpr std::array<double, 4> kColumns{130.0, 220.0, 305.0, 385.0};
        constexpr std::array<double, 4> kRows{80.0, 160.0, 250.0, 330.0};
        /** How far an obstacle's centre may move from its cell's centre, px. */
        constexpr double kJitter = 12.0;
        /** Least gap between the discs that hold two obstacles (the pair, 10 px wide, passes end-first), px. */
        constexpr double kGap = 12.0;
        /** Least gap between an obstacle's disc (its whole track, if it moves) and a start or goal footprint, px. */
        constexpr double kEndpointGap = 6.0;
        /** How far a moving obstacle travels from where it starts, px, and its speeds, px/s. */
        constexpr double kMinTravel = 20.0;
        constexpr double kMaxTravel = 40.0;
        constexpr double kMinObstacleSpeed = 5.0;
        constexpr double kMaxObstacleSpeed = 9.0;

        /** An obstacle with the disc around its reference point that holds it, px. */
        struct Placed
        {
            Obstacle obstacle;
            Vec2 centre;
            double radius;
            std::string shape;
        };

        /** One of four shapes by `kind`, of the paper's sizes, at `c` (the reference point). */
        Placed shapeAt(WorldRandom &random, std::size_t kind, const Vec2 &c)
        {
            const double s = random.uniform(0.8, 1.2);
            const auto scaled = [&](std::vector<Vec2> outline) {
                double reach = 0.0;
                for (Vec2 &p : outline)
                {
                    p = tenth(Vec2(c.x() + s * p.x(), c.y() + s * p.y()));
                    reach = std::max(reach, distance(p, c));
                }
                return std::make_pair(std::move(outline), reach);
            };
            switch (kind % 4)
            {
                case 0:
                {
                    const double r = tenth(random.uniform(14.0, 22.0));
                    return {Obstacle::circle(c, r), c, r, "circle"};
                }
                case 1:
                {
                    const double w = tenth(random.uniform(24.0, 36.0)), h = tenth(random.uniform(20.0, 36.0));
                    const double angle = std::round(random.uniform(-1.5, 1.5) * 100.0) / 100.0;
                    return {Obstacle::rectangle(c, Vec2(w, h), angle), c, std::sqrt(w * w + h * h) / 2.0, "rectangle"};
                }
                case 2:
                {
                    // A convex pentagon, as in paper-static-8.
                    auto [outline, reach] = scaled({{0, 18}, {-19, 4}, {-12, -18}, {12, -18}, {19, 4}});
                    return {Obstacle::polygon(std::move(outline)), c, reach, "convex pentagon"};
                }
                default:
                {
                    // A non-convex L, as in paper-static-8, its bounding box centred at c.
                    auto [outline, reach] =
                        scaled({{-17, -18}, {17, -18}, {17, -6}, {-4, -6}, {-4, 18}, {-17, 18}});
                    return {Obstacle::polygon(std::move(outline)), c, reach, "L (non-convex)"};
                }
            }
        }

        std::vector<PairSpec> paperPairs()
        {
            return {PairSpec("pair1", {Vec2(40, 60), Vec2(60, 60)}, {Vec2(480, 330), Vec2(500, 330)}),
                    PairSpec("pair2", {Vec2(40, 340), Vec2(60, 340)}, {Vec2(480, 80), Vec2(500, 80)})};
        }

        /** Least distance from the segment [a, b] (a track, or one point) to every start and goal footprint. */
        double endpointGap(const Vec2 &a, const Vec2 &b, const std::vector<PairSpec> &pairs)
        {
            double gap = std::numeric_limits<double>::infinity();
            for (const PairSpec &pair : pairs)
                for (const PairPlacement &p : {pair.start(), pair.goal()})
                    for (const Vec2 &robot : {p.i, p.j, stickCenter(p)})
                        gap = std::min(gap, segmentDistance(robot, a, b) - kRobotRadius);
            return gap;
        }
    }  // namespace

    GeneratedWorld paperWorld(std::size_t obstacles, bool moving, std::uint64_t seed)
    {
        const std::vector<PairSpec> pairs = paperPairs();
        WorldRandom random(seed);
        // Which cells hold an obstacle: a random choice of `obstacles` of the 16.
        std::vector<std::size_t> cells(16);
        for (std::size_t k = 0; k < cells.size(); ++k)
            cells[k] = k;
        for (std::size_t k = 0; k + 1 < cells.size(); ++k)
            std::swap(cells[k], cells[k + random.below(cells.size() - k)]);
        cells.resize(obstacles);
        std::sort(cells.begin(), cells.end());

        std::vector<Placed> placed;
        std::vector<Vec2> trackEnds;
        std::size_t movingCount = 0;
        for (std::size_t k = 0; k < cells.size(); ++k)
        {
            const Vec2 cell(kColumns[cells[k] % 4], kRows[cells[k] / 4]);
            for (int attempt = 0;; ++attempt)
            {
                if (attempt == kMaxAttempts)
                    throw std::runtime_error("generate paper: cannot place obstacle " + std::to_string(k));
                const Vec2 c = tenth(Vec2(cell.x() + random.uniform(-kJitter, kJitter),
                                          cell.y() + random.uniform(-kJitter, kJitter)));
                Placed p = shapeAt(random, k, c);
                Vec2 end = p.centre;
                double speed = 0.0;
                const bool moves = moving && random.below(5) < 2;
                if (moves)
                {
                    const Vec2 d = random.direction();
                    const double travel = random.uniform(kMinTravel, kMaxTravel);
                    end = tenth(Vec2(c.x() + travel * d.x(), c.y() + travel * d.y()));
                    speed = tenth(random.uniform(kMinObstacleSpeed, kMaxObstacleSpeed));
                }
                // The disc around the shape, over the whole track: inside the world, clear of the ends.
                const double reach = p.radius;
                const bool inside = std::min(c.x(), end.x()) - reach > 0.0 && std::max(c.x(), end.x()) + reach < 550.0 &&
                                    std::min(c.y(), end.y()) - reach > 0.0 && std::max(c.y(), end.y()) + reach < 400.0;
                if (!inside || endpointGap(c, end, pairs) - reach < kEndpointGap)
                    continue;
                // Static obstacles keep their gap from one another at t = 0 (moving ones may meet others later).
                const bool apart = std::all_of(placed.begin(), placed.end(), [&](const Placed &o) {
                    return distance(o.centre, p.centre) - o.radius - reach >= kGap;
                });
                if (!apart)
                    continue;
                if (moves)
                {
                    // The track of the reference point (a polygon's first vertex), moved as the centre is.
                    const Vec2 from = p.shape == "circle" || p.shape == "rectangle" ? c : p.obstacle.outline().front();
                    const ObstacleMotion motion = ObstacleMotion::waypoints(
                        {from, tenth(from + (end - c))}, speed, ObstacleMotion::Cycle::PingPong);
                    ++movingCount;
                    p.obstacle = p.shape == "circle" ? Obstacle::circle(c, p.obstacle.radius(), motion)
                                 : p.shape == "rectangle"
                                     ? Obstacle::rectangle(c, p.obstacle.size(), p.obstacle.angle(), motion)
                                     : Obstacle::polygon(p.obstacle.outline(), motion);
                }
                placed.push_back(std::move(p));
                break;
            }
        }
        std::vector<Obstacle> list;
        for (const Placed &p : placed)
            list.push_back(p.obstacle);
        const std::string n = std::to_string(obstacles);
        const std::string name = std::string("paper-") + (moving ? "dynamic-" : "static-") + n + "-s" + std::to_string(seed);
        std::string text = "the paper's layout drawn at random (seed " + std::to_string(seed) +
                           "): two pairs cross the 550 x 400 px world diagonally past " + n +
                           " obstacles (circles, rotated rectangles, convex pentagons and non-convex Ls of the paper's "
                           "sizes) on " + n + " random cells of the 4 x 4 grid of scenarios/paper-static-*.yaml, each "
                           "moved up to 12 px, every two at least 12 px apart and every one at least 6 px from every "
                           "start and goal.";
        if (moving)
            text += " " + std::to_string(movingCount) +
                    " of them move back and forth (pingpong) over 20-40 px at 5-9 px/s, their whole tracks at least "
                    "6 px from every start and goal.";
        return makeWorld(name, std::move(text), paperBounds(), std::move(list), pairs);
    }
}  // namespace twinmcs::detail
