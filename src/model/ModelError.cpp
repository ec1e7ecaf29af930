// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/ModelError.h>

#include <utility>

namespace twinmcs
{
    ModelError::ModelError(std::string field, std::string reason)
      : std::runtime_error(field.empty() ? reason : field + ": " + reason)
      , field_(std::move(field))
      , reason_(std::move(reason))
    {
    }
}  // namespace twinmcs
