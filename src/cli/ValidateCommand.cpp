// SPDX-License-Identifier: BSD-3-Clause
#include "CommandIo.h"
#include "CommandLine.h"
#include "Commands.h"

#include <twinmcs/io/PlanError.h>
#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/validity/PlanValidator.h>

#include <iomanip>
#include <iostream>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        // Why a valid plan does not reach the goal ("" if it does): each pair that ends away from its goal, or
        // else the plan's status when that is not exact.
        std::string goalShortfall(const PlanValidator &validator, const Plan &plan)
        {
            std::ostringstream out;
            out << std::fixed << std::setprecision(1);
            const std::vector<GoalMiss> misses = validator.goalMisses(plan);
            for (std::size_t k = 0; k < misses.size(); ++k)
                out << (k == 0 ? "" : ", ") << "pair " << misses[k].pair << " ends " << misses[k].distance()
                    << " px from its goal";
            if (!misses.empty())
            {
                out << std::defaultfloat << " (goal_tolerance " << validator.scenario().goalTolerance() << " px)";
                return out.str();
            }
            if (plan.status == PlanStatus::Exact)
                return "";
            out << "its status is " << toString(plan.status);
            if (!plan.message.empty())
                out << " (" << plan.message << ")";
            return out.str();
        }
    }  // namespace

    int runValidateCommand(const std::vector<std::string> &args)
    {
        CommandLine line("twinmcs validate SCENARIO PLAN.json",
                         "Checks the plan against the scenario at every instant, not only at waypoints, and prints\n"
                         "each violation found. Exit status: 0 valid (a valid plan that does not reach the goal is\n"
                         "said so, and still exits 0), 1 invalid, 2 bad command line or unreadable input.");
        std::string scenarioPath, planPath;
        line.operand("SCENARIO", scenarioPath, "scenario file (YAML or JSON); - reads standard input");
        line.operand("PLAN.json", planPath, "plan file, FIFO or /dev/fd/N; - reads standard input");
        try
        {
            if (!line.parse(args))
                return kExitOk;
            checkOneStandardInput({{"SCENARIO", scenarioPath}, {"PLAN.json", planPath}});
        }
        catch (const boost::program_options::error &e)
        {
            std::cerr << "twinmcs validate: " << e.what() << "\n";
            return kExitUsage;
        }
        try
        {
            const Scenario scenario = readScenarioInput(scenarioPath);
            const Plan plan = readPlanInput(planPath);
            const PlanValidator validator(scenario);
            const std::vector<Violation> violations = validator.validate(plan);
            const std::string name = inputName(planPath);
            for (const Violation &v : violations)
                std::cout << name << ": " << v.what << "\n";
            if (!violations.empty())
                return kExitFailure;
            const std::string shortfall = goalShortfall(validator, plan);
            if (shortfall.empty())
                std::cout << name << ": valid\n";
            else
                std::cout << name << ": valid, but does not reach the goal: " << shortfall << "\n";
            return kExitOk;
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
