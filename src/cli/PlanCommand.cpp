// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"
#include "Commands.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioPlanner.h>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <boost/program_options.hpp>

#include <iostream>

namespace twinmcs
{
    namespace po = boost::program_options;

    namespace
    {
        int exitCodeOf(PlanStatus status)
        {
            switch (status)
            {
                case PlanStatus::Exact:
                    return kExitOk;
                case PlanStatus::Approximate:
                case PlanStatus::Timeout:
                    return kExitApproximate;
                case PlanStatus::InvalidStart:
                case PlanStatus::InvalidGoal:
                    return kExitInvalidEndpoint;
                case PlanStatus::Error:
                    break;
            }
            return kExitFailure;
        }
    }  // namespace

    int runPlanCommand(const std::vector<std::string> &args)
    {
        po::options_description options("twinmcs plan SCENARIO --planner NAME [options]");
        std::string scenarioPath, plannerName, outPath;
        std::vector<std::string> params;
        PlanRequest request;
        options.add_options()("help,h", "show this help")(
            "planner", po::value(&plannerName)->required(), "planner name (see 'twinmcs planners')")(
            "seed", po::value(&request.seed)->default_value(1), "random seed: the same seed gives the same plan")(
            "time-limit", po::value(&request.timeLimit)->default_value(10.0), "bound on planning, s")(
            "out", po::value(&outPath), "plan file to write (standard output without it)")(
            "param", po::value(&params)->composing(), "KEY=VALUE: set a declared planner parameter (repeatable)")(
            "no-simplify", "do not simplify the path of non-optimising planners")(
            "iterations", po::value(&request.maxIterations)->default_value(0),
            "also stop after N planner iterations (0: no such bound); makes anytime planners reproducible")(
            "verbose", "show OMPL's informational messages");
        po::variables_map vm;
        try
        {
            if (!parseScenarioCommand(args, options, scenarioPath, vm))
                return kExitOk;
            if (!(request.timeLimit > 0.0))
                throw po::error("--time-limit must be positive, got " + std::to_string(request.timeLimit));
            for (const std::string &p : params)
            {
                const auto eq = p.find('=');
                if (eq == std::string::npos || eq == 0)
                    throw po::error("--param needs KEY=VALUE, got '" + p + "'");
                request.params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
            }
        }
        catch (const po::error &e)
        {
            std::cerr << "twinmcs plan: " << e.what() << "\n";
            return kExitUsage;
        }
        request.planner = plannerName;
        request.simplify = vm.count("no-simplify") == 0;
        ompl::msg::setLogLevel(vm.count("verbose") ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);

        Plan plan;
        try
        {
            const Scenario scenario = loadScenario(scenarioPath);
            plan = planScenario(scenario, request);
        }
        catch (const ScenarioError &e)
        {
            std::cerr << "twinmcs plan: " << e.what() << "\n";
            return kExitUsage;
        }
        catch (const ompl::Exception &e)
        {
            // Unknown planner or parameter, or a value the planner refuses: a bad command line.
            std::cerr << "twinmcs plan: " << e.what() << "\n";
            return kExitUsage;
        }
        try
        {
            if (outPath.empty())
                std::cout << writePlanJson(plan) << "\n";
            else
                writePlanFile(plan, outPath);
        }
        catch (const std::exception &e)
        {
            std::cerr << "twinmcs plan: cannot write the plan: " << e.what() << "\n";
            return kExitFailure;
        }
        if (!plan.message.empty())
            std::cerr << "twinmcs plan: " << toString(plan.status) << ": " << plan.message << "\n";
        return exitCodeOf(plan.status);
    }
}  // namespace twinmcs
