// SPDX-License-Identifier: BSD-3-Clause
// The shared library twinmcs is the union of its components (see cmake/TwinmcsComponent.cmake); this
// translation unit only gives it a source of its own.
namespace twinmcs
{
    /** The library's version, major.minor.patch. */
    const char *libraryVersion()
    {
        return "0.1.0";
    }
}  // namespace twinmcs
