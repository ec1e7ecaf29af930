// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * What one bar of a BarChart draws from its sample: the median as the bar's height and the first and
     * third quartiles as its whisker. Quartiles interpolate linearly between order statistics (Hyndman and
     * Fan's type 7, R's default), so every drawn value lies within the sample's range: a sample of counts
     * never gets a whisker below zero.
     */
    struct BarStatistics
    {
        /** Number of values; 0 is a missing cell. */
        std::size_t count{0};
        /** The median; 0 for an empty sample. */
        double median{0.0};
        /** The first quartile (25 %); equal to the median for fewer than two values. */
        double lowerQuartile{0.0};
        /** The third quartile (75 %); equal to the median for fewer than two values. */
        double upperQuartile{0.0};

        /**
         * The statistics of `values`.
         * @throws ompl::Exception if a value is not finite.
         */
        static BarStatistics of(std::vector<double> values);
    };

    /** The sentence a caption uses to say what the bars and whiskers of drawBarChartPng() are. */
    std::string barChartExplanation();

    /**
     * A grouped bar chart in the style of the paper's Figs. 1-10: groups along x (e.g. obstacle counts), one
     * bar per series (e.g. planner) in each group, drawn from its sample as BarStatistics says.
     */
    struct BarChart
    {
        /** Drawn centred above the chart. */
        std::string title;
        /** The label under the group axis, e.g. "Number of obstacles". */
        std::string xLabel;
        /** The label of the value axis, with its unit. */
        std::string yLabel;
        /** The group labels, left to right. */
        std::vector<std::string> groups;
        /** The series names, in legend and bar order. */
        std::vector<std::string> series;
        /** samples[group][series]: the values of one bar; an empty sample is a missing cell, drawn as a cross. */
        std::vector<std::vector<std::vector<double>>> samples;
    };

    /** The value axis of a chart: from `low` to `high` in ticks of `step`, in the values' unit. */
    struct BarChartAxis
    {
        /** The axis' lower end: 0, or the lowest drawn value rounded down to a tick if that is below 0. */
        double low{0.0};
        /** The axis' upper end: the highest drawn value rounded up to a tick (low + 1 if nothing is drawn). */
        double high{1.0};
        /** The distance between ticks: 1, 2 or 5 times a power of ten. */
        double step{1.0};
    };

    /** The smallest chart side drawBarChartPng() accepts, pixels. */
    constexpr int kMinChartSide = 200;
    /** The largest chart side drawBarChartPng() accepts, pixels. */
    constexpr int kMaxChartSide = 8192;

    /**
     * The value axis drawBarChartPng() draws for `chart`: it always contains 0 and every bar's median and
     * quartiles, so an axis of non-negative values starts at 0.
     * @throws ompl::Exception if there are no groups or no series, samples is not groups x series, or a value
     *         is not finite.
     */
    BarChartAxis barChartAxis(const BarChart &chart);

    /**
     * Draws `chart` with cairo as a PNG image of width x height pixels: title, axes with tick labels and a
     * light grid, group labels, bars (medians) with whiskers (quartiles, capped; none for a single value), a
     * cross on the base line for each missing cell, and a legend of the series (with one entry for the cross
     * when a cell is missing). The value axis is barChartAxis().
     * @return the PNG file's bytes.
     * @throws ompl::Exception as barChartAxis(), if a side is outside [kMinChartSide, kMaxChartSide], or if
     *         cairo fails.
     */
    std::string drawBarChartPng(const BarChart &chart, int width = 960, int height = 600);
}  // namespace twinmcs
