// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/model/Version.h>
#include <twinmcs/planners/PlanSeeding.h>
#include <twinmcs/planners/PrioritizedPlanner.h>
#include <twinmcs/planners/RejectionPathLengthObjective.h>
#include <twinmcs/planners/ScenarioPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/StepwisePlanner.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Exception.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <optional>

namespace twinmcs
{
    namespace
    {
        Plan failedPlan(const Scenario &scenario, const PlanRequest &request, PlanStatus status, std::string message)
        {
            Plan plan;
            plan.version = version();
            plan.scenario = scenario.name();
            plan.planner = request.planner;
            plan.seed = request.seed;
            plan.status = status;
            plan.message = std::move(message);
            return plan;
        }

        std::uint_fast32_t omplSeed(std::uint64_t seed)
        {
            const auto folded = static_cast<std::uint_fast32_t>(seed ^ (seed >> 32));
            return folded == 0 ? 0x5eed : folded;
        }

        PlanStatus statusOf(const ompl::base::PlannerStatus &status)
        {
            switch (status.operator ompl::base::PlannerStatus::StatusType())
            {
                case ompl::base::PlannerStatus::EXACT_SOLUTION:
                    return PlanStatus::Exact;
                case ompl::base::PlannerStatus::APPROXIMATE_SOLUTION:
                    return PlanStatus::Approximate;
                case ompl::base::PlannerStatus::TIMEOUT:
                    return PlanStatus::Timeout;
                case ompl::base::PlannerStatus::INVALID_START:
                    return PlanStatus::InvalidStart;
                case ompl::base::PlannerStatus::INVALID_GOAL:
                    return PlanStatus::InvalidGoal;
                default:
                    return PlanStatus::Error;
            }
        }
    }  // namespace

    void applyPlannerParams(ompl::base::Planner &planner, const std::string &name,
                            const std::vector<std::pair<std::string, std::string>> &params)
    {
        ompl::base::ParamSet &declared = planner.params();
        for (const auto &[key, value] : params)
        {
            if (!declared.hasParam(key))
            {
                std::vector<std::string> names;
                declared.getParamNames(names);
                std::string known;
                for (const auto &n : names)
                    known += (known.empty() ? "" : ", ") + n;
                throw ompl::Exception("planner '" + name + "' has no parameter '" + key + "'; its parameters: " + known);
            }
            bool accepted = false;
            std::string why;
            try
            {
                accepted = declared.setParam(key, value);
            }
            catch (const std::exception &e)
            {
                accepted = false;
                why = e.what();
            }
            if (!accepted)
            {
                // The setter's reason if it gave one, without the names of the classes that passed it on
                // ("TwinMCS: nests = 0 refused: ModifiedCuckooSearch: ..."), and the range the planner suggests.
                const std::string echo = key + " = " + value + " refused: ";
                for (bool stripped = true; stripped;)
                {
                    const auto colon = why.find(": ");
                    stripped = colon != std::string::npos && why.find_first_of(" '=") > colon;
                    if (stripped)
                        why = why.substr(colon + 2);
                    else if (why.rfind(echo, 0) == 0)
                    {
                        why = why.substr(echo.size());
                        stripped = true;
                    }
                }
                const std::string range = declared.getParam(key)->getRangeSuggestion();
                throw ompl::Exception("planner '" + name + "' refused " + key + "=" + value +
                                      (why.empty() ? "" : ": " + why) +
                                      (range.empty() ? "" : " (suggested range " + range + ")"));
            }
        }
    }

    Plan planScenario(const Scenario &scenario, const PlanRequest &request, const PlannerRegistry &registry)
    {
        return planScenario(scenario, request, registry, PlanSurroundings{});
    }

    Plan planScenario(const Scenario &scenario, const PlanRequest &request, const PlannerRegistry &registry,
                      const PlanSurroundings &surroundings)
    {
        if (!std::isfinite(request.timeLimit) || request.timeLimit <= 0.0)
            throw ompl::Exception("the time limit must be finite and positive, got " + std::to_string(request.timeLimit));
        const PlannerInfo &info = registry.find(request.planner);
        // Plans and messages use the registered spelling of the name the user gave.
        PlanRequest named = request;
        named.planner = info.name;
        // Every RNG of the plan takes its seed from the stream of request.seed, whatever runs in other threads.
        PlanSeeding seeding(omplSeed(request.seed));

        const ompl::time::point started = ompl::time::now();
        std::optional<ScenarioSetup> made;
        ompl::base::PlannerPtr planner;
        seeding.run([&] {
            made.emplace(scenario, surroundings.movingPairs, surroundings.spaceTime);
            planner = info.make(made->spaceInformation());
            applyPlannerParams(*planner, named.planner, named.params);
        });
        const ScenarioSetup &setup = *made;
        const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();
        if (setup.timed() && !info.dynamic)
        {
            std::string dynamic;
            for (const PlannerInfo &p : registry.planners())
                if (p.dynamic)
                    dynamic += (dynamic.empty() ? "" : ", ") + p.name;
            return failedPlan(scenario, named, PlanStatus::Error,
                              "scenario '" + scenario.name() + "' has moving obstacles; planner '" + named.planner +
                                  "' plans in static worlds only (dynamic planners: " + dynamic + ")");
        }

        // Checked here, by pair, rather than left to each planner: some OMPL planners only skip an invalid
        // goal sample and would report a timeout.
        if (const std::string why = setup.describeInvalidEndpoint(true); !why.empty())
            return failedPlan(scenario, named, PlanStatus::InvalidStart, why);
        if (const std::string why = setup.describeInvalidEndpoint(false); !why.empty())
            return failedPlan(scenario, named, PlanStatus::InvalidGoal, why);

        ompl::base::PlannerTerminationCondition ptc = ompl::base::timedPlannerTerminationCondition(request.timeLimit);
        if (request.maxIterations > 0)
        {
            // Counts evaluations of the condition, which planners make once per iteration.
            // Atomic: some planners evaluate the condition from a second thread too (OMPL's PRM looks for a
            // solution in one); their count then depends on timing, so the budget does not make them reproducible.
            auto calls = std::make_shared<std::atomic<unsigned long>>(0);
            const unsigned long budget = request.maxIterations;
            ptc = ompl::base::plannerOrTerminationCondition(
                ptc, ompl::base::PlannerTerminationCondition([calls, budget] { return ++*calls > budget; }));
        }
        if (surroundings.stop)
            ptc = ompl::base::plannerOrTerminationCondition(ptc, ompl::base::PlannerTerminationCondition(surroundings.stop));

        // Prioritised planning plans pair by pair, each through planScenario again.
        if (auto *prioritized = dynamic_cast<PrioritizedPlanner *>(planner.get()))
        {
            seeding.run([&] { planner->setProblemDefinition(setup.makeProblemDefinition()); });
            prioritized->setScenario(scenario, named, registry);
            prioritized->solve(ptc);
            Plan plan = prioritized->plan();
            plan.planningTime = ompl::time::seconds(ompl::time::now() - started);
            return plan;
        }

        ompl::base::ProblemDefinitionPtr pdef;
        // The times of the first exact path and of the last better one, for planners that report them (RRT*, the
        // step-wise planners' anytime improvement); others have one exact path, when solve() returns.
        std::optional<double> firstExact, lastExact;
        seeding.run([&] {
            pdef = setup.makeProblemDefinition();
            auto objective = std::make_shared<RejectionPathLengthObjective>(si);
            // A non-optimising planner stops at its first path (PRM would otherwise roadmap until the time limit);
            // an optimising one keeps improving until its budget ends, and a step-wise planner with its anytime
            // improvement improves its own path until that converges.
            const auto *stepwise = dynamic_cast<const StepwisePlanner *>(planner.get());
            if ((!info.optimizing || surroundings.firstSolution) && !(stepwise != nullptr && stepwise->getAnytime()))
                objective->setCostThreshold(objective->infiniteCost());
            pdef->setOptimizationObjective(objective);
            pdef->setIntermediateSolutionCallback([&](const ompl::base::Planner *,
                                                      const std::vector<const ompl::base::State *> &,
                                                      const ompl::base::Cost &) {
                const double t = ompl::time::seconds(ompl::time::now() - started);
                if (!firstExact)
                    firstExact = t;
                lastExact = t;
            });
            planner->setProblemDefinition(pdef);
            planner->setup();
        });

        const ompl::base::PlannerStatus solved = planner->solve(ptc);
        const double solvedAt = ompl::time::seconds(ompl::time::now() - started);

        Plan plan = failedPlan(scenario, named, statusOf(solved), "");
        const bool hasPath = (plan.status == PlanStatus::Exact || plan.status == PlanStatus::Approximate) &&
                             pdef->getSolutionPath() != nullptr;
        if (!hasPath)
        {
            if (plan.status == PlanStatus::Exact || plan.status == PlanStatus::Approximate)
                plan.status = PlanStatus::Error;
            plan.message = std::string("planner '") + named.planner + "' returned " + solved.asString();
        }
        else
        {
            auto &path = static_cast<ompl::geometric::PathGeometric &>(*pdef->getSolutionPath());
            if (request.simplify && info.simplify && !info.optimizing)
            {
                ompl::geometric::PathGeometric simplified(path);
                const double left = request.timeLimit - ompl::time::seconds(ompl::time::now() - started);
                std::optional<ompl::geometric::PathSimplifier> simplifier;
                seeding.run([&] { simplifier.emplace(si, pdef->getGoal()); });
                simplifier->simplify(simplified, std::max(left, 0.0));
                // Every segment is certified again; a simplification that fails the check is not used.
                if (simplified.check())
                {
                    path = simplified;
                    lastExact = ompl::time::seconds(ompl::time::now() - started);
                }
            }
            // Exact only if the planner says so and the path's end really reaches the goal.
            const bool approximate = plan.status == PlanStatus::Approximate;
            plan = setup.makePlan(path, named.planner, request.seed, 0.0);
            if (approximate)
                plan.status = PlanStatus::Approximate;
        }
        plan.planningTime = ompl::time::seconds(ompl::time::now() - started);
        // Every pair's metrics carry the times of the first exact path and of the final one (joint planning).
        if (plan.status == PlanStatus::Exact)
            for (auto &[pair, figures] : plan.metrics)
            {
                figures["first_exact_time"] = firstExact.value_or(solvedAt);
                figures["final_time"] = std::max(lastExact.value_or(solvedAt), firstExact.value_or(solvedAt));
            }
        // Planners that count fitness evaluations (the step-wise ones) report them with every pair's metrics
        // (joint planning: the same count for each pair).
        const auto &progress = planner->getPlannerProgressProperties();
        if (const auto it = progress.find("fitness evaluations INTEGER"); it != progress.end() && hasPath)
            for (auto &[pair, figures] : plan.metrics)
                figures["fitness_evaluations"] = std::stod(it->second());
        return plan;
    }
}  // namespace twinmcs
