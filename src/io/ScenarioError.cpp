// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/io/ScenarioError.h>

#include <utility>

namespace twinmcs
{
    namespace
    {
        std::string composeMessage(const std::string &file, const std::string &keyPath, const std::string &reason)
        {
            return keyPath.empty() ? file + ": " + reason : file + ": " + keyPath + ": " + reason;
        }
    }  // namespace

    ScenarioError::ScenarioError(std::string file, std::string keyPath, std::string reason)
      : ompl::Exception(composeMessage(file, keyPath, reason))
      , file_(std::move(file))
      , keyPath_(std::move(keyPath))
      , reason_(std::move(reason))
    {
    }
}  // namespace twinmcs
