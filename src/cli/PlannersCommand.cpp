// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"
#include "Commands.h"

#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/state_spaces/StickPairStateSpace.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <iostream>
#include <memory>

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
        // Reading some deprecated parameters (BIT*'s) makes OMPL warn; the listing is not the place for that.
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        // A small space so that each planner can be built and asked for its parameters.
        auto space = std::make_shared<StickPairStateSpace>(20.0, 0.5, 15.0);
        space->setCenterBounds(0.0, 0.0, 100.0, 100.0);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setStateValidityChecker([](const ompl::base::State *) { return true; });
        si->setup();
        for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
        {
            std::cout << info.name << "  " << info.description << (info.optimizing ? " [optimising]" : "")
                      << (info.dynamic ? " [moving obstacles]" : "") << "\n";
            const auto planner = info.make(si);
            for (const auto &[name, param] : planner->params().getParams())
            {
                std::cout << "    " << name << " = " << param->getValue();
                if (!param->getRangeSuggestion().empty())
                    std::cout << "  (range " << param->getRangeSuggestion() << ")";
                std::cout << "\n";
            }
        }
        return kExitOk;
    }
}  // namespace twinmcs
