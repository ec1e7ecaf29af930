// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/guide/PairGuide.h>

#include <cstddef>
#include <functional>
#include <memory>

namespace twinmcs
{
    /**
     * The guides built in this process, kept for reuse: a guide depends only on the world, the goal pose and
     * the lattice options, so planners, solve() calls and seeds on the same problem share one build. The most
     * recently used kCapacity guides are kept (so the memory is bounded by kCapacity guides' memoryBytes());
     * a guide whose world has been destroyed is never returned. Thread-safe (one lock, taken once per guide a
     * solve() asks for, never in a fitness evaluation).
     */
    class GuideCache
    {
    public:
        /** Guides kept at most. */
        static constexpr std::size_t kCapacity = 8;

        /**
         * The guide of `world`, `goal` and `options`: the cached one, or a new build (then cached).
         * @param world the collision world the guide is for; @param goal the pair's goal pose;
         * @param options the lattice options.
         * @param built set to true when this call built it (false when it was cached), if not null.
         * @param stop passed to the build (PairGuide's constructor): a build it stops is returned incomplete
         *        and not cached.
         */
        static std::shared_ptr<const PairGuide> get(const std::shared_ptr<const CollisionWorld> &world,
                                                    const PairPose &goal, const PairGuideOptions &options,
                                                    bool *built = nullptr, const std::function<bool()> &stop = {});

        /** Drops every cached guide (guides still held by planners live on until those let go). */
        static void clear();
    };
}  // namespace twinmcs
