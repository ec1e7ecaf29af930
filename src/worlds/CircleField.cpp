// SPDX-License-Identifier: BSD-3-Clause
// Random circle fields with one query each (the field-* worlds).
#include "WorldKinds.h"
#include "WorldSupport.h"

#include <limits>
#include <stdexcept>

namespace twinmcs::detail
{
    namespace
    {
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
                    throw std::runtime_error("generate circles: could not place " + std::to_string(count) + " circles");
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
            throw std::runtime_error("generate circles: no free pose in the circle field");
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
    }  // namespace

    GeneratedWorld circleFieldWorld(std::size_t count, std::uint64_t seed, std::size_t query)
    {
        const WorldBounds bounds = paperBounds();
        const std::vector<Circle> circles = circleField(count, seed, bounds);
        std::vector<Obstacle> obstacles;
        for (const Circle &c : circles)
            obstacles.push_back(Obstacle::circle(c.center, c.radius));
        // The queries come from their own generator, so that the field does not depend on them; query q is
        // the q-th one drawn.
        WorldRandom random(seed + 1000);
        PairPlacement start{}, goal{};
        for (std::size_t q = 1; q <= query; ++q)
            for (int attempt = 0;; ++attempt)
            {
                if (attempt == kMaxAttempts)
                    throw std::runtime_error("generate circles: no query in the circle field");
                start = randomPose(random, circles, bounds);
                goal = randomPose(random, circles, bounds);
                if (distance(stickCenter(start), stickCenter(goal)) >= kQueryDistance &&
                    blockingCircles(start, goal, circles) >= kBlockingCircles)
                    break;
            }
        const std::string n = std::to_string(count);
        const std::string field = "field-" + n + (seed == count ? "" : "-s" + std::to_string(seed));
        const std::string name = field + "-q" + std::to_string(query);
        std::string text = n + " random circles (seed " + std::to_string(seed) +
                           "), radius 8-20 px, every two at least 12 px apart and every one at least 12 px "
                           "from the bounds, so that the 10 px wide pair fits between any two (end-first). "
                           "Query " + std::to_string(query) + " of 3 on this field (" + field +
                           "-q1..q3 share the circles): start and goal with random headings, stick centres " +
                           oneDecimal(distance(stickCenter(start), stickCenter(goal))) + " px apart, " +
                           oneDecimal(footprintClearance(start, circles, bounds)) + " and " +
                           oneDecimal(footprintClearance(goal, circles, bounds)) +
                           " px clear. The straight line between them crosses " +
                           std::to_string(blockingCircles(start, goal, circles)) +
                           " circles grown by the pair's half-width: a greedy planner runs into obstacles.";
        return makeWorld(name, std::move(text), bounds, std::move(obstacles), {PairSpec("pair1", start, goal)});
    }
}  // namespace twinmcs::detail
