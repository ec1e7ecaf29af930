// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Scenario.h>

#include <string>

namespace twinmcs
{
    /**
     * The scenario as the text of a scenario file (FORMATS.md section 1, YAML in block style with one flow
     * mapping per obstacle), which parseScenario() reads back to the same scenario, bit for bit.
     *
     * Every number is written in the shortest plain decimal form that reads back as the same double
     * (`std::to_chars`, so the text is the same on every machine): 12.3, not 12.300000000000001. Every key is
     * written, defaults included, except a rectangle's `angle` when it is 0 and `motion` for a static
     * obstacle; an empty obstacle list is written `obstacles: []`. Moving obstacles keep their motion. The text
     * has no comments; it ends with a newline.
     *
     * Does not throw, except std::bad_alloc.
     */
    std::string writeScenarioYaml(const Scenario &scenario);
}  // namespace twinmcs
