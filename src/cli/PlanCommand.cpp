// SPDX-License-Identifier: BSD-3-Clause
#include "CommandIo.h"
#include "CommandLine.h"
#include "Commands.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/model/ModelError.h>
#include <twinmcs/planners/ScenarioPlanner.h>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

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

        std::string text(double value)
        {
            std::ostringstream out;
            out << value;
            return out.str();
        }
    }  // namespace

    int runPlanCommand(const std::vector<std::string> &args)
    {
        CommandLine line("twinmcs plan SCENARIO --planner NAME [options]",
                         "Plans every pair of SCENARIO with planner NAME and writes the plan file (JSON).\n"
                         "Exit status: 0 exact, 3 approximate or timeout, 4 invalid start or goal, 2 bad command\n"
                         "line or scenario, 1 any other failure.");
        std::string scenarioPath, plannerName, outPath, seed, iterations;
        std::vector<std::string> params;
        PlanRequest request;
        line.operand("SCENARIO", scenarioPath, "scenario file (YAML or JSON); - reads standard input");
        line.options()("planner", po::value(&plannerName)->required()->value_name("NAME"),
                       "planner name, in any letter case (see 'twinmcs planners')")(
            "seed", po::value(&seed)->default_value("1")->value_name("N"),
            "random seed, 0 to 2^63-1: the same seed gives the same plan")(
            "time-limit", po::value(&request.timeLimit)->default_value(10.0)->value_name("S"),
            "bound on planning, s")(
            "out", po::value(&outPath)->value_name("PLAN.json"),
            "plan file to write; - or no --out: standard output")(
            "param", po::value(&params)->composing()->value_name("KEY=VALUE"),
            "set a declared planner parameter (repeatable)")(
            "no-simplify", "do not simplify the path of non-optimising planners")(
            "iterations", po::value(&iterations)->default_value("0")->value_name("N"),
            "also stop after N planner iterations (0: no such bound); makes anytime planners reproducible")(
            "verbose", "show OMPL's informational messages");
        try
        {
            if (!line.parse(args))
                return kExitOk;
            request.seed = nonNegativeInteger("seed", seed);
            request.maxIterations = nonNegativeInteger("iterations", iterations);
            if (!(std::isfinite(request.timeLimit) && request.timeLimit > 0.0))
                throw po::error("--time-limit must be positive, got " + text(request.timeLimit));
            for (const std::string &p : params)
            {
                const auto eq = p.find('=');
                if (eq == std::string::npos || eq == 0)
                    throw po::error("--param needs KEY=VALUE, got '" + p + "'");
                request.params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
            }
            if (line.given("out") && outPath != kStandardStream)
                checkOutputPath("out", outPath);
        }
        catch (const po::error &e)
        {
            std::cerr << "twinmcs plan: " << e.what() << "\n";
            return kExitUsage;
        }
        request.planner = plannerName;
        request.simplify = line.values().count("no-simplify") == 0;
        ompl::msg::setLogLevel(line.values().count("verbose") ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);

        Plan plan;
        try
        {
            const Scenario scenario = readScenarioInput(scenarioPath);
            plan = planScenario(scenario, request);
        }
        catch (const ScenarioError &e)
        {
            std::cerr << "twinmcs plan: " << e.what() << "\n";
            return kExitUsage;
        }
        catch (const ModelError &e)
        {
            // A scenario whose obstacles the collision model cannot take: bad input.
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
            if (outPath.empty() || outPath == kStandardStream)
            {
                if (!writeStandardOutput(writePlanJson(plan) + "\n"))
                    throw ompl::Exception(std::string(kStdoutName) + ": cannot write");
            }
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
