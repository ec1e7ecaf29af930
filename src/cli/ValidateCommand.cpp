// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include <twinmcs/io/PlanError.h>
#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/validity/PlanValidator.h>

#include <iostream>

namespace twinmcs
{
    int runValidateCommand(const std::vector<std::string> &args)
    {
        if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h"))
        {
            std::cout << "twinmcs validate SCENARIO PLAN.json: checks the plan at every instant\n";
            return kExitOk;
        }
        if (args.size() != 2)
        {
            std::cerr << "twinmcs validate: usage: twinmcs validate SCENARIO PLAN.json\n";
            return kExitUsage;
        }
        try
        {
            const Scenario scenario = loadScenario(args[0]);
            const Plan plan = readPlanFile(args[1]);
            const std::vector<Violation> violations = PlanValidator(scenario).validate(plan);
            for (const Violation &v : violations)
                std::cout << args[1] << ": " << v.what << "\n";
            if (violations.empty())
            {
                std::cout << args[1] << ": valid\n";
                return kExitOk;
            }
            return kExitFailure;
        }
        catch (const ScenarioError &e)
        {
            std::cerr << "twinmcs validate: " << e.what() << "\n";
        }
        catch (const PlanError &e)
        {
            std::cerr << "twinmcs validate: " << e.what() << "\n";
        }
        return kExitUsage;
    }
}  // namespace twinmcs
