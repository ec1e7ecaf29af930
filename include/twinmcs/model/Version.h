// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

namespace twinmcs
{
    /** The version of the twinmcs library, "MAJOR.MINOR.PATCH" (CMake's project version). */
    std::string version();
}  // namespace twinmcs
