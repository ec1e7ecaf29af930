// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/util/Exception.h>

#include <string>

namespace twinmcs
{
    /**
     * Bad input from a file: what() is "<file>: <key path>: <reason>" (for example
     * "scenario.yaml: obstacles[3].radius: must be positive, got -3"), or "<file>: <reason>" when the problem
     * is not at one key (the file cannot be read, is not YAML or JSON, is too large, ...). ScenarioError and
     * PlanError are its two kinds.
     */
    class InputError : public ompl::Exception
    {
    public:
        /**
         * @param file the file name, or the source name given to a reader;
         * @param keyPath where in the document, e.g. "pairs[0].name" (may be empty);
         * @param reason why the input is refused.
         */
        InputError(std::string file, std::string keyPath, std::string reason);

        /** The whole message, the same text as what(). */
        std::string message() const { return what(); }
        /** The file (or source) name. */
        const std::string &file() const { return file_; }
        /** The key path of the bad value, e.g. "obstacles[3].radius"; empty for whole-file problems. */
        const std::string &keyPath() const { return keyPath_; }
        /** Why the input is refused, without file and key path. */
        const std::string &reason() const { return reason_; }

    private:
        std::string file_;
        std::string keyPath_;
        std::string reason_;
    };
}  // namespace twinmcs
