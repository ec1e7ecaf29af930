// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"
#include "Commands.h"

#include <twinmcs/planners/PlannerParameters.h>
#include <twinmcs/planners/PlannerRegistry.h>

#include <iostream>

namespace twinmcs
{
    int runPlannersCommand(const std::vector<std::string> &args)
    {
        CommandLine line("twinmcs planners",
                         "Lists every planner by the name 'twinmcs plan --planner' and 'twinmcs bench --planners'\n"
                         "take (in any letter case), with a one-line description and its parameters\n"
                         "(name = default value, and the range OMPL suggests).");
        try
        {
            if (!line.parse(args))
                return kExitOk;
        }
        catch (const boost::program_options::error &e)
        {
            std::cerr << "twinmcs planners: " << e.what() << "\n";
            return kExitUsage;
        }
        for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
        {
            std::cout << info.name << "  " << info.description << (info.optimizing ? " [optimising]" : "")
                      << (info.dynamic ? " [moving obstacles]" : "") << "\n";
            for (const PlannerParameter &param : declaredParameters(info))
            {
                std::cout << "    " << param.name << " = " << param.value;
                if (!param.range.empty())
                    std::cout << "  (range " << param.range << ")";
                std::cout << "\n";
            }
        }
        return kExitOk;
    }
}  // namespace twinmcs
