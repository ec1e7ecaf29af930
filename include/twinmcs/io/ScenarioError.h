// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/util/Exception.h>

#include <string>

namespace twinmcs
{
    /**
     * A scenario file could not be loaded (FORMATS.md section 1).
     *
     * what() (also message()) is "<file>: <key path>: <reason>", for example
     * "scenario.yaml: obstacles[3].radius: must be positive, got -3". The key path names the bad value the
     * way the file spells it (`world.bounds`, `pairs[1].start.i`, `obstacles[0].motion.points[2]`). For a
     * problem with the file as a whole (not readable, too large, not YAML text, not a mapping) the key path
     * is empty and the message is "<file>: <reason>".
     */
    class ScenarioError : public ompl::Exception
    {
    public:
        /**
         * @param file the file name as the caller gave it; @param keyPath the key path of the bad value (may be
         * empty); @param reason why it is bad, with the bad value.
         */
        ScenarioError(std::string file, std::string keyPath, std::string reason);

        /** The whole message, the same text as what(). */
        std::string message() const
        {
            return what();
        }

        /** The file name, as given to loadScenario() or parseScenario(). */
        const std::string &file() const
        {
            return file_;
        }

        /** The key path of the bad value, e.g. "obstacles[3].radius"; empty for whole-file problems. */
        const std::string &keyPath() const
        {
            return keyPath_;
        }

        /** Why the value is bad, without file and key path. */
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
