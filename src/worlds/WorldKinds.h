// SPDX-License-Identifier: BSD-3-Clause
// The builders behind generateWorld(), one per kind (private to src/worlds).
#pragma once

#include <twinmcs/worlds/GeneratedWorld.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace twinmcs::detail
{
    /** The default maze size, cells. */
    inline constexpr int kMazeColumns = 11;
    inline constexpr int kMazeRows = 8;

    /** Query `query` (from 1) on the field of `count` random circles drawn from `seed`. */
    GeneratedWorld circleFieldWorld(std::size_t count, std::uint64_t seed, std::size_t query);

    /** A perfect maze of columns x rows cells drawn from `seed`. */
    GeneratedWorld mazeWorld(std::uint64_t seed, int columns, int rows);

    /** The hand-placed world `name` (cup-1pair, ..., sealed-goal). @throws std::logic_error for another name. */
    GeneratedWorld fixedWorld(const std::string &name);

    /** The paper's layout with `obstacles` obstacles drawn from `seed`, some of them moving if `moving`. */
    GeneratedWorld paperWorld(std::size_t obstacles, bool moving, std::uint64_t seed);

    /** bench_scale's world of `obstacles` obstacles and `pairs` pairs drawn from `seed` (with ompl::RNG). */
    GeneratedWorld scaleWorld(std::size_t obstacles, std::size_t pairs, std::uint32_t seed);
}  // namespace twinmcs::detail
