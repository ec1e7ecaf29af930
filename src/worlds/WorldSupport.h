// SPDX-License-Identifier: BSD-3-Clause
// What the world generators share (private to src/worlds): the paper's robots, exact random numbers, small
// geometry and the obstacles they are built from.
#pragma once

#include <twinmcs/worlds/GeneratedWorld.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs::detail
{
    // its robot centres: 30 px long, 10 px wide, inside a disc of radius 15 around the stick centre.
    inline constexpr double kRobotRadius = 5.0;
    inline constexpr double kMaxSpeed = RobotSpec::kDefaultMaxSpeed;
    inline constexpr double kStickLength = 20.0;
    inline constexpr double kStickWidth = 10.0;
    inline constexpr double kStickTolerance = StickSpec::kDefaultTolerance;
    inline constexpr double kGoalTolerance = 2.0;
    inline constexpr double kHalfStick = kStickLength / 2.0;
    inline constexpr double kReach = kHalfStick + kRobotRadius;
    /** Attempt budget of every rejection loop (a loop that runs out is a generator bug or impossible options). */
    inline constexpr int kMaxAttempts = 1000000;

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
    inline double tenth(double v)
    {
        return std::round(v * 10.0) / 10.0;
    }

    inline Vec2 tenth(const Vec2 &p)
    {
        return {tenth(p.x()), tenth(p.y())};
    }

    /** "12.3": v with one decimal, for the descriptions. */
    inline std::string oneDecimal(double v)
    {
        std::array<char, 64> buffer{};
        const auto result =
            std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::fixed, 1);
        return std::string(buffer.data(), result.ptr);
    }

    inline double distance(const Vec2 &a, const Vec2 &b)
    {
        const double dx = a.x() - b.x(), dy = a.y() - b.y();
        return std::sqrt(dx * dx + dy * dy);
    }

    /** Distance from p to the segment [a, b], px. */
    inline double segmentDistance(const Vec2 &p, const Vec2 &a, const Vec2 &b)
    {
        const double ex = b.x() - a.x(), ey = b.y() - a.y();
        const double length2 = ex * ex + ey * ey;
        double t = length2 > 0.0 ? ((p.x() - a.x()) * ex + (p.y() - a.y()) * ey) / length2 : 0.0;
        t = std::clamp(t, 0.0, 1.0);
        return distance(p, Vec2(a.x() + t * ex, a.y() + t * ey));
    }

    inline Vec2 stickCenter(const PairPlacement &p)
    {
        return {(p.i.x() + p.j.x()) / 2.0, (p.i.y() + p.j.y()) / 2.0};
    }

    /** An axis-aligned rectangle obstacle from its corners, px. */
    inline Obstacle box(double x0, double y0, double x1, double y1)
    {
        return Obstacle::rectangle(Vec2((x0 + x1) / 2.0, (y0 + y1) / 2.0), Vec2(x1 - x0, y1 - y0), 0.0);
    }

    /**
     * A U-shaped polygon that opens toward -x: outer box [x0, x1] x [y0, y1], arms `arm` px thick (in y),
     * the closed back `back` px thick (in x); its pocket is [x0, x1 - back] x [y0 + arm, y1 - arm].
     */
    inline Obstacle uShape(double x0, double y0, double x1, double y1, double arm, double back)
    {
        return Obstacle::polygon({Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1), Vec2(x0, y1 - arm),
                                  Vec2(x1 - back, y1 - arm), Vec2(x1 - back, y0 + arm), Vec2(x0, y0 + arm)});
    }

    /** A pair placement with the stick centred at c along the unit vector d (i behind, j ahead). */
    inline PairPlacement along(const Vec2 &c, const Vec2 &d)
    {
        return {Vec2(c.x() - kHalfStick * d.x(), c.y() - kHalfStick * d.y()),
                Vec2(c.x() + kHalfStick * d.x(), c.y() + kHalfStick * d.y())};
    }

    inline const Vec2 kEast(1.0, 0.0);
    inline const Vec2 kWest(-1.0, 0.0);

    inline WorldBounds paperBounds()
    {
        return {0.0, 0.0, 550.0, 400.0};
    }

    inline GeneratedWorld makeWorld(const std::string &name, std::string description, const WorldBounds &bounds,
                             std::vector<Obstacle> obstacles, std::vector<PairSpec> pairs, bool solvable = true)
    {
        return {name + ".yaml", name + ": " + std::move(description),
                Scenario(name, bounds, RobotSpec(kRobotRadius, kMaxSpeed),
                         StickSpec(kStickLength, kStickWidth, kStickTolerance), kGoalTolerance,
                         std::move(obstacles), std::move(pairs)),
                solvable};
    }
}  // namespace twinmcs::detail
