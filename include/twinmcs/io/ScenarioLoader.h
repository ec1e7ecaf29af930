// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/model/Scenario.h>

#include <cstddef>
#include <istream>
#include <string>

namespace twinmcs
{
    /** Caps that keep a hostile scenario file from hanging the loader or exhausting memory. */
    struct ScenarioLimits
    {
        /** Largest accepted file, bytes (4 MiB). */
        static constexpr std::size_t maxBytes = std::size_t{4} << 20;
        /** Deepest accepted nesting of YAML collections (block and flow together). */
        static constexpr std::size_t maxDepth = 64;
        /** Most YAML nodes in the document, counting every alias as a full copy of its anchored node. */
        static constexpr std::size_t maxNodes = 500000;
        /** Most commas and brackets inside one outermost flow collection (`[...]` or `{...}`, e.g. a JSON file). */
        static constexpr std::size_t maxFlowItems = 250000;
        /** Most obstacles in one scenario (a circle takes 9 nodes, so maxNodes allows a little more). */
        static constexpr std::size_t maxObstacles = 50000;
        /** Most robot pairs in one scenario. */
        static constexpr std::size_t maxPairs = 10000;
        /** Most vertices of one polygon obstacle. */
        static constexpr std::size_t maxPolygonPoints = 1000;
        /** Most points of one waypoints motion. */
        static constexpr std::size_t maxMotionPoints = 10000;
    };

    /**
     * Reads the scenario file at `path` (YAML, or JSON, which is valid YAML) as FORMATS.md section 1 says.
     *
     * @param path the file; messages name it as given.
     * @return the whole scenario; nothing partial is ever returned.
     * @throws ScenarioError for the first problem found: an unreadable, too large or non-text file, text that is
     *         not YAML, a missing required or unknown key, a wrong type, a bad value (see parseScenario()).
     */
    Scenario loadScenario(const std::string &path);

    /**
     * Reads scenario text from `in` to its end (at most ScenarioLimits::maxBytes) and parses it as
     * parseScenario() does: for standard input, a pipe or any other stream. loadScenario() reads its file
     * through it.
     *
     * @param in the input, read without seeking; @param sourceName the name messages give the input, e.g.
     *        "<stdin>".
     * @throws ScenarioError naming sourceName for an input error, an input larger than the cap, or anything
     *         parseScenario() refuses.
     */
    Scenario readScenario(std::istream &in, const std::string &sourceName);

    /**
     * Parses scenario text (YAML or JSON) as FORMATS.md section 1 says.
     *
     * Required keys: `name`, `world.bounds`, `robot.radius`, `stick.length`, `stick.width`, `pairs` (one or
     * more), and each pair's `name`, `start` and `goal`. Defaults: `robot.max_speed` 20 px/s,
     * `stick.tolerance` 0.5 px, `goal_tolerance` 2 px, a rectangle's `angle` 0 rad, no obstacles (`obstacles`
     * missing, null or empty).
     *
     * @param text the file content; @param sourceName the file name used in messages.
     * @throws ScenarioError for the first problem found, naming the key path and the bad value; see
     *         ScenarioLimits for the caps on size, nesting, alias expansion and counts.
     */
    Scenario parseScenario(const std::string &text, const std::string &sourceName);
}  // namespace twinmcs
