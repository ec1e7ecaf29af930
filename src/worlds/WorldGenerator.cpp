// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/worlds/WorldGenerator.h>

#include "WorldKinds.h"

#include <twinmcs/io/ScenarioWriter.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <limits>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        /** Longest comment line of a world file, characters. */
        constexpr std::size_t kCommentWidth = 100;
        constexpr std::size_t kMostCircles = 150;
        constexpr std::size_t kMostQueries = 3;
        constexpr std::size_t kMostMazeCells = 200;
        constexpr std::size_t kMostScaleObstacles = 50000;
        constexpr std::size_t kMostScalePairs = 10000;

        const std::vector<std::string> kKinds{"paper", "circles", "maze", "cup", "utrap", "door", "parked", "sealed",
                                              "scale"};

        [[noreturn]] void refuse(const std::string &what)
        {
            throw ompl::Exception(what);
        }

        /** The value of an option of `request`, or `fallback`, checked to be in [least, most]. */
        std::size_t option(const std::optional<std::size_t> &value, const char *name, const std::string &kind,
                           std::size_t fallback, std::size_t least, std::size_t most)
        {
            const std::size_t v = value.value_or(fallback);
            if (v < least || v > most)
                refuse(std::string("--") + name + " of " + kind + " must be " + std::to_string(least) + " to " +
                       std::to_string(most) + ", got " + std::to_string(v));
            return v;
        }

        /** Refuses the options that `kind` does not take. */
        void onlyOptions(const WorldRequest &r, const std::vector<std::string> &taken)
        {
            const auto takes = [&](const char *name) {
                return std::find(taken.begin(), taken.end(), name) != taken.end();
            };
            const std::vector<std::pair<const char *, bool>> given{
                {"obstacles", r.obstacles.has_value()}, {"pairs", r.pairs.has_value()}, {"moving", r.moving},
                {"query", r.query.has_value()},         {"columns", r.columns.has_value()},
                {"rows", r.rows.has_value()}};
            for (const auto &[name, isGiven] : given)
                if (isGiven && !takes(name))
                    refuse("--" + std::string(name) + " does not apply to kind " + r.kind);
        }
    }  // namespace

    std::vector<std::string> worldKinds()
    {
        return kKinds;
    }

    GeneratedWorld generateWorld(const WorldRequest &r)
    {
        const std::string &kind = r.kind;
        if (kind == "paper")
        {
            onlyOptions(r, {"obstacles", "moving"});
            return detail::paperWorld(option(r.obstacles, "obstacles", kind, 10, 8, 15), r.moving, r.seed);
        }
        if (kind == "circles")
        {
            onlyOptions(r, {"obstacles", "query"});
            return detail::circleFieldWorld(option(r.obstacles, "obstacles", kind, 50, 1, kMostCircles), r.seed,
                                            option(r.query, "query", kind, 1, 1, kMostQueries));
        }
        if (kind == "maze")
        {
            onlyOptions(r, {"columns", "rows"});
            const std::size_t columns = option(r.columns, "columns", kind, detail::kMazeColumns, 2, kMostMazeCells);
            const std::size_t rows = option(r.rows, "rows", kind, detail::kMazeRows, 2, kMostMazeCells);
            return detail::mazeWorld(r.seed, static_cast<int>(columns), static_cast<int>(rows));
        }
        if (kind == "cup" || kind == "utrap" || kind == "door")
        {
            onlyOptions(r, {"pairs"});
            const std::size_t pairs = option(r.pairs, "pairs", kind, 1, 1, 2);
            if (kind == "door")
                return detail::fixedWorld(pairs == 1 ? "door-narrow" : "door-swap-2pairs");
            return detail::fixedWorld(kind + (pairs == 1 ? "-1pair" : "-2pairs"));
        }
        if (kind == "parked" || kind == "sealed")
        {
            onlyOptions(r, {});
            return detail::fixedWorld(kind == "parked" ? "parked-2pairs" : "sealed-goal");
        }
        if (kind == "scale")
        {
            onlyOptions(r, {"obstacles", "pairs"});
            if (r.seed > std::numeric_limits<std::uint32_t>::max())
                refuse("--seed of scale must be at most 4294967295, got " + std::to_string(r.seed));
            return detail::scaleWorld(option(r.obstacles, "obstacles", kind, 100, 0, kMostScaleObstacles),
                                      option(r.pairs, "pairs", kind, 1, 1, kMostScalePairs),
                                      static_cast<std::uint32_t>(r.seed));
        }
        std::string known;
        for (const std::string &k : kKinds)
            known += (known.empty() ? "" : ", ") + k;
        refuse("unknown kind '" + kind + "' (kinds: " + known + ")");
    }

    std::string generateCommand(const WorldRequest &r)
    {
        std::string command = "twinmcs generate " + r.kind;
        const bool seeded = r.kind == "paper" || r.kind == "circles" || r.kind == "maze" || r.kind == "scale";
        if (seeded)
            command += " --seed " + std::to_string(r.seed);
        const std::vector<std::pair<const char *, std::optional<std::size_t>>> numbers{
            {"obstacles", r.obstacles}, {"pairs", r.pairs}, {"query", r.query}, {"columns", r.columns},
            {"rows", r.rows}};
        for (const auto &[name, value] : numbers)
            if (value)
                command += std::string(" --") + name + " " + std::to_string(*value);
        if (r.moving)
            command += " --moving";
        return command;
    }

    std::vector<WorldRequest> shippedWorldRequests()
    {
        std::vector<WorldRequest> requests;
        for (const std::size_t count : {50, 75, 100})
            for (std::size_t q = 1; q <= kMostQueries; ++q)
            {
                WorldRequest r;
                r.kind = "circles";
                r.seed = count;
                r.obstacles = count;
                r.query = q;
                requests.push_back(r);
            }
        for (const char *kind : {"cup", "utrap"})
            for (const std::size_t pairs : {1, 2})
            {
                WorldRequest r;
                r.kind = kind;
                r.pairs = pairs;
                requests.push_back(r);
            }
        WorldRequest maze;
        maze.kind = "maze";
        maze.seed = 44;
        requests.push_back(maze);
        for (const std::size_t pairs : {1, 2})
        {
            WorldRequest r;
            r.kind = "door";
            r.pairs = pairs;
            requests.push_back(r);
        }
        for (const char *kind : {"parked", "sealed"})
        {
            WorldRequest r;
            r.kind = kind;
            requests.push_back(r);
        }
        return requests;
    }

    std::string worldFileText(const GeneratedWorld &world, const std::string &command)
    {
        // The description's words wrapped into comment lines of at most kCommentWidth characters.
        std::string text, line;
        std::istringstream words(world.description);
        for (std::string word; words >> word;)
        {
            if (!line.empty() && 2 + line.size() + 1 + word.size() > kCommentWidth)
            {
                text += "# " + line + "\n";
                line.clear();
            }
            line += (line.empty() ? "" : " ") + word;
        }
        text += "# " + line + "\n";
        text += "# Generated by `" + command + "`; do not edit (docs/scenarios.md).\n";
        return text + writeScenarioYaml(world.scenario);
    }
}  // namespace twinmcs
