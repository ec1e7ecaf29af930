// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/io/InputError.h>

namespace twinmcs
{
    /**
     * Bad plan input (FORMATS.md section 2): a plan file or text that cannot be read, is not JSON, or breaks
     * the format, e.g. "plan.json: pairs[0].waypoints[3]: must hold exactly 5 numbers, got 4".
     */
    class PlanError : public InputError
    {
    public:
        using InputError::InputError;
    };
}  // namespace twinmcs
