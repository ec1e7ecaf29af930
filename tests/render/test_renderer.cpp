// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_render_renderer
#include <boost/test/unit_test.hpp>

#include <twinmcs/model/ModelError.h>
#include <twinmcs/render/Renderer.h>

#include <ompl/util/Exception.h>

#include <cairo.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <unistd.h>

using namespace twinmcs;
namespace fs = std::filesystem;

namespace
{
    /** A fresh, empty directory that is removed with everything in it at the end of the test. */
    class TempDir
    {
    public:
        TempDir()
        {
            static int counter = 0;
            path_ = fs::temp_directory_path() /
                    ("twinmcs-render-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
            fs::remove_all(path_);
            fs::create_directories(path_);
        }
        ~TempDir()
        {
            std::error_code ignored;
            fs::remove_all(path_, ignored);
        }
        std::string file(const std::string &name) const
        {
            return (path_ / name).string();
        }
        bool empty() const
        {
            return fs::is_empty(path_);
        }

    private:
        fs::path path_;
    };

    // A 300 x 200 px world, its upper half empty: a static rectangle low on the right, one pair going from the
    // bottom left to the right, and a circle moving right at 10 px/s from (150, 80).
    Scenario testScenario()
    {
        std::vector<Obstacle> obstacles;
        obstacles.push_back(Obstacle::rectangle(Vec2(200.0, 30.0), Vec2(30.0, 20.0), 0.0));
        obstacles.push_back(Obstacle::circle(Vec2(150.0, 80.0), 8.0, ObstacleMotion::linear(Vec2(10.0, 0.0))));
        std::vector<PairSpec> pairs;
        pairs.emplace_back("pair1", PairPlacement{Vec2(30.0, 20.0), Vec2(50.0, 20.0)},
                           PairPlacement{Vec2(250.0, 80.0), Vec2(270.0, 80.0)});
        return Scenario("render-test", WorldBounds(0.0, 0.0, 300.0, 200.0), RobotSpec(5.0), StickSpec(20.0, 10.0),
                        2.0, std::move(obstacles), std::move(pairs));
    }

    // pair1 from its start to (120, 60) while turning a quarter turn, then on to its goal.
    Plan testPlan()
    {
        Plan plan;
        plan.scenario = "render-test";
        plan.planner = "twin-mcs";
        plan.status = PlanStatus::Exact;
        plan.pairs.push_back({"pair1",
                              {{0.0, 30.0, 20.0, 50.0, 20.0},
                               {5.0, 120.0, 50.0, 120.0, 70.0},
                               {12.0, 250.0, 80.0, 270.0, 80.0}}});
        plan.metrics["pair1"] = {{"path_length", 250.0}, {"steps", 2}, {"turns", 1}};
        return plan;
    }

    struct SurfaceDeleter
    {
        void operator()(cairo_surface_t *surface) const
        {
            cairo_surface_destroy(surface);
        }
    };

    /** A PNG file read back with cairo. */
    class Image
    {
    public:
        explicit Image(const std::string &path) : surface_(cairo_image_surface_create_from_png(path.c_str()))
        {
            BOOST_REQUIRE_EQUAL(cairo_surface_status(surface_.get()), CAIRO_STATUS_SUCCESS);
            cairo_surface_flush(surface_.get());
        }
        int width() const
        {
            return cairo_image_surface_get_width(surface_.get());
        }
        int height() const
        {
            return cairo_image_surface_get_height(surface_.get());
        }
        /** The red, green and blue values (0-255) of the pixel in column x, row y (row 0 at the top). */
        std::array<int, 3> rgb(int x, int y) const
        {
            BOOST_REQUIRE(x >= 0 && x < width() && y >= 0 && y < height());
            const unsigned char *row =
                cairo_image_surface_get_data(surface_.get()) + y * cairo_image_surface_get_stride(surface_.get());
            std::uint32_t pixel;
            std::memcpy(&pixel, row + 4 * x, sizeof pixel);
            return {int((pixel >> 16) & 0xff), int((pixel >> 8) & 0xff), int(pixel & 0xff)};
        }

    private:
        std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
    };

    // The pixel that holds world point (x, y) of testScenario() at `scale` (world y up, image rows down).
    std::array<int, 2> pixelOf(double x, double y, double scale)
    {
        return {int(std::floor(x * scale)), int(std::floor((200.0 - y) * scale))};
    }

    std::array<int, 3> rgbAt(const Image &image, double x, double y, double scale)
    {
        const auto [px, py] = pixelOf(x, y, scale);
        return image.rgb(px, py);
    }

    bool isBackground(const std::array<int, 3> &c)
    {
        return c[0] == 255 && c[1] == 255 && c[2] == 255;
    }

    // Obstacles are filled with one opaque dark grey.
    bool isObstacleGrey(const std::array<int, 3> &c)
    {
        return std::abs(c[0] - c[1]) <= 2 && std::abs(c[1] - c[2]) <= 2 && c[0] > 40 && c[0] < 120;
    }

    std::string readAll(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    bool mentions(const ompl::Exception &e, const std::string &text)
    {
        return std::string(e.what()).find(text) != std::string::npos;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(png_has_signature_size_and_flipped_placement)
{
    TempDir dir;
    const std::string path = dir.file("world.png");
    RenderOptions options;
    options.scale = 2.0;
    renderScenario(testScenario(), nullptr, path, options);

    const std::string bytes = readAll(path);
    BOOST_REQUIRE_GE(bytes.size(), 8u);
    BOOST_CHECK(bytes.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0);

    const Image image(path);
    BOOST_CHECK_EQUAL(image.width(), 600);
    BOOST_CHECK_EQUAL(image.height(), 400);
    // The rectangle's centre is dark grey; the point mirrored across the world's middle (where it would be
    // drawn without the y flip) is free.
    BOOST_CHECK(isObstacleGrey(rgbAt(image, 200.0, 30.0, 2.0)));
    BOOST_CHECK(isBackground(rgbAt(image, 200.0, 170.0, 2.0)));
    BOOST_CHECK(isBackground(rgbAt(image, 120.0, 40.0, 2.0)));
    // The moving circle is drawn where it is at t = 0.
    BOOST_CHECK(isObstacleGrey(rgbAt(image, 150.0, 80.0, 2.0)));
    // The start and goal markers are drawn in the pair's colour, not grey.
    const auto goal = rgbAt(image, 250.0, 80.0, 2.0);
    BOOST_CHECK(!isBackground(goal));
    BOOST_CHECK(goal[2] > goal[0]);
}

BOOST_AUTO_TEST_CASE(scale_sets_the_pixel_size)
{
    TempDir dir;
    RenderOptions options;
    options.scale = 1.0;
    renderScenario(testScenario(), nullptr, dir.file("one.png"), options);
    const Image image(dir.file("one.png"));
    BOOST_CHECK_EQUAL(image.width(), 300);
    BOOST_CHECK_EQUAL(image.height(), 200);
    BOOST_CHECK(isObstacleGrey(rgbAt(image, 200.0, 30.0, 1.0)));
}

BOOST_AUTO_TEST_CASE(png_ending_ignores_letter_case)
{
    TempDir dir;
    renderScenario(testScenario(), nullptr, dir.file("WORLD.PNG"));
    BOOST_CHECK_EQUAL(readAll(dir.file("WORLD.PNG")).compare(0, 4, "\x89PNG"), 0);
}

BOOST_AUTO_TEST_CASE(svg_output_is_svg_text)
{
    TempDir dir;
    const std::string path = dir.file("world.svg");
    const Plan plan = testPlan();
    renderScenario(testScenario(), &plan, path);
    const std::string text = readAll(path);
    BOOST_CHECK(text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0);
    BOOST_CHECK(text.find("</svg>") != std::string::npos);
    BOOST_CHECK(text.find("width=\"600") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_ending_throws_and_writes_nothing)
{
    TempDir dir;
    BOOST_CHECK_EXCEPTION(renderScenario(testScenario(), nullptr, dir.file("world.jpg")), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, ".jpg"); });
    BOOST_CHECK_EXCEPTION(renderScenario(testScenario(), nullptr, dir.file("world")), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "no ending"); });
    BOOST_CHECK(dir.empty());
}

BOOST_AUTO_TEST_CASE(unwritable_file_throws_and_leaves_nothing)
{
    TempDir dir;
    const std::string path = dir.file("missing/world.png");
    BOOST_CHECK_EXCEPTION(renderScenario(testScenario(), nullptr, path), ompl::Exception,
                          [&](const ompl::Exception &e) { return mentions(e, path); });
    BOOST_CHECK(dir.empty());
}

BOOST_AUTO_TEST_CASE(bad_options_throw)
{
    TempDir dir;
    RenderOptions options;
    options.scale = 0.0;
    BOOST_CHECK_EXCEPTION(renderScenario(testScenario(), nullptr, dir.file("a.png"), options), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "scale"); });
    options.scale = 1000.0;
    BOOST_CHECK_EXCEPTION(renderScenario(testScenario(), nullptr, dir.file("a.png"), options), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "300000 px"); });
    options.scale = 2.0;
    options.time = std::nan("");
    BOOST_CHECK_EXCEPTION(renderScenario(testScenario(), nullptr, dir.file("a.png"), options), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "time"); });
    BOOST_CHECK(dir.empty());
}

BOOST_AUTO_TEST_CASE(plan_path_is_drawn)
{
    TempDir dir;
    const Plan plan = testPlan();
    renderScenario(testScenario(), nullptr, dir.file("without.png"));
    renderScenario(testScenario(), &plan, dir.file("with.png"));
    const Image without(dir.file("without.png"));
    const Image with(dir.file("with.png"));
    // The stick centre goes from (40, 20) to (120, 60) on the first segment; its midpoint is (80, 40).
    BOOST_CHECK(isBackground(rgbAt(without, 80.0, 40.0, 2.0)));
    BOOST_CHECK(!isBackground(rgbAt(with, 80.0, 40.0, 2.0)));
    // And on the second segment, from (120, 60) to (260, 80): midpoint (190, 70).
    BOOST_CHECK(isBackground(rgbAt(without, 190.0, 70.0, 2.0)));
    BOOST_CHECK(!isBackground(rgbAt(with, 190.0, 70.0, 2.0)));
    // Free space away from the path stays background.
    BOOST_CHECK(isBackground(rgbAt(with, 200.0, 8.0, 2.0)));
}

BOOST_AUTO_TEST_CASE(time_option_moves_obstacles)
{
    TempDir dir;
    const Plan plan = testPlan();
    RenderOptions options;
    options.time = 5.0;
    renderScenario(testScenario(), &plan, dir.file("t5.png"), options);
    const Image image(dir.file("t5.png"));
    // The circle has moved 50 px to the right, and pair1 sits at its second waypoint (centre (120, 60)).
    BOOST_CHECK(isObstacleGrey(rgbAt(image, 200.0, 80.0, 2.0)));
    BOOST_CHECK(!isObstacleGrey(rgbAt(image, 150.0, 80.0, 2.0)));
    BOOST_CHECK(!isBackground(rgbAt(image, 120.0, 60.0, 2.0)));
    BOOST_CHECK(isObstacleGrey(rgbAt(image, 200.0, 30.0, 2.0)));
}

BOOST_AUTO_TEST_CASE(plan_with_unordered_times_throws_model_error)
{
    TempDir dir;
    Plan plan = testPlan();
    plan.pairs[0].waypoints[1][0] = 20.0;
    BOOST_CHECK_EXCEPTION(renderScenario(testScenario(), &plan, dir.file("bad.png")), ModelError,
                          [](const ModelError &e) { return e.field() == "pairs[0].waypoints"; });
    BOOST_CHECK(dir.empty());
}

BOOST_AUTO_TEST_CASE(plan_pair_not_in_scenario_is_still_drawn)
{
    TempDir dir;
    Plan plan = testPlan();
    plan.pairs[0].name = "stranger";
    renderScenario(testScenario(), &plan, dir.file("stranger.png"));
    const Image image(dir.file("stranger.png"));
    BOOST_CHECK(!isBackground(rgbAt(image, 80.0, 40.0, 2.0)));
}
