// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "../TestText.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <sys/wait.h>

namespace twinmcs
{
    /** Runs the twinmcs command-line tool (path from $TWINMCS_CLI) for tests. */
    class CliRunner
    {
    public:
        CliRunner()
        {
            const char *cli = std::getenv("TWINMCS_CLI");
            if (cli == nullptr)
                throw std::runtime_error("TWINMCS_CLI is not set; run the test through ctest");
            cli_ = cli;
        }

        /** Runs `twinmcs ARGS` with its output sent to `log` and returns its exit status. */
        int run(const std::string &args, const std::string &log = "/dev/null") const
        {
            const std::string command = "'" + cli_ + "' " + args + " > '" + log + "' 2>&1";
            const int status = std::system(command.c_str());
            return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        }

        /** The whole content of a file ("" if it does not exist). */
        static std::string slurp(const std::string &path) { return slurpFile(path); }

    private:
        std::string cli_;
    };
}  // namespace twinmcs
