// SPDX-License-Identifier: BSD-3-Clause
// Writes the shipped worlds (shippedWorldRequests() of src/worlds, docs/scenarios.md, "Generated worlds") into
// a directory, one YAML file each, as `twinmcs generate` writes them:
//   build/tools/twinmcs_make_worlds [--no-check] OUT_DIR
// Unless --no-check is given, every world is checked first, and nothing is written (exit 1) if a check fails:
// - its file text loads through parseScenario and writes back to the same text (the file obeys the format
//   and holds exactly the generated numbers);
// - every start and goal state is valid for ScenarioSetup's space information, at least 3 px clear;
// - every world but the unsolvable one gets an exact plan from planScenario with rrtconnect, seed 1, 20 s,
//   which PlanValidator accepts. Each plan runs in a child process of its own, so that OMPL is seeded
//   before its first random generator exists, as in `twinmcs plan --planner rrtconnect --seed 1`.
// Exit 0 when written, 1 when a check or a write fails, 2 for a bad command line.
#include <twinmcs/files/AtomicFile.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/io/ScenarioWriter.h>
#include <twinmcs/planners/ScenarioPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/PlanValidator.h>
#include <twinmcs/worlds/WorldGenerator.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace twinmcs
{
    namespace
    {
        constexpr const char *kProgram = "twinmcs_make_worlds";
        /** Least clearance of every start and goal, px. */
        constexpr double kMinClearance = 3.0;
        constexpr double kPlanTimeLimit = 20.0;

        /** What a planning child reports through its pipe. */
        struct PlanOutcome
        {
            /** A PlanStatus, or -1 if planning threw. */
            int status{-1};
            double planningTime{0.0};
            /** 1 if PlanValidator accepted the plan. */
            int validated{0};
        };

        /** planScenario with rrtconnect, seed 1, in a child process (see the file comment). */
        PlanOutcome planInChild(const Scenario &scenario)
        {
            int fds[2];
            if (pipe(fds) != 0)
                return {};
            std::cout.flush();
            std::cerr.flush();
            const pid_t pid = fork();
            if (pid < 0)
            {
                close(fds[0]);
                close(fds[1]);
                return {};
            }
            if (pid == 0)
            {
                close(fds[0]);
                PlanOutcome outcome;
                try
                {
                    PlanRequest request;
                    request.planner = "rrtconnect";
                    request.seed = 1;
                    request.timeLimit = kPlanTimeLimit;
                    const Plan plan = planScenario(scenario, request);
                    outcome.status = static_cast<int>(plan.status);
                    outcome.planningTime = plan.planningTime;
                    if (plan.status == PlanStatus::Exact)
                        outcome.validated = PlanValidator(scenario).validate(plan).empty() ? 1 : 0;
                }
                catch (const std::exception &e)
                {
                    std::cerr << kProgram << ": planning " << scenario.name() << ": " << e.what() << "\n";
                }
                const bool sent = write(fds[1], &outcome, sizeof outcome) == static_cast<ssize_t>(sizeof outcome);
                _exit(sent ? 0 : 1);
            }
            close(fds[1]);
            PlanOutcome outcome;
            const ssize_t got = read(fds[0], &outcome, sizeof outcome);
            close(fds[0]);
            int childStatus = 0;
            waitpid(pid, &childStatus, 0);
            if (got != static_cast<ssize_t>(sizeof outcome) || !WIFEXITED(childStatus) || WEXITSTATUS(childStatus) != 0)
                return {};
            return outcome;
        }

        /** Checks the start and goal of `scenario`; appends the report to `line`; false if one fails. */
        bool checkEndpoints(const Scenario &scenario, std::string &line)
        {
            const ScenarioSetup setup(scenario);
            const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();
            bool good = true;
            for (const bool start : {true, false})
            {
                const ompl::base::ScopedState<> state = start ? setup.startState() : setup.goalState();
                const double clearance = si->getStateValidityChecker()->clearance(state.get());
                const bool valid = si->isValid(state.get());
                char text[96];
                std::snprintf(text, sizeof text, "%s %s (clearance %.2f px)", start ? "start" : "goal",
                              valid ? "valid" : "INVALID", clearance);
                line += std::string(start ? "" : ", ") + text;
                if (!valid)
                {
                    line += ": " + setup.describeInvalidEndpoint(start);
                    good = false;
                }
                else if (clearance < kMinClearance)
                {
                    line += " below 3 px";
                    good = false;
                }
            }
            return good;
        }

        int run(int argc, char **argv)
        {
            bool check = true;
            std::vector<std::string> operands;
            for (int k = 1; k < argc; ++k)
            {
                const std::string arg = argv[k];
                if (arg == "--no-check")
                    check = false;
                else if (!arg.empty() && arg.front() == '-')
                {
                    std::cerr << kProgram << ": unknown option " << arg << "\n";
                    operands.clear();
                    break;
                }
                else
                    operands.push_back(arg);
            }
            if (operands.size() != 1)
            {
                std::cerr << "usage: " << kProgram << " [--no-check] OUT_DIR\n";
                return 2;
            }
            const std::filesystem::path outDir = operands.front();
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

            std::vector<GeneratedWorld> worlds;
            std::vector<std::string> texts;
            for (const WorldRequest &request : shippedWorldRequests())
            {
                worlds.push_back(generateWorld(request));
                texts.push_back(worldFileText(worlds.back(), generateCommand(request)));
            }

            bool good = true;
            if (check)
            {
                // Loads first (no OMPL involved), then the plans, each in a fresh child, then the start and
                // goal checks, whose OMPL objects the children must not inherit.
                std::vector<Scenario> loaded;
                for (std::size_t k = 0; k < worlds.size(); ++k)
                {
                    loaded.push_back(parseScenario(texts[k], worlds[k].fileName));
                    if (writeScenarioYaml(loaded.back()) != writeScenarioYaml(worlds[k].scenario))
                    {
                        std::cerr << kProgram << ": " << worlds[k].fileName << " does not read back the same\n";
                        return 1;
                    }
                }
                std::vector<std::string> planReports(worlds.size(), "unsolvable by construction, not planned");
                for (std::size_t k = 0; k < worlds.size(); ++k)
                {
                    if (!worlds[k].solvable)
                        continue;
                    std::cerr << kProgram << ": planning " << worlds[k].fileName << "\n";
                    const PlanOutcome outcome = planInChild(loaded[k]);
                    char text[128];
                    std::snprintf(text, sizeof text, "rrtconnect (seed 1): %s in %.2f s, %s",
                                  outcome.status < 0 ? "ERROR" : toString(static_cast<PlanStatus>(outcome.status)),
                                  outcome.planningTime, outcome.validated ? "validated" : "NOT VALIDATED");
                    planReports[k] = text;
                    good = good && outcome.status == static_cast<int>(PlanStatus::Exact) && outcome.validated;
                }
                for (std::size_t k = 0; k < worlds.size(); ++k)
                {
                    std::string line = worlds[k].fileName + ": loads; ";
                    good = checkEndpoints(loaded[k], line) && good;
                    std::cout << line << "; " << planReports[k] << "\n";
                }
                if (!good)
                {
                    std::cerr << kProgram << ": a check failed; nothing written\n";
                    return 1;
                }
            }

            std::filesystem::create_directories(outDir);
            for (std::size_t k = 0; k < worlds.size(); ++k)
                writeFileAtomically((outDir / worlds[k].fileName).string(), texts[k], kProgram);
            std::cout << "wrote " << worlds.size() << " worlds to " << outDir.string() << "\n";
            return 0;
        }
    }  // namespace
}  // namespace twinmcs

int main(int argc, char **argv)
{
    try
    {
        return twinmcs::run(argc, argv);
    }
    catch (const std::exception &e)
    {
        std::cerr << twinmcs::kProgram << ": " << e.what() << "\n";
        return 1;
    }
}
