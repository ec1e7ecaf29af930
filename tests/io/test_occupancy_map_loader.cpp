// SPDX-License-Identifier: BSD-3-Clause
// loadOccupancyMap: the map_server keys and modes on small fixture maps (tests/data/maps/), and one clear
// message for each kind of bad map.
#define BOOST_TEST_MODULE test_io_occupancy_map_loader
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/InputError.h>
#include <twinmcs/io/OccupancyMapLoader.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace twinmcs;

namespace
{
    const std::string kMaps = "tests/data/maps/";
    // tests/data/maps/tiny.pgm, top row first: '.' free (254), '#' occupied (0), '?' unknown (205).
    const std::vector<std::string> kTiny{"............", ".##.....##..", ".##..?..##..", "......##....",
                                         "......##....", "..###.......", "............", "............"};

    /** What the fixture's character at image row `r` (from the top), column `c` is. */
    char drawn(std::size_t c, std::size_t r)
    {
        return kTiny[r][c];
    }

    std::size_t count(const OccupancyMap &map, MapCell kind)
    {
        return static_cast<std::size_t>(std::count(map.cells().begin(), map.cells().end(), kind));
    }

    std::string messageOf(const std::string &yaml)
    {
        try
        {
            loadOccupancyMap(yaml);
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "(loaded)";
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_trinary_pgm_map_reads_with_the_bottom_row_first)
{
    const OccupancyMap map = loadOccupancyMap(kMaps + "tiny.yaml");
    BOOST_TEST(map.width() == 12u);
    BOOST_TEST(map.height() == 8u);
    BOOST_TEST(map.resolution() == 0.5);
    BOOST_TEST(map.origin().x() == -1.0);
    BOOST_TEST(map.origin().y() == -2.0);
    BOOST_TEST(map.originYaw() == 0.0);
    for (std::size_t r = 0; r < 8; ++r)
        for (std::size_t c = 0; c < 12; ++c)
        {
            const char ch = drawn(c, 7 - r);
            const MapCell expected = ch == '#' ? MapCell::Occupied : ch == '?' ? MapCell::Unknown : MapCell::Free;
            BOOST_TEST((map.cell(c, r) == expected), "cell " << c << ", " << r);
        }
    // The grid position of the map frame's point (0, 0): 1 m and 2 m from the origin, at 0.5 m a cell.
    BOOST_TEST(map.toGrid(Vec2(0.0, 0.0)).x() == 2.0);
    BOOST_TEST(map.toGrid(Vec2(0.0, 0.0)).y() == 4.0);
}

BOOST_AUTO_TEST_CASE(png_and_plain_pgm_give_the_same_cells)
{
    const OccupancyMap pgm = loadOccupancyMap(kMaps + "tiny.yaml");
    for (const char *other : {"tiny-png.yaml", "tiny-plain.yaml"})
    {
        const OccupancyMap map = loadOccupancyMap(kMaps + other);
        BOOST_TEST(map.width() == pgm.width());
        BOOST_TEST(map.height() == pgm.height());
        BOOST_TEST((map.cells() == pgm.cells()), other);
    }
}

BOOST_AUTO_TEST_CASE(negate_and_raw_mode_follow_map_server)
{
    const OccupancyMap plain = loadOccupancyMap(kMaps + "tiny.yaml");
    const OccupancyMap negated = loadOccupancyMap(kMaps + "tiny-negate.yaml");
    const OccupancyMap raw = loadOccupancyMap(kMaps + "tiny-raw.yaml");
    for (std::size_t k = 0; k < plain.cells().size(); ++k)
    {
        // negate: v -> 255 - v, so 254 (free) reads as p = 254 / 255 (occupied), 0 as p = 0 (free), and 205
        // (unknown) as p = 205 / 255 = 0.80 > 0.65 (occupied).
        const MapCell was = plain.cells()[k];
        BOOST_TEST((negated.cells()[k] == (was == MapCell::Occupied ? MapCell::Free : MapCell::Occupied)));
        // raw: the value is an occupancy in percent: 0 free, 254 and 205 above 100 (unknown).
        BOOST_TEST((raw.cells()[k] == (was == MapCell::Occupied ? MapCell::Free : MapCell::Unknown)));
    }
    std::size_t hashes = 0;
    for (const std::string &row : kTiny)
        hashes += static_cast<std::size_t>(std::count(row.begin(), row.end(), '#'));
    BOOST_TEST(count(plain, MapCell::Occupied) == hashes);
    BOOST_TEST(count(plain, MapCell::Unknown) == 1u);
}

BOOST_AUTO_TEST_CASE(a_rotated_origin_is_undone)
{
    // Origin (3, 1) m, yaw pi/2: the grid's x axis points along the map frame's y axis.
    const OccupancyMap map = loadOccupancyMap(kMaps + "tiny-rotated.yaml");
    BOOST_TEST(map.toGrid(Vec2(3.0, 2.0)).x() == 2.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(map.toGrid(Vec2(3.0, 2.0)).y() == 0.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(map.toGrid(Vec2(2.0, 1.0)).y() == 2.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(bad_maps_get_one_message_naming_file_key_and_reason)
{
    const std::string bad = kMaps + "bad/";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"missing-image.yaml", bad + "missing-image.yaml: image: '" + bad + "nothing.pgm' does not exist or is not a file"},
        {"unreadable-image.yaml", bad + "garbage.pgm: is not an 8-bit PGM (P5, P2) or PNG image"},
        {"deep-image.yaml", bad + "deep.pgm: PGM maxval must be 1 to 255 (8-bit), got 65535"},
        {"short-image.yaml", bad + "short.pgm: broken PGM: 16 pixels expected, 5 bytes found"},
        {"occupied-thresh.yaml", bad + "occupied-thresh.yaml: occupied_thresh: must be in [0, 1], got 1.5"},
        {"free-above-occupied.yaml",
         bad + "free-above-occupied.yaml: free_thresh: must be below occupied_thresh (0.65), got 0.7"},
        {"mode.yaml", bad + "mode.yaml: mode: must be trinary, scale or raw, got 'fancy'"},
        {"resolution.yaml", bad + "resolution.yaml: resolution: must be positive, got -0.5"},
        {"origin.yaml", bad + "origin.yaml: origin: must be [x, y, yaw] (metres, metres, radians)"},
        {"unknown-key.yaml", bad + "unknown-key.yaml: colour: is not a map_server key (image, resolution, origin, "
                                   "negate, occupied_thresh, free_thresh, mode)"},
        {"no-image.yaml", bad + "no-image.yaml: image: is required"},
        {"absent.yaml", bad + "absent.yaml: cannot be read"}};
    for (const auto &[file, message] : cases)
        BOOST_TEST(messageOf(bad + file) == message);
}
