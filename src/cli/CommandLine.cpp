// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"

#include <iostream>

namespace twinmcs
{
    namespace po = boost::program_options;

    bool parseScenarioCommand(const std::vector<std::string> &args, const po::options_description &options,
                              std::string &scenarioPath, po::variables_map &vm)
    {
        po::options_description hidden;
        hidden.add_options()("scenario", po::value(&scenarioPath)->required());
        po::options_description all;
        all.add(options).add(hidden);
        po::positional_options_description positional;
        positional.add("scenario", 1);
        po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
        if (vm.count("help"))
        {
            std::cout << options << "\n";
            return false;
        }
        po::notify(vm);
        return true;
    }
}  // namespace twinmcs
