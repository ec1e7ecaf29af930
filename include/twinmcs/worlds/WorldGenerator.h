// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/worlds/GeneratedWorld.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * What generateWorld() makes. Kinds (docs/scenarios.md, "Generating worlds"):
     * - paper: the paper's 550 x 400 px layout, two pairs crossing diagonally, `obstacles` (8-15, default 10)
     *   circles, rotated rectangles and convex and non-convex polygons on a jittered 4 x 4 grid, static or,
     *   with `moving`, each going back and forth;
     * - circles: `obstacles` (default 50) random circles, radius 8-20 px, 12 px apart, one pair, query `query`
     *   (default 1) of the field: a random start and goal 250 px apart whose straight line is blocked;
     * - maze: a perfect maze of `columns` x `rows` (default 11 x 8) cells of 44 px with 6 px walls;
     * - cup and utrap: a U-shaped obstacle that catches a greedy pair, for `pairs` 1 or 2;
     * - door: a wall with a door, `pairs` 1 (a narrow door the pair passes end-first) or 2 (two pairs swap
     *   through a door only one fits);
     * - parked: a pair parked in the only corridor; sealed: a goal inside a closed ring (unsolvable);
     * - scale: the worlds of bench/bench_scale: the paper's world scaled by sqrt(obstacles / 10) with
     *   `obstacles` (default 100) obstacles and `pairs` (default 1) pairs.
     * paper, circles, maze and scale are drawn from `seed`; cup, utrap, door, parked and sealed are
     * hand-placed layouts that do not depend on it.
     */
    struct WorldRequest
    {
        /** One of worldKinds(). */
        std::string kind;
        /** The random seed. */
        std::uint64_t seed{1};
        /** Number of obstacles (paper, circles, scale). */
        std::optional<std::size_t> obstacles;
        /** Number of pairs (cup, utrap, door, scale). */
        std::optional<std::size_t> pairs;
        /** Moving obstacles (paper). */
        bool moving{false};
        /** The query on a circle field, from 1. */
        std::optional<std::size_t> query;
        /** Maze columns (maze). */
        std::optional<std::size_t> columns;
        /** Maze rows (maze). */
        std::optional<std::size_t> rows;
    };

    /** The kinds generateWorld() knows, in a fixed order. */
    std::vector<std::string> worldKinds();

    /**
     * The world of `request`: the same for the same request on every machine (the random kinds use
     * std::mt19937_64 with our own exact conversions; scale uses ompl::RNG as bench_scale always did).
     * Every start and goal is placed clear of the obstacles and bounds by construction.
     * @throws ompl::Exception naming the bad value for an unknown kind, an option the kind does not take, or
     *         an option out of its range; std::runtime_error if a random world cannot be placed within its
     *         attempt budget.
     */
    GeneratedWorld generateWorld(const WorldRequest &request);

    /** The `twinmcs generate` command line that makes `request` (e.g. "twinmcs generate maze --seed 44"). */
    std::string generateCommand(const WorldRequest &request);

    /** The requests of the shipped worlds of scenarios/worlds/, in the order docs/scenarios.md lists them. */
    std::vector<WorldRequest> shippedWorldRequests();
}  // namespace twinmcs
