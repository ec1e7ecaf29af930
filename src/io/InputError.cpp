// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/io/InputError.h>

#include <utility>

namespace twinmcs
{
    InputError::InputError(std::string file, std::string keyPath, std::string reason)
      : ompl::Exception(keyPath.empty() ? file + ": " + reason : file + ": " + keyPath + ": " + reason)
      , file_(std::move(file))
      , keyPath_(std::move(keyPath))
      , reason_(std::move(reason))
    {
    }
}  // namespace twinmcs
