// SPDX-License-Identifier: BSD-3-Clause
// The scale worlds of bench/bench_scale (moved here unchanged: the same ompl::RNG draws in the same order).
#include "WorldKinds.h"

#include <twinmcs/model/ModelError.h>

#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>

namespace twinmcs::detail
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;
        /** Obstacle-free strip along the left and right edges, where the pairs start and end, px. */
        constexpr double kEdgeStrip = 100.0;

        /** A small star-shaped polygon around `center` (often non-convex), redrawn until the model accepts it. */
        Obstacle smallPolygon(ompl::RNG &rng, const Vec2 &center, double radius)
        {
            for (;;)
            {
                const int n = rng.uniformInt(3, 6);
                std::vector<Vec2> points;
                for (int k = 0; k < n; ++k)
                {
                    const double a = 2.0 * kPi * (k + rng.uniformReal(-0.25, 0.25)) / n;
                    const double r = radius * rng.uniformReal(0.6, 1.0);
                    points.push_back(center + r * Vec2(std::cos(a), std::sin(a)));
                }
                try
                {
                    return Obstacle::polygon(points);
                }
                catch (const ModelError &)
                {
                }
            }
        }
    }  // namespace

    GeneratedWorld scaleWorld(std::size_t obstacles, std::size_t pairs, std::uint32_t seed)
    {
        const double scale = std::sqrt(static_cast<double>(std::max<std::size_t>(obstacles, 10)) / 10.0);
        const WorldBounds bounds(0.0, 0.0, std::round(550.0 * scale), std::round(400.0 * scale));
        const double w = bounds.width(), h = bounds.height();
        ompl::RNG rng(seed + static_cast<std::uint32_t>(obstacles));
        std::vector<Obstacle> list;
        list.reserve(obstacles);
        for (std::size_t k = 0; k < obstacles; ++k)
        {
            const double extent = 25.0;  // no obstacle reaches farther than this from its centre
            // One draw per statement: the order of evaluation of function arguments is unspecified.
            const double x = rng.uniformReal(kEdgeStrip + extent, w - kEdgeStrip - extent);
            const Vec2 c(x, rng.uniformReal(extent, h - extent));
            switch (k % 3)
            {
                case 0:
                    list.push_back(Obstacle::circle(c, rng.uniformReal(8.0, 22.0)));
                    break;
                case 1:
                {
                    const double width = rng.uniformReal(10.0, 35.0);
                    const Vec2 size(width, rng.uniformReal(10.0, 35.0));
                    list.push_back(Obstacle::rectangle(c, size, rng.uniformReal(-kPi, kPi)));
                    break;
                }
                default:
                    list.push_back(smallPolygon(rng, c, rng.uniformReal(10.0, 22.0)));
                    break;
            }
        }
        std::vector<PairSpec> specs;
        for (std::size_t k = 0; k < pairs; ++k)
        {
            const double y = h * static_cast<double>(k + 1) / static_cast<double>(pairs + 1);
            const double goalY = h * static_cast<double>(pairs - k) / static_cast<double>(pairs + 1);
            specs.emplace_back("pair" + std::to_string(k + 1), PairPlacement{Vec2(40.0, y), Vec2(60.0, y)},
                               PairPlacement{Vec2(w - 60.0, goalY), Vec2(w - 40.0, goalY)});
        }
        const std::string name = "scale-" + std::to_string(obstacles) + "-" + std::to_string(pairs);
        return {name + ".yaml",
                name + ": bench_scale's world (seed " + std::to_string(seed) + "): the paper's 550 x 400 px world " +
                    "scaled by sqrt(obstacles / 10) in both directions, " + std::to_string(obstacles) +
                    " circles, rotated rectangles and small star-shaped polygons, none within 100 px of the left " +
                    "and right edges, where the " + std::to_string(pairs) +
                    " pairs start (left) and end (right) in reversed order, so that their paths cross.",
                Scenario(name, bounds, RobotSpec(5.0, 20.0), StickSpec(20.0, 10.0, 0.5), 2.0, std::move(list),
                         std::move(specs)),
                true};
    }
}  // namespace twinmcs::detail
