// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/RobotSpec.h>

#include "Checks.h"

namespace twinmcs
{
    RobotSpec::RobotSpec(double radius, double maxSpeed) : radius_(radius), maxSpeed_(maxSpeed)
    {
        requirePositive("radius", radius);
        requirePositive("max_speed", maxSpeed);
    }
}  // namespace twinmcs
