// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/util/Exception.h>

#include <string>

namespace twinmcs
{
    /**
     * Bad plan input (FORMATS.md section 2): a plan file or text that cannot be read, is not JSON, or breaks
     * the format. The message is "<file>: <key path>: <reason>" (for example
     * "plan.json: pairs[0].waypoints[3]: must hold exactly 5 numbers, got 4"), or "<file>: <reason>" when
     * the problem is not at one key (the file cannot be opened, is not JSON, ...).
     */
    class PlanError : public ompl::Exception
    {
    public:
        /**
         * @param file the file name, or the source name given to the reader;
         * @param keyPath where in the document, e.g. "pairs[0].name" (may be empty);
         * @param reason why the input is refused.
         */
        PlanError(std::string file, std::string keyPath, std::string reason);

        /** The whole message, the same text as what(). */
        std::string message() const
        {
            return what();
        }

        /** The file (or source) name. */
        const std::string &file() const
        {
            return file_;
        }

        /** The key path of the bad value, e.g. "pairs[1].waypoints[0]"; empty for whole-file problems. */
        const std::string &keyPath() const
        {
            return keyPath_;
        }

        /** Why the input is refused, without file and key path. */
        const std::string &reason() const
        {
            return reason_;
        }

    private:
        std::string file_;
        std::string keyPath_;
        std::string reason_;
    };
}  // namespace twinmcs
