// SPDX-License-Identifier: BSD-3-Clause
// An OMPL user's benchmark: ompl::tools::Benchmark run directly on a paper scenario with Twin-MCS, the
// paper's competitors (CS, ICFA, ABCO, SDA) and OMPL's RRT-Connect, RRT and KPIECE, on twinmcs's state
// space, exact checker and certified motion validator. Every run also records the paper's figures per pair
// (steps, turns, path length, Eq. 16 performance) as run properties, and the log is written for
// ompl_benchmark_statistics (and so Planner Arena):
//   example_compare_planners [--scenario SCENARIO.yaml] [--runs N] [--time-limit S] [--out OUT.log]
//   (or the same four in that order; --help for the options)
//   ompl_benchmark_statistics OUT.log -d OUT.db
// Paths are not simplified (Request::simplify = false): the step-wise planners' steps are what the paper
// counts. Debian's OMPL 1.5.2 is built with an empty OMPL_VERSION, so the log's version line is rewritten
// with the version numbers from ompl/config.h (Planner Arena wants one).
#include "ExampleCommandLine.h"

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ArtificialBeeColonyPlanner.h>
#include <twinmcs/planners/CuckooSearchPlanner.h>
#include <twinmcs/planners/ImperialistFireflyPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/ShortestDistancePlanner.h>
#include <twinmcs/planners/TwinMCS.h>

#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** Rewrites an empty "OMPL version" line of an OMPL benchmark log with 1.5.2-style numbers. */
    void writeVersion(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        in.close();
        std::string log = text.str();
        const std::string empty = "OMPL version \n";
        if (log.rfind(empty, 0) == 0)
            log.replace(0, empty.size(), "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                                             std::to_string(OMPL_MINOR_VERSION) + "." +
                                             std::to_string(OMPL_PATCH_VERSION) + "\n");
        std::ofstream(path) << log;
    }
}  // namespace

int main(int argc, char **argv)
{
    namespace ex = twinmcs::examples;
    const std::string name = "example_compare_planners";
    std::string path = "scenarios/paper-static-10.yaml", out = "compare_planners.log";
    long long runCount = 10;
    double timeLimit = 5.0;
    ex::po::options_description options("options");
    options.add_options()("scenario", ex::po::value(&path)->default_value(path)->value_name("FILE"),
                          "scenario file")(
        "runs", ex::po::value(&runCount)->default_value(runCount)->value_name("N"), "runs per planner, 1 to 100000")(
        "time-limit", ex::po::value(&timeLimit)->default_value(timeLimit)->value_name("S"),
        "time limit of each run, s (> 0)")(
        "out", ex::po::value(&out)->default_value(out)->value_name("FILE"), "benchmark log to write");
    ex::po::positional_options_description positional;
    positional.add("scenario", 1).add("runs", 1).add("time-limit", 1).add("out", 1);
    ex::po::variables_map vm;
    if (const auto status = ex::parseExampleCommandLine(
            argc, argv, name,
            "Runs OMPL's Benchmark with Twin-MCS, CS, ICFA, ABCO, SDA, RRT-Connect, RRT and KPIECE on a scenario and\n"
            "writes the log for ompl_benchmark_statistics.",
            options, positional, vm))
        return *status;
    if (runCount < 1 || runCount > 100000)
        return ex::refuse(name, "runs", "must be 1 to 100000, got " + std::to_string(runCount));
    if (!(std::isfinite(timeLimit) && timeLimit > 0.0))
        return ex::refuse(name, "time-limit", "must be positive, got " + ex::text(timeLimit));
    const auto runs = static_cast<unsigned int>(runCount);
    ompl::RNG::setSeed(2016);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const twinmcs::ScenarioSetup setup(twinmcs::loadScenario(path));
        og::SimpleSetup ss(setup.spaceInformation());
        ss.setStartAndGoalStates(setup.startState(), setup.goalState(), setup.scenario().goalTolerance());

        ompl::tools::Benchmark benchmark(ss, "compare_planners " + setup.scenario().name());
        const ob::SpaceInformationPtr &si = ss.getSpaceInformation();
        benchmark.addPlanner(std::make_shared<twinmcs::TwinMCS>(si));
        benchmark.addPlanner(std::make_shared<twinmcs::CuckooSearchPlanner>(si));
        benchmark.addPlanner(std::make_shared<twinmcs::ImperialistFireflyPlanner>(si));
        benchmark.addPlanner(std::make_shared<twinmcs::ArtificialBeeColonyPlanner>(si));
        benchmark.addPlanner(std::make_shared<twinmcs::ShortestDistancePlanner>(si));
        benchmark.addPlanner(std::make_shared<og::RRTConnect>(si));
        benchmark.addPlanner(std::make_shared<og::RRT>(si));
        benchmark.addPlanner(std::make_shared<og::KPIECE1>(si));

        // The paper's figures of every run, per pair, from the plan of the solution path.
        benchmark.setPostRunEvent([&setup](const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run) {
            const ob::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
            if (!pdef->hasSolution())
                return;
            const auto *solution = pdef->getSolutionPath()->as<og::PathGeometric>();
            const twinmcs::Plan plan = setup.makePlan(*solution, planner->getName(), 0, 0.0);
            for (const auto &[pair, figures] : plan.metrics)
            {
                run[pair + " steps INTEGER"] = std::to_string(static_cast<long>(figures.at("steps")));
                run[pair + " turns INTEGER"] = std::to_string(static_cast<long>(figures.at("turns")));
                run[pair + " path length REAL"] = std::to_string(figures.at("path_length"));
                run[pair + " performance REAL"] = std::to_string(figures.at("performance"));
            }
            run["reaches goal BOOLEAN"] = plan.status == twinmcs::PlanStatus::Exact ? "1" : "0";
        });

        ompl::tools::Benchmark::Request request(timeLimit, 4096.0, runs);
        request.displayProgress = false;
        request.saveConsoleOutput = false;
        request.simplify = false;
        benchmark.benchmark(request);
        if (!benchmark.saveResultsToFile(out.c_str()))
        {
            std::cerr << name << ": cannot write " << out << "\n";
            return ex::kExitFailure;
        }
        writeVersion(out);
        std::cout << "wrote " << out << " (" << runs << " runs of 8 planners on " << setup.scenario().name()
                  << "); load it with: ompl_benchmark_statistics " << out << " -d " << out << ".db\n";
        return ex::kExitOk;
    }
    catch (const std::exception &e)
    {
        std::cerr << name << ": " << e.what() << "\n";
        return ex::kExitUsage;
    }
}
