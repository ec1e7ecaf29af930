// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

namespace twinmcs
{
    /**
     * A number as every message of the library writes it: printf's %g with 15 significant digits, or 17 if
     * 15 do not read back as the same double; "nan", "inf" or "-inf" for those values. Examples: 0.5 -> "0.5",
     * 300000 -> "300000", 1e20 -> "1e+20", 0.1 + 0.2 -> "0.30000000000000004".
     */
    std::string formatNumber(double value);
}  // namespace twinmcs
