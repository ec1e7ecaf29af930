// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace twinmcs
{
    /**
     * Parses the arguments of a command that takes one positional SCENARIO and the given options: stores
     * them in `vm`, prints the options and returns false for --help (declare "help" in `options`), and
     * otherwise runs the options' notifiers (required options, bound variables) and returns true.
     * @throws boost::program_options::error for a bad command line.
     */
    bool parseScenarioCommand(const std::vector<std::string> &args,
                              const boost::program_options::options_description &options, std::string &scenarioPath,
                              boost::program_options::variables_map &vm);
}  // namespace twinmcs
