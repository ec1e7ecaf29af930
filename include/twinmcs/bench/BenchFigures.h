// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/bench/RunRecord.h>
#include <twinmcs/render/BarChart.h>

#include <string>
#include <vector>

namespace twinmcs
{
    /** One figure of a bench: its file name, caption and chart. */
    struct BenchFigure
    {
        /** File name within the output directory, e.g. "fig01-path-static.png". */
        std::string file;
        /** One sentence for report.md: the paper figure it follows and what the bars show. */
        std::string caption;
        /** What is drawn. */
        BarChart chart;
    };

    /**
     * The bench's figures in the layout of the paper's Figs. 1-10: for path traveled (Figs. 1, 2), turns
     * (3, 4), steps (5, 6), path deviation (7, 8) and overall performance (9, 10), one chart for the static
     * and one for the dynamic scenarios (with moving obstacles), each present only if the bench ran such a
     * scenario. x: the scenarios' obstacle counts; one bar per planner (the records' order), drawn from the
     * sample of each successful run's mean over its pairs on scenarios with that obstacle count (median and
     * quartiles, BarStatistics; a cross where no run succeeded). Files are named "figNN-<metric>-<static|dynamic>.png", NN the
     * paper's figure number.
     */
    class BenchFigures
    {
    public:
        /** The figures of `records`. */
        explicit BenchFigures(const std::vector<RunRecord> &records);

        /** Every file name of this naming scheme, the paper's Figs. 1-10 in order (whether drawn or not). */
        static std::vector<std::string> fileNames();

        /** The figures, ordered by file name (the paper's figure order). */
        const std::vector<BenchFigure> &figures() const { return figures_; }

        /**
         * Writes every figure as PNG to `directory`/file, each atomically (writeFileAtomically), then removes
         * the files of this naming scheme in `directory` that this bench does not draw (left by an earlier
         * bench into the same directory).
         * @throws ompl::Exception as drawBarChartPng(), or if a file cannot be written.
         */
        void write(const std::string &directory) const;

    private:
        std::vector<BenchFigure> figures_;
    };
}  // namespace twinmcs
