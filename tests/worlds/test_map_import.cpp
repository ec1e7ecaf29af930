// SPDX-License-Identifier: BSD-3-Clause
// coverBlockedCells and importMap: the rectangles cover every blocked cell and no other, on random grids; the
// poses are turned into px; a pose on a blocked cell or outside the map is refused with one message.
#define BOOST_TEST_MODULE test_worlds_map_import
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/InputError.h>
#include <twinmcs/io/OccupancyMapLoader.h>
#include <twinmcs/worlds/MapImport.h>

#include <cmath>
#include <random>

using namespace twinmcs;

namespace
{
    OccupancyMap randomMap(std::mt19937 &random, std::size_t width, std::size_t height, double density)
    {
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<MapCell> cells(width * height);
        for (MapCell &c : cells)
        {
            const double u = unit(random);
            c = u < density ? MapCell::Occupied : u < density * 1.3 ? MapCell::Unknown : MapCell::Free;
        }
        return OccupancyMap(width, height, 0.05, Vec2(0.0, 0.0), 0.0, std::move(cells));
    }

    /** How many rectangles cover each cell. */
    std::vector<int> coverCount(const OccupancyMap &map, const std::vector<CellRectangle> &rects)
    {
        std::vector<int> covered(map.width() * map.height(), 0);
        for (const CellRectangle &r : rects)
        {
            BOOST_TEST_REQUIRE(r.columns > 0u);
            BOOST_TEST_REQUIRE(r.rows > 0u);
            BOOST_TEST_REQUIRE(r.column + r.columns <= map.width());
            BOOST_TEST_REQUIRE(r.row + r.rows <= map.height());
            for (std::size_t y = r.row; y < r.row + r.rows; ++y)
                for (std::size_t x = r.column; x < r.column + r.columns; ++x)
                    ++covered[y * map.width() + x];
        }
        return covered;
    }

    MapImportOptions smallPairs(std::vector<MapPairPoses> pairs)
    {
        MapImportOptions options;
        options.name = "tiny";
        options.pairs = std::move(pairs);
        options.robotRadius = 0.2;
        options.stickLength = 0.6;
        options.stickWidth = 0.2;
        options.maxSpeed = 1.0;
        return options;
    }

    std::string importMessage(const OccupancyMap &map, const MapImportOptions &options)
    {
        try
        {
            importMap(map, options, "tiny.yaml");
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "(imported)";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(rectangles_cover_every_blocked_cell_once_and_no_free_cell)
{
    std::mt19937 random(17);
    for (int trial = 0; trial < 60; ++trial)
    {
        const std::size_t width = 1 + trial % 23, height = 1 + (trial * 7) % 19;
        const double density = 0.05 + 0.15 * (trial % 6);
        const OccupancyMap map = randomMap(random, width, height, density);
        for (const bool unknownOccupied : {true, false})
        {
            const std::vector<CellRectangle> rects = coverBlockedCells(map, unknownOccupied);
            const std::vector<int> covered = coverCount(map, rects);
            std::size_t runs = 0;
            for (std::size_t k = 0; k < covered.size(); ++k)
            {
                const MapCell c = map.cells()[k];
                const bool blocked = c == MapCell::Occupied || (unknownOccupied && c == MapCell::Unknown);
                BOOST_TEST(covered[k] == (blocked ? 1 : 0), "trial " << trial << " cell " << k);
                if (blocked && (k % width == 0 || !(map.cells()[k - 1] == MapCell::Occupied ||
                                                    (unknownOccupied && map.cells()[k - 1] == MapCell::Unknown))))
                    ++runs;
            }
            // Merging never makes more rectangles than there are runs of blocked cells in the rows.
            BOOST_TEST(rects.size() <= runs);
        }
    }
}

BOOST_AUTO_TEST_CASE(a_wall_is_one_rectangle)
{
    std::vector<MapCell> cells(40 * 30, MapCell::Free);
    for (std::size_t r = 5; r < 25; ++r)
        for (std::size_t c = 10; c < 13; ++c)
            cells[r * 40 + c] = MapCell::Occupied;
    const OccupancyMap map(40, 30, 0.1, Vec2(0.0, 0.0), 0.0, cells);
    const std::vector<CellRectangle> rects = coverBlockedCells(map, true);
    BOOST_REQUIRE(rects.size() == 1u);
    BOOST_TEST(rects[0].column == 10u);
    BOOST_TEST(rects[0].row == 5u);
    BOOST_TEST(rects[0].columns == 3u);
    BOOST_TEST(rects[0].rows == 20u);
}

BOOST_AUTO_TEST_CASE(poses_in_metres_become_px_of_the_grid)
{
    const OccupancyMap map = loadOccupancyMap("tests/data/maps/tiny.yaml");
    // Stick centre (0.5, -1.5) m with the origin at (-1, -2) m and 0.5 m cells: grid (3, 1); heading 0. The
    // goal (3.5, -1.25) m is grid (9, 1.5), heading pi/2.
    const Scenario s = importMap(
        map, smallPairs({{Vec2(0.5, -1.5), 0.0, Vec2(3.5, -1.25), std::acos(-1.0) / 2.0}}), "tiny.yaml");
    BOOST_TEST(s.bounds().width() == 12.0);
    BOOST_TEST(s.bounds().height() == 8.0);
    BOOST_TEST(s.robot().radius() == 0.4);
    BOOST_TEST(s.stick().length() == 1.2, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(s.robot().maxSpeed() == 2.0);
    const PairSpec &pair = s.pairs().at(0);
    BOOST_TEST(pair.start().i.x() == 3.0 - 0.6, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(pair.start().j.x() == 3.0 + 0.6, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(pair.start().i.y() == 1.0);
    BOOST_TEST(pair.goal().i.x() == 9.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(pair.goal().j.y() == 1.5 + 0.6, boost::test_tools::tolerance(1e-12));
    // The obstacles are the cover of the blocked cells, unknown ones included by default.
    std::size_t area = 0;
    for (const Obstacle &o : s.obstacles())
    {
        BOOST_TEST((o.shape() == Obstacle::Shape::Rectangle));
        BOOST_TEST(o.angle() == 0.0);
        area += static_cast<std::size_t>(o.size().x() * o.size().y());
    }
    BOOST_TEST(area == 16u);
    MapImportOptions freeUnknown = smallPairs({{Vec2(0.5, -1.5), 0.0, Vec2(3.5, -1.25), 0.0}});
    freeUnknown.unknownOccupied = false;
    std::size_t freeArea = 0;
    const Scenario freed = importMap(map, freeUnknown, "tiny.yaml");
    for (const Obstacle &o : freed.obstacles())
        freeArea += static_cast<std::size_t>(o.size().x() * o.size().y());
    BOOST_TEST(freeArea == 15u);
}

BOOST_AUTO_TEST_CASE(a_pose_on_a_blocked_cell_or_outside_the_map_is_refused)
{
    const OccupancyMap map = loadOccupancyMap("tests/data/maps/tiny.yaml");
    // (0, 1) m is grid (2, 6): the stick lies on the edge between rows 5 and 6, whose cells 1 and 2 are occupied.
    BOOST_TEST(importMessage(map, smallPairs({{Vec2(0.5, -1.5), 0.0, Vec2(3.5, -1.25), 0.0},
                                              {Vec2(0.0, 1.0), 0.0, Vec2(3.5, -1.25), 0.0}})) ==
               "tiny.yaml: --pair 2: start: the pair at (0, 1) m overlaps occupied cell (column 1, row 5 from the "
               "bottom left)");
    // The unknown cell at column 5, row 5.
    BOOST_TEST(importMessage(map, smallPairs({{Vec2(0.5, -1.5), 0.0, Vec2(1.75, 0.75), 0.0}})) ==
               "tiny.yaml: --pair 1: goal: the pair at (1.75, 0.75) m overlaps unknown cell (column 5, row 5 from "
               "the bottom left)");
    BOOST_TEST(importMessage(map, smallPairs({{Vec2(-0.9, 1.0), 0.0, Vec2(3.5, -1.25), 0.0}})) ==
               "tiny.yaml: --pair 1: start: the pair at (-0.9, 1) m does not fit inside the map");
    MapImportOptions noPairs = smallPairs({});
    BOOST_TEST(importMessage(map, noPairs) == "tiny.yaml: --pair: give at least one pair (--pair SX,SY,SH,GX,GY,GH)");
    MapImportOptions badLength = smallPairs({{Vec2(0.5, -1.5), 0.0, Vec2(3.5, -1.25), 0.0}});
    badLength.stickLength = -1.0;
    BOOST_TEST(importMessage(map, badLength) == "tiny.yaml: --stick-length: must be a positive length in metres, got -1");
}
