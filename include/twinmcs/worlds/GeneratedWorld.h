// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Scenario.h>

#include <string>

namespace twinmcs
{
    /** A world made by generateWorld(): its scenario and what it is. */
    struct GeneratedWorld
    {
        /** The file's name, e.g. "maze-44.yaml"; the scenario is named without ".yaml". */
        std::string fileName;
        /** What the world is and what it tests, in lines without '#' (worldFileText() makes them comments). */
        std::string description;
        /** The world. */
        Scenario scenario;
        /** False for a world that no plan can solve by construction (sealed); only the others are planned. */
        bool solvable{true};
    };

    /**
     * The file `twinmcs generate` writes for `world`: the description as `#` comment lines of at most 100
     * characters, a line saying how the file was generated (`command`, e.g. "twinmcs generate maze --seed 44")
     * and that it must not be edited, then writeScenarioYaml().
     */
    std::string worldFileText(const GeneratedWorld &world, const std::string &command);
}  // namespace twinmcs
