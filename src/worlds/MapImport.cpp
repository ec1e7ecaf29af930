// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/worlds/MapImport.h>

#include <twinmcs/io/InputError.h>

#include "WorldSupport.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        // The paper's robots and sticks, px (WorldSupport.h).
        using detail::kGoalTolerance;
        using detail::kMaxSpeed;
        using detail::kRobotRadius;
        using detail::kStickLength;
        using detail::kStickTolerance;
        using detail::kStickWidth;

        bool blocked(MapCell c, bool unknownOccupied)
        {
            return c == MapCell::Occupied || (unknownOccupied && c == MapCell::Unknown);
        }

        std::string text(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }

        double pointBoxDistance(const Vec2 &p, double x0, double y0, double x1, double y1)
        {
            const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
            const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
            return std::hypot(dx, dy);
        }

        double pointSegmentDistance(const Vec2 &p, const Vec2 &a, const Vec2 &b)
        {
            const Vec2 e = b - a;
            const double length2 = e.squaredNorm();
            const double t = length2 > 0.0 ? std::clamp((p - a).dot(e) / length2, 0.0, 1.0) : 0.0;
            return (p - (a + t * e)).norm();
        }

        /** Whether the segment [a, b] meets the box (Liang-Barsky clipping). */
        bool segmentMeetsBox(const Vec2 &a, const Vec2 &b, double x0, double y0, double x1, double y1)
        {
            double t0 = 0.0, t1 = 1.0;
            const Vec2 d = b - a;
            const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
            const double q[4] = {a.x() - x0, x1 - a.x(), a.y() - y0, y1 - a.y()};
            for (int k = 0; k < 4; ++k)
            {
                if (p[k] == 0.0)
                {
                    if (q[k] < 0.0)
                        return false;
                    continue;
                }
                const double t = q[k] / p[k];
                if (p[k] < 0.0)
                    t0 = std::max(t0, t);
                else
                    t1 = std::min(t1, t);
                if (t0 > t1)
                    return false;
            }
            return true;
        }

        /** The distance between the segment [a, b] and the box. */
        double segmentBoxDistance(const Vec2 &a, const Vec2 &b, double x0, double y0, double x1, double y1)
        {
            if (segmentMeetsBox(a, b, x0, y0, x1, y1))
                return 0.0;
            double d = std::min(pointBoxDistance(a, x0, y0, x1, y1), pointBoxDistance(b, x0, y0, x1, y1));
            for (const Vec2 &corner : {Vec2(x0, y0), Vec2(x1, y0), Vec2(x0, y1), Vec2(x1, y1)})
                d = std::min(d, pointSegmentDistance(corner, a, b));
            return d;
        }

        double lengthPx(const std::optional<double> &metres, double fallbackPx, double resolution,
                        const std::string &option, const std::string &mapName)
        {
            if (!metres)
                return fallbackPx;
            if (!std::isfinite(*metres) || *metres <= 0.0)
                throw InputError(mapName, "--" + option, "must be a positive length in metres, got " + text(*metres));
            return *metres / resolution;
        }

        /**
         * Checks that the pair at `p` (robot discs of `radius`, the stick `halfWidth` either side of the segment
         * between them, px) lies inside the map and touches no blocked cell.
         */
        void checkFootprint(const OccupancyMap &map, bool unknownOccupied, const PairPlacement &p, double radius,
                            double halfWidth, const std::string &mapName, const std::string &key,
                            const Vec2 &metres)
        {
            const std::string where = "(" + text(metres.x()) + ", " + text(metres.y()) + ") m";
            const double reach = std::max(radius, halfWidth);
            const double w = static_cast<double>(map.width()), h = static_cast<double>(map.height());
            for (const Vec2 &robot : {p.i, p.j})
                if (robot.x() - reach < 0.0 || robot.y() - reach < 0.0 || robot.x() + reach > w ||
                    robot.y() + reach > h)
                    throw InputError(mapName, key, "the pair at " + where + " does not fit inside the map");
            const auto lo = [](double v) { return static_cast<std::size_t>(std::max(0.0, std::floor(v))); };
            const std::size_t c0 = lo(std::min(p.i.x(), p.j.x()) - reach), r0 = lo(std::min(p.i.y(), p.j.y()) - reach);
            const std::size_t c1 = std::min(map.width() - 1, lo(std::max(p.i.x(), p.j.x()) + reach));
            const std::size_t r1 = std::min(map.height() - 1, lo(std::max(p.i.y(), p.j.y()) + reach));
            for (std::size_t r = r0; r <= r1; ++r)
                for (std::size_t c = c0; c <= c1; ++c)
                {
                    if (!blocked(map.cell(c, r), unknownOccupied))
                        continue;
                    const double x0 = static_cast<double>(c), y0 = static_cast<double>(r);
                    // Touching is a collision: a distance equal to the reach counts.
                    if (segmentBoxDistance(p.i, p.j, x0, y0, x0 + 1.0, y0 + 1.0) <= reach)
                        throw InputError(mapName, key,
                                         "the pair at " + where + " overlaps " +
                                             (map.cell(c, r) == MapCell::Occupied ? "occupied" : "unknown") +
                                             " cell (column " + std::to_string(c) + ", row " + std::to_string(r) +
                                             " from the bottom left)");
                }
        }
    }  // namespace

    std::vector<CellRectangle> coverBlockedCells(const OccupancyMap &map, bool unknownOccupied)
    {
        std::vector<CellRectangle> done;
        // The rectangles that reach the row below the current one, ordered by column.
        std::vector<CellRectangle> open, next;
        for (std::size_t row = 0; row < map.height(); ++row)
        {
            next.clear();
            std::size_t k = 0;
            for (std::size_t column = 0; column < map.width();)
            {
                if (!blocked(map.cell(column, row), unknownOccupied))
                {
                    ++column;
                    continue;
                }
                std::size_t end = column + 1;
                while (end < map.width() && blocked(map.cell(end, row), unknownOccupied))
                    ++end;
                while (k < open.size() && open[k].column < column)
                    done.push_back(open[k++]);
                if (k < open.size() && open[k].column == column && open[k].columns == end - column)
                {
                    CellRectangle grown = open[k++];
                    ++grown.rows;
                    next.push_back(grown);
                }
                else
                    next.push_back({column, row, end - column, 1});
                column = end;
            }
            while (k < open.size())
                done.push_back(open[k++]);
            std::swap(open, next);
        }
        done.insert(done.end(), open.begin(), open.end());
        return done;
    }

    Scenario importMap(const OccupancyMap &map, const MapImportOptions &options, const std::string &mapName)
    {
        const double res = map.resolution();
        const double radius = lengthPx(options.robotRadius, kRobotRadius, res, "robot-radius", mapName);
        const double length = lengthPx(options.stickLength, kStickLength, res, "stick-length", mapName);
        const double width = lengthPx(options.stickWidth, kStickWidth, res, "stick-width", mapName);
        const double speed = lengthPx(options.maxSpeed, kMaxSpeed, res, "max-speed", mapName);
        if (options.pairs.empty())
            throw InputError(mapName, "--pair", "give at least one pair (--pair SX,SY,SH,GX,GY,GH)");

        std::vector<PairSpec> pairs;
        for (std::size_t k = 0; k < options.pairs.size(); ++k)
        {
            const MapPairPoses &poses = options.pairs[k];
            const auto placement = [&](const Vec2 &centre, double heading, const char *which) {
                const Vec2 c = map.toGrid(centre);
                const double angle = heading - map.originYaw();
                const Vec2 half = length / 2.0 * Vec2(std::cos(angle), std::sin(angle));
                const PairPlacement p{c - half, c + half};
                checkFootprint(map, options.unknownOccupied, p, radius, width / 2.0, mapName,
                               "--pair " + std::to_string(k + 1) + ": " + which, centre);
                return p;
            };
            const PairPlacement start = placement(poses.start, poses.startHeading, "start");
            const PairPlacement goal = placement(poses.goal, poses.goalHeading, "goal");
            pairs.emplace_back("pair" + std::to_string(k + 1), start, goal);
        }

        std::vector<Obstacle> obstacles;
        for (const CellRectangle &r : coverBlockedCells(map, options.unknownOccupied))
        {
            const double w = static_cast<double>(r.columns), h = static_cast<double>(r.rows);
            obstacles.push_back(Obstacle::rectangle(
                Vec2(static_cast<double>(r.column) + w / 2.0, static_cast<double>(r.row) + h / 2.0), Vec2(w, h), 0.0));
        }
        return Scenario(options.name,
                        WorldBounds(0.0, 0.0, static_cast<double>(map.width()), static_cast<double>(map.height())),
                        RobotSpec(radius, speed), StickSpec(length, width, kStickTolerance), kGoalTolerance,
                        std::move(obstacles), std::move(pairs));
    }
}  // namespace twinmcs
