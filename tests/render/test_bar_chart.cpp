// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_render_bar_chart
#include <boost/test/unit_test.hpp>

#include <twinmcs/render/BarChart.h>

#include <ompl/util/Exception.h>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

using namespace twinmcs;

namespace
{
    const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

    struct SurfaceDeleter
    {
        void operator()(cairo_surface_t *s) const { cairo_surface_destroy(s); }
    };

    // Reads PNG bytes back with cairo; returns (width, height).
    std::pair<int, int> pngSize(const std::string &bytes)
    {
        struct Reader
        {
            const std::string *bytes;
            std::size_t at;
        } reader{&bytes, 0};
        std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_image_surface_create_from_png_stream(
            [](void *closure, unsigned char *data, unsigned int length) {
                auto *r = static_cast<Reader *>(closure);
                if (r->at + length > r->bytes->size())
                    return CAIRO_STATUS_READ_ERROR;
                std::copy(r->bytes->begin() + static_cast<long>(r->at),
                          r->bytes->begin() + static_cast<long>(r->at + length), data);
                r->at += length;
                return CAIRO_STATUS_SUCCESS;
            },
            &reader));
        BOOST_REQUIRE(cairo_surface_status(surface.get()) == CAIRO_STATUS_SUCCESS);
        return {cairo_image_surface_get_width(surface.get()), cairo_image_surface_get_height(surface.get())};
    }

    BarChart chartOf(std::vector<std::vector<std::vector<double>>> samples, std::size_t series)
    {
        BarChart chart;
        chart.title = "t";
        chart.xLabel = "x";
        chart.yLabel = "y";
        for (std::size_t g = 0; g < samples.size(); ++g)
            chart.groups.push_back(std::to_string(g));
        for (std::size_t s = 0; s < series; ++s)
            chart.series.push_back("series " + std::to_string(s));
        chart.samples = std::move(samples);
        return chart;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(quartiles_interpolate_between_order_statistics)
{
    const BarStatistics s = BarStatistics::of({4, 1, 3, 2});
    BOOST_TEST(s.count == 4u);
    BOOST_TEST(s.median == 2.5);
    BOOST_TEST(s.lowerQuartile == 1.75);
    BOOST_TEST(s.upperQuartile == 3.25);
    const BarStatistics one = BarStatistics::of({7});
    BOOST_TEST(one.median == 7.0);
    BOOST_TEST(one.lowerQuartile == 7.0);
    BOOST_TEST(one.upperQuartile == 7.0);
    BOOST_TEST(BarStatistics::of({}).count == 0u);
    BOOST_CHECK_THROW(BarStatistics::of({1.0, std::numeric_limits<double>::quiet_NaN()}), ompl::Exception);
}

BOOST_AUTO_TEST_CASE(drawn_values_stay_within_the_sample_range)
{
    std::mt19937 random(17);
    std::exponential_distribution<double> skewed(0.1);
    for (int trial = 0; trial < 200; ++trial)
    {
        std::vector<double> values(1 + trial % 9);
        for (double &v : values)
            v = std::round(skewed(random));
        const BarStatistics s = BarStatistics::of(values);
        const auto [lowest, highest] = std::minmax_element(values.begin(), values.end());
        BOOST_TEST(*lowest <= s.lowerQuartile);
        BOOST_TEST(s.lowerQuartile <= s.median);
        BOOST_TEST(s.median <= s.upperQuartile);
        BOOST_TEST(s.upperQuartile <= *highest);
        // Half the values are at or below the median and half at or above it.
        const auto below = std::count_if(values.begin(), values.end(), [&](double v) { return v <= s.median; });
        const auto above = std::count_if(values.begin(), values.end(), [&](double v) { return v >= s.median; });
        BOOST_TEST(2 * below >= static_cast<long>(values.size()));
        BOOST_TEST(2 * above >= static_cast<long>(values.size()));
    }
}

BOOST_AUTO_TEST_CASE(a_count_axis_starts_at_zero_even_with_a_wide_spread)
{
    // Counts with a large spread: mean - sd would be far below zero ({0, 0, 0, 100}: mean 25, sd 50).
    const BarChart counts = chartOf({{{0, 0, 0, 100}, {}}, {{3}, {}}}, 2);
    const BarChartAxis axis = barChartAxis(counts);
    BOOST_TEST(axis.low == 0.0);
    BOOST_TEST(axis.high >= BarStatistics::of({0, 0, 0, 100}).upperQuartile);
    BOOST_TEST(axis.high >= 3.0);

    const BarChart negative = chartOf({{{-5, -4}, {2}}}, 2);
    BOOST_TEST(barChartAxis(negative).low <= BarStatistics::of({-5, -4}).lowerQuartile);
    BOOST_TEST(barChartAxis(negative).high >= 2.0);

    const BarChart missing = chartOf({{{}, {}}}, 2);
    BOOST_TEST(barChartAxis(missing).low == 0.0);
    BOOST_TEST(barChartAxis(missing).high > 0.0);
}

BOOST_AUTO_TEST_CASE(charts_are_png_images_of_the_requested_size)
{
    const BarChart chart = chartOf({{{1, 2}, {-3}, {}}, {{5, 6, 7}, {2}, {0.5, 0.7}}}, 3);
    const std::string png = drawBarChartPng(chart, 640, 400);
    BOOST_TEST(png.substr(0, 8) == kPngSignature);
    const auto [width, height] = pngSize(png);
    BOOST_TEST(width == 640);
    BOOST_TEST(height == 400);

    BarChart ragged = chart;
    ragged.samples[1].pop_back();
    BOOST_CHECK_THROW(drawBarChartPng(ragged), ompl::Exception);
    BarChart empty = chart;
    empty.groups.clear();
    empty.samples.clear();
    BOOST_CHECK_THROW(drawBarChartPng(empty), ompl::Exception);
    BOOST_CHECK_THROW(drawBarChartPng(chart, 10, 400), ompl::Exception);
    BarChart infinite = chart;
    infinite.samples[0][0][0] = std::numeric_limits<double>::infinity();
    BOOST_CHECK_THROW(drawBarChartPng(infinite), ompl::Exception);
}
