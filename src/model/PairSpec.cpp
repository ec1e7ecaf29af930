// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/PairSpec.h>
#include <twinmcs/model/Scenario.h>

#include "Checks.h"

#include <utility>

namespace twinmcs
{
    PairSpec::PairSpec(std::string name, const PairPlacement &start, const PairPlacement &goal)
      : name_(std::move(name)), start_(start), goal_(goal)
    {
        if (!isValidName(name_))
            throw ModelError("name", "must match [A-Za-z0-9_.-]+, got '" + name_ + "'");
        requireFinite("start.i", start.i);
        requireFinite("start.j", start.j);
        requireFinite("goal.i", goal.i);
        requireFinite("goal.j", goal.j);
    }
}  // namespace twinmcs
