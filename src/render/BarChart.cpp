// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/render/BarChart.h>
#include <twinmcs/render/Palette.h>

#include <ompl/util/Exception.h>

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

namespace twinmcs
{
    namespace
    {
        const Rgb kText = kTextColour;
        const Rgb kMuted = kMutedTextColour;
        const Rgb kGrid{0.88, 0.88, 0.88};

        // Layout, pixels.
        constexpr double kTitleSize = 18.0;
        constexpr double kLabelSize = 14.0;
        constexpr double kTickSize = 12.0;
        constexpr double kMarginLeft = 80.0;
        constexpr double kMarginTop = 50.0;
        constexpr double kMarginBottom = 70.0;
        constexpr double kLegendGap = 20.0;
        constexpr double kLegendSwatch = 14.0;
        constexpr double kLegendLine = 22.0;
        constexpr double kGroupFill = 0.8;
        constexpr double kCapHalfWidth = 4.0;
        constexpr int kTargetTicks = 6;
        constexpr double kHalfTurn = 3.14159265358979323846;
        constexpr const char *kMissingLabel = "no value";

        struct CairoDeleter
        {
            void operator()(cairo_t *cr) const { cairo_destroy(cr); }
            void operator()(cairo_surface_t *surface) const { cairo_surface_destroy(surface); }
        };
        using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
        using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;

        cairo_status_t appendBytes(void *closure, const unsigned char *data, unsigned int length)
        {
            static_cast<std::string *>(closure)->append(reinterpret_cast<const char *>(data), length);
            return CAIRO_STATUS_SUCCESS;
        }

        void checkStatus(cairo_status_t status)
        {
            if (status != CAIRO_STATUS_SUCCESS)
                throw ompl::Exception("drawBarChartPng", std::string("cannot draw: ") + cairo_status_to_string(status));
        }

        void setColour(cairo_t *cr, const Rgb &c)
        {
            cairo_set_source_rgb(cr, c.r, c.g, c.b);
        }

        enum class Align
        {
            Left,
            Centre,
            Right
        };

        // Draws `text` with its baseline's anchor at (x, y).
        void text(cairo_t *cr, const std::string &s, double x, double y, double size, Align align, const Rgb &colour)
        {
            cairo_set_font_size(cr, size);
            cairo_text_extents_t extents;
            cairo_text_extents(cr, s.c_str(), &extents);
            const double dx = align == Align::Left ? 0.0 : align == Align::Centre ? -extents.x_advance / 2.0
                                                                                  : -extents.x_advance;
            setColour(cr, colour);
            cairo_move_to(cr, x + dx, y);
            cairo_show_text(cr, s.c_str());
        }

        double textWidth(cairo_t *cr, const std::string &s, double size)
        {
            cairo_set_font_size(cr, size);
            cairo_text_extents_t extents;
            cairo_text_extents(cr, s.c_str(), &extents);
            return extents.x_advance;
        }

        // A tick step of 1, 2 or 5 times a power of ten that gives about kTargetTicks ticks over `span`.
        double niceStep(double span)
        {
            const double raw = span / kTargetTicks;
            const double power = std::pow(10.0, std::floor(std::log10(raw)));
            for (const double m : {1.0, 2.0, 5.0})
                if (m * power >= raw)
                    return m * power;
            return 10.0 * power;
        }

        std::string tickLabel(double value, double step)
        {
            const int digits = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
            const std::string label = buffer;
            return label == "-0" ? "0" : label;
        }

        // The value at fraction p of the sorted sample, interpolated linearly (type 7).
        double quantile(const std::vector<double> &sorted, double p)
        {
            const double at = p * static_cast<double>(sorted.size() - 1);
            const std::size_t below = static_cast<std::size_t>(std::floor(at));
            const std::size_t above = std::min(below + 1, sorted.size() - 1);
            const double t = at - static_cast<double>(below);
            return sorted[below] + t * (sorted[above] - sorted[below]);
        }

        // Draws a small cross centred at (x, y) for a missing cell.
        void cross(cairo_t *cr, double x, double y, double half)
        {
            setColour(cr, kMuted);
            cairo_set_line_width(cr, 1.5);
            cairo_move_to(cr, x - half, y - half);
            cairo_line_to(cr, x + half, y + half);
            cairo_move_to(cr, x - half, y + half);
            cairo_line_to(cr, x + half, y - half);
            cairo_stroke(cr);
        }

        std::vector<std::vector<BarStatistics>> statisticsOf(const BarChart &chart)
        {
            if (chart.groups.empty() || chart.series.empty())
                throw ompl::Exception("drawBarChartPng", "a chart needs at least one group and one series");
            if (chart.samples.size() != chart.groups.size())
                throw ompl::Exception("drawBarChartPng", "samples has " + std::to_string(chart.samples.size()) +
                                                             " groups, expected " + std::to_string(chart.groups.size()));
            std::vector<std::vector<BarStatistics>> bars;
            for (const auto &group : chart.samples)
            {
                if (group.size() != chart.series.size())
                    throw ompl::Exception("drawBarChartPng", "a group has " + std::to_string(group.size()) +
                                                                 " samples, expected " +
                                                                 std::to_string(chart.series.size()));
                bars.emplace_back();
                for (const std::vector<double> &sample : group)
                    bars.back().push_back(BarStatistics::of(sample));
            }
            return bars;
        }

        BarChartAxis axisOf(const std::vector<std::vector<BarStatistics>> &bars)
        {
            double low = 0.0, high = 0.0;
            for (const auto &group : bars)
                for (const BarStatistics &s : group)
                    if (s.count > 0)
                    {
                        low = std::min(low, s.lowerQuartile);
                        high = std::max(high, s.upperQuartile);
                    }
            if (high - low <= 0.0)
                high = low + 1.0;
            BarChartAxis axis;
            axis.step = niceStep(high - low);
            axis.low = std::floor(low / axis.step + 1e-9) * axis.step;
            axis.high = std::ceil(high / axis.step - 1e-9) * axis.step;
            return axis;
        }
    }  // namespace

    BarStatistics BarStatistics::of(std::vector<double> values)
    {
        for (const double v : values)
            if (!std::isfinite(v))
                throw ompl::Exception("BarStatistics", "a bar's value is not finite");
        BarStatistics s;
        s.count = values.size();
        if (values.empty())
            return s;
        std::sort(values.begin(), values.end());
        s.median = quantile(values, 0.5);
        s.lowerQuartile = quantile(values, 0.25);
        s.upperQuartile = quantile(values, 0.75);
        return s;
    }

    std::string barChartExplanation()
    {
        return "bars: median; whiskers: first to third quartile (linear interpolation); a cross: no value";
    }

    BarChartAxis barChartAxis(const BarChart &chart)
    {
        return axisOf(statisticsOf(chart));
    }

    std::string drawBarChartPng(const BarChart &chart, int width, int height)
    {
        const std::vector<std::vector<BarStatistics>> bars = statisticsOf(chart);
        for (const int side : {width, height})
            if (side < kMinChartSide || side > kMaxChartSide)
                throw ompl::Exception("drawBarChartPng", "a chart side must be " + std::to_string(kMinChartSide) +
                                                             " to " + std::to_string(kMaxChartSide) + " px, got " +
                                                             std::to_string(side));
        const BarChartAxis axis = axisOf(bars);
        const double low = axis.low, high = axis.high, step = axis.step;
        bool anyMissing = false;
        for (const auto &group : bars)
            for (const BarStatistics &s : group)
                anyMissing = anyMissing || s.count == 0;

        SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
        checkStatus(cairo_surface_status(surface.get()));
        {
            CairoPtr owner(cairo_create(surface.get()));
            cairo_t *cr = owner.get();
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
            cairo_paint(cr);

            double legendWidth = 0.0;
            for (const std::string &name : chart.series)
                legendWidth = std::max(legendWidth, textWidth(cr, name, kTickSize));
            if (anyMissing)
                legendWidth = std::max(legendWidth, textWidth(cr, kMissingLabel, kTickSize));
            legendWidth += kLegendSwatch + 8.0 + 2.0 * kLegendGap;
            const double left = kMarginLeft;
            const double right = std::max(left + 100.0, width - legendWidth);
            const double top = kMarginTop;
            const double bottom = height - kMarginBottom;
            const auto yOf = [&](double v) { return bottom - (v - low) / (high - low) * (bottom - top); };

            text(cr, chart.title, width / 2.0, top / 2.0 + kTitleSize / 2.0, kTitleSize, Align::Centre, kText);

            // Grid and value ticks.
            cairo_set_line_width(cr, 1.0);
            for (double v = low; v <= high + step * 1e-6; v += step)
            {
                const double y = std::round(yOf(v)) + 0.5;
                setColour(cr, kGrid);
                cairo_move_to(cr, left, y);
                cairo_line_to(cr, right, y);
                cairo_stroke(cr);
                setColour(cr, kText);
                cairo_move_to(cr, left - 5.0, y);
                cairo_line_to(cr, left, y);
                cairo_stroke(cr);
                text(cr, tickLabel(v, step), left - 8.0, y + kTickSize / 3.0, kTickSize, Align::Right, kText);
            }

            // Bars and error bars.
            const double groupWidth = (right - left) / static_cast<double>(chart.groups.size());
            const double barWidth = groupWidth * kGroupFill / static_cast<double>(chart.series.size());
            for (std::size_t g = 0; g < chart.groups.size(); ++g)
            {
                const double groupLeft = left + groupWidth * (static_cast<double>(g) + (1.0 - kGroupFill) / 2.0);
                for (std::size_t s = 0; s < chart.series.size(); ++s)
                {
                    const BarStatistics &value = bars[g][s];
                    const double x = groupLeft + barWidth * static_cast<double>(s);
                    const double centre = x + barWidth / 2.0;
                    const double base = yOf(0.0 < low ? low : 0.0);
                    const double cap = std::min(kCapHalfWidth, barWidth / 3.0);
                    if (value.count == 0)
                    {
                        cross(cr, centre, base - cap - 2.0, cap);
                        continue;
                    }
                    const double y1 = yOf(value.median);
                    setColour(cr, kTableau10[s % kTableau10.size()]);
                    cairo_rectangle(cr, x + 1.0, std::min(base, y1), barWidth - 2.0, std::fabs(y1 - base));
                    cairo_fill(cr);
                    if (value.upperQuartile > value.lowerQuartile)
                    {
                        const double ya = yOf(value.lowerQuartile), yb = yOf(value.upperQuartile);
                        setColour(cr, kText);
                        cairo_set_line_width(cr, 1.2);
                        cairo_move_to(cr, centre, ya);
                        cairo_line_to(cr, centre, yb);
                        cairo_move_to(cr, centre - cap, ya);
                        cairo_line_to(cr, centre + cap, ya);
                        cairo_move_to(cr, centre - cap, yb);
                        cairo_line_to(cr, centre + cap, yb);
                        cairo_stroke(cr);
                    }
                }
                text(cr, chart.groups[g], left + groupWidth * (static_cast<double>(g) + 0.5), bottom + 20.0,
                     kTickSize, Align::Centre, kText);
            }

            // Axes.
            setColour(cr, kText);
            cairo_set_line_width(cr, 1.5);
            cairo_move_to(cr, left, top);
            cairo_line_to(cr, left, bottom);
            cairo_line_to(cr, right, bottom);
            cairo_stroke(cr);
            if (low < 0.0)
            {
                cairo_set_line_width(cr, 1.0);
                cairo_move_to(cr, left, std::round(yOf(0.0)) + 0.5);
                cairo_line_to(cr, right, std::round(yOf(0.0)) + 0.5);
                cairo_stroke(cr);
            }
            text(cr, chart.xLabel, (left + right) / 2.0, height - 20.0, kLabelSize, Align::Centre, kText);
            cairo_save(cr);
            cairo_translate(cr, 22.0, (top + bottom) / 2.0);
            cairo_rotate(cr, -kHalfTurn / 2.0);
            text(cr, chart.yLabel, 0.0, 0.0, kLabelSize, Align::Centre, kText);
            cairo_restore(cr);

            // Legend.
            const double legendLeft = right + kLegendGap;
            for (std::size_t s = 0; s < chart.series.size(); ++s)
            {
                const double y = top + kLegendLine * static_cast<double>(s);
                setColour(cr, kTableau10[s % kTableau10.size()]);
                cairo_rectangle(cr, legendLeft, y, kLegendSwatch, kLegendSwatch);
                cairo_fill(cr);
                text(cr, chart.series[s], legendLeft + kLegendSwatch + 8.0, y + kLegendSwatch - 2.0, kTickSize,
                     Align::Left, kText);
            }
            if (anyMissing)
            {
                const double y = top + kLegendLine * static_cast<double>(chart.series.size());
                cross(cr, legendLeft + kLegendSwatch / 2.0, y + kLegendSwatch / 2.0, kCapHalfWidth);
                text(cr, kMissingLabel, legendLeft + kLegendSwatch + 8.0, y + kLegendSwatch - 2.0, kTickSize,
                     Align::Left, kMuted);
            }
            checkStatus(cairo_status(cr));
        }
        std::string bytes;
        checkStatus(cairo_surface_write_to_png_stream(surface.get(), appendBytes, &bytes));
        return bytes;
    }
}  // namespace twinmcs
