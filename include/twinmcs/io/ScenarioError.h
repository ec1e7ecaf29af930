// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/io/InputError.h>

namespace twinmcs
{
    /**
     * Bad scenario input (FORMATS.md section 1): a file that cannot be read, is not YAML, breaks a cap, or
     * holds a missing, unknown or invalid key, e.g. "scenario.yaml: obstacles[3].radius: must be positive,
     * got -3".
     */
    class ScenarioError : public InputError
    {
    public:
        using InputError::InputError;
    };
}  // namespace twinmcs
