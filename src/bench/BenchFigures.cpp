// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchFigures.h>

#include <twinmcs/bench/BenchStatistics.h>
#include <twinmcs/files/AtomicFile.h>

#include <algorithm>
#include <array>
#include <cstdio>

namespace twinmcs
{
    namespace
    {
        struct FigureKind
        {
            BenchMetric metric;
            const char *slug;
            const char *title;
        };

        // In the paper's order: Figs. 1-2 path, 3-4 turns, 5-6 steps, 7-8 deviation, 9-10 performance.
        const std::array<FigureKind, 5> kKinds{{{BenchMetric::PathLength, "path", "Average path traveled"},
                                                {BenchMetric::Turns, "turns", "Turns made by robot pairs"},
                                                {BenchMetric::Steps, "steps", "Steps made by robot pairs"},
                                                {BenchMetric::Deviation, "deviation", "Path deviated"},
                                                {BenchMetric::Performance, "performance", "Overall performance"}}};

        std::string figureFile(int number, const char *slug, bool dynamic)
        {
            char name[64];
            std::snprintf(name, sizeof name, "fig%02d-%s-%s.png", number, slug, dynamic ? "dynamic" : "static");
            return name;
        }
    }  // namespace

    BenchFigures::BenchFigures(const std::vector<RunRecord> &records)
    {
        std::vector<std::string> planners;
        for (const RunRecord &record : records)
            if (std::find(planners.begin(), planners.end(), record.spec().planner) == planners.end())
                planners.push_back(record.spec().planner);

        for (std::size_t k = 0; k < kKinds.size(); ++k)
            for (const bool dynamic : {false, true})
            {
                std::vector<std::size_t> counts;
                for (const RunRecord &record : records)
                    if (record.spec().dynamic == dynamic)
                        counts.push_back(record.spec().obstacleCount);
                if (counts.empty())
                    continue;
                std::sort(counts.begin(), counts.end());
                counts.erase(std::unique(counts.begin(), counts.end()), counts.end());

                const FigureKind &kind = kKinds[k];
                const char *environment = dynamic ? "dynamic" : "static";
                BenchFigure figure;
                figure.file = figureFile(static_cast<int>(2 * k + (dynamic ? 2 : 1)), kind.slug, dynamic);
                figure.chart.title = std::string(kind.title) + " in " + environment + " environment";
                figure.chart.xLabel = "Number of obstacles";
                figure.chart.yLabel = metricLabel(kind.metric) + ", mean per pair";
                figure.chart.series = planners;
                for (const std::size_t count : counts)
                {
                    figure.chart.groups.push_back(std::to_string(count));
                    std::vector<std::vector<double>> bars;
                    for (const std::string &planner : planners)
                    {
                        std::vector<const RunRecord *> runs;
                        for (const RunRecord &record : records)
                            if (record.spec().dynamic == dynamic && record.spec().obstacleCount == count &&
                                record.spec().planner == planner)
                                runs.push_back(&record);
                        bars.push_back(successfulValues(runs, kind.metric));
                    }
                    figure.chart.samples.push_back(std::move(bars));
                }
                figure.caption = "Fig. " + std::to_string(2 * k + (dynamic ? 2 : 1)) + " layout: " +
                                 figure.chart.title + " (" + metricLabel(kind.metric) +
                                 "; each successful run gives its mean over its pairs; " + barChartExplanation() +
                                 ")";
                figures_.push_back(std::move(figure));
            }
        std::sort(figures_.begin(), figures_.end(),
                  [](const BenchFigure &a, const BenchFigure &b) { return a.file < b.file; });
    }

    std::vector<std::string> BenchFigures::fileNames()
    {
        std::vector<std::string> names;
        for (std::size_t k = 0; k < kKinds.size(); ++k)
            for (const bool dynamic : {false, true})
                names.push_back(figureFile(static_cast<int>(2 * k + (dynamic ? 2 : 1)), kKinds[k].slug, dynamic));
        return names;
    }

    void BenchFigures::write(const std::string &directory) const
    {
        for (const BenchFigure &figure : figures_)
            writeFileAtomically(directory + "/" + figure.file, drawBarChartPng(figure.chart), "BenchFigures");
        for (const std::string &file : fileNames())
            if (std::none_of(figures_.begin(), figures_.end(), [&](const BenchFigure &f) { return f.file == file; }))
                std::remove((directory + "/" + file).c_str());
    }
}  // namespace twinmcs
