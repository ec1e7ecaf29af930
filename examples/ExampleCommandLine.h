// SPDX-License-Identifier: BSD-3-Clause
// The command line of the example programs, read with Boost.Program_options as twinmcs's own tool reads its
// commands: named options, which may also be given in order as positional arguments, and --help.
#pragma once

#include <boost/program_options.hpp>

#include <iostream>
#include <optional>
#include <sstream>
#include <string>

namespace twinmcs::examples
{
    namespace po = boost::program_options;

    /** Exit statuses of the examples: as the twinmcs tool's (0 ok, 1 failure, 2 bad command line). */
    constexpr int kExitOk = 0;
    constexpr int kExitFailure = 1;
    constexpr int kExitUsage = 2;

    /**
     * Reads the command line of example `name` into `vm`: the options (--help is added to them) and, in order,
     * the positional arguments named by `positional` (each one an option too). Prints the usage on standard
     * output for --help, and one message on standard error for a bad command line.
     * @return the status to exit with at once (kExitOk after --help, kExitUsage for a bad command line), or
     *         nothing if the example is to run.
     */
    inline std::optional<int> parseExampleCommandLine(int argc, char **argv, const std::string &name,
                                                      const std::string &about, po::options_description &options,
                                                      const po::positional_options_description &positional,
                                                      po::variables_map &vm)
    {
        options.add_options()("help,h", "show this help and exit");
        try
        {
            po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
            if (vm.count("help"))
            {
                std::cout << "usage: " << name << " [options]";
                for (unsigned k = 0; k < positional.max_total_count(); ++k)
                    std::cout << " [" << positional.name_for_position(k) << "]";
                std::cout << "\n" << about << "\n\n" << options << "\n";
                return kExitOk;
            }
            po::notify(vm);
        }
        catch (const po::error &e)
        {
            std::cerr << name << ": " << e.what() << " (see --help)\n";
            return kExitUsage;
        }
        return std::nullopt;
    }

    /** `value` as a message shows it: 5, 0.25, -1, nan. */
    inline std::string text(double value)
    {
        std::ostringstream out;
        out << value;
        return out.str();
    }

    /** Refuses a bad value of option `option` with one message, as parseExampleCommandLine() does. */
    inline int refuse(const std::string &name, const std::string &option, const std::string &why)
    {
        std::cerr << name << ": --" << option << " " << why << " (see --help)\n";
        return kExitUsage;
    }
}  // namespace twinmcs::examples
