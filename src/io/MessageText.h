// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <string>

namespace twinmcs
{
    /**
     * User text (a value, a key, a name) as it may appear in an error message: control characters escaped
     * (\n, \r, \t, else \xNN, so an embedded NUL cannot cut the message short), and at most `maxLength`
     * bytes, the cut marked by "..." and never made inside an escape or a UTF-8 sequence.
     */
    std::string messageText(const std::string &text, std::size_t maxLength);
}  // namespace twinmcs
