// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

namespace twinmcs
{
    /**
     * Writes `bytes` to `path` atomically: to a new temporary file in the same directory, flushed to disk and
     * then renamed over `path`; the temporary file is removed on failure, so `path` is either unchanged or
     * holds all of `bytes`.
     *
     * For tests of that promise, a fault can be injected: if the environment variable
     * TWINMCS_FAULT_BEFORE_RENAME holds the file name of `path` (its last component), the process kills itself
     * with SIGKILL after the temporary file is complete and before it is renamed (tests/cli/test_atomic_outputs).
     * @param who the prefix of the exception messages (e.g. "twinmcs bench"), or empty for none: the messages
     *        then begin with `path`.
     * @throws ompl::Exception naming `path` and the system's reason if the file cannot be created, written
     *         or renamed into place.
     */
    void writeFileAtomically(const std::string &path, const std::string &bytes, const std::string &who);
}  // namespace twinmcs
