// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/WorldBounds.h>

#include "Checks.h"

namespace twinmcs
{
    WorldBounds::WorldBounds(double xmin, double ymin, double xmax, double ymax)
      : xmin_(xmin), ymin_(ymin), xmax_(xmax), ymax_(ymax)
    {
        for (double v : {xmin, ymin, xmax, ymax})
            requireFinite("", v);
        if (xmin >= xmax)
            throw ModelError("", "xmin must be less than xmax, got xmin " + formatNumber(xmin) + " >= xmax " +
                                     formatNumber(xmax));
        if (ymin >= ymax)
            throw ModelError("", "ymin must be less than ymax, got ymin " + formatNumber(ymin) + " >= ymax " +
                                     formatNumber(ymax));
    }
}  // namespace twinmcs
