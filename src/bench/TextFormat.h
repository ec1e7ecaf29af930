// SPDX-License-Identifier: BSD-3-Clause
// Number formatting shared by the bench writers (private to src/bench).
#pragma once

#include <string>

namespace twinmcs
{
    /** The shortest text that reads back as exactly `value` ("nan"/"inf" for those), for the data files (runs.csv,
     *  logs); messages use formatNumber() (model/NumberText.h). */
    std::string formatShortest(double value);

    /** `value` with `digits` digits after the decimal point. */
    std::string formatFixed(double value, int digits);
}  // namespace twinmcs
