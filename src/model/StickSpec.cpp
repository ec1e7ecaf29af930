// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/StickSpec.h>

#include "Checks.h"

namespace twinmcs
{
    StickSpec::StickSpec(double length, double width, double tolerance)
      : length_(length), width_(width), tolerance_(tolerance)
    {
        requirePositive("length", length);
        requirePositive("width", width);
        requirePositive("tolerance", tolerance);
        if (tolerance >= length)
            throw ModelError("tolerance", "must be less than the stick length " + formatNumber(length) + ", got " +
                                              formatNumber(tolerance));
    }
}  // namespace twinmcs
