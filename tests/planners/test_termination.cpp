// SPDX-License-Identifier: BSD-3-Clause
// Deterministic termination: every registered planner stops promptly once its termination condition fires,
// measured in validity checks, not in seconds. The condition fires after a fixed number K of checks (state
// checks, clearance queries and motion checks, counted by decorators on the space information; or after a
// fixed number of its own evaluations, for planners that iterate without checking), on narrow-gap.yaml and on
// narrow-gap with its gap closed, where no planner can finish. The checks made beyond K, or after the
// condition fired, are the planner's overrun. Nothing here depends on the clock.
#define BOOST_TEST_MODULE termination
#include <boost/test/unit_test.hpp>

#include "CheckBudget.h"

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/PrioritizedPlanner.h>
#include <twinmcs/planners/RejectionPathLengthObjective.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/CertifiedMotionValidator.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    namespace
    {
        using namespace test_budget;

        /** Checks after which the termination condition fires. */
        constexpr unsigned long kBudget = 2000;
        /**
         * Evaluations of the condition (about one per planner iteration) after which it fires too, whichever
         * comes first: a lazy planner may iterate without checking validity (Lazy PRM* keeps growing its
         * roadmap unchecked once it has a path, each iteration a search of the whole roadmap), and this bounds
         * it deterministically as well. Most planners evaluate the condition at most once per check, so for
         * them the check budget is what fires.
         */
        constexpr unsigned long kEvaluationBudget = 10000;
        /**
         * Most checks a planner may make beyond kBudget (whether or not it has asked the condition since the
         * count passed it): the worst measured is 95 (BIT*, finishing a batch of edges between two of its
         * polls), 14 for PRM*, at most 9 for the others (docs/reliability.md); about twice the worst.
         */
        constexpr unsigned long kMaxBeyondBudget = 200;
        /**
         * Most checks a single-threaded planner may make after its condition first returned true: the worst
         * measured is 1 (the step-wise planners finish the motion check of the step they are in).
         */
        constexpr unsigned long kMaxAfterFired = 2;
        /**
         * As kMaxAfterFired, for a planner that checks from more than one thread (PRM, PRM*): the thread that
         * did not see the condition fire may finish its iteration, one sample and its connection attempts to
         * the k nearest roadmap vertices (k about 30 at these roadmap sizes). Measured: 0.
         */
        constexpr unsigned long kMaxAfterFiredMultithreaded = 40;
        /**
         * A wall-clock backstop (s), only so that a planner that stops checking validity fails this test
         * instead of hanging it; it is never what a passing run stops on.
         */
        constexpr double kBackstopSeconds = 60.0;

        struct Seeded
        {
            Seeded()
            {
                ompl::RNG::setSeed(4242);
                ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            }
        };
        const Seeded seeded;

        /** One planner's run: its status and checks. */
        struct RunOutcome
        {
            std::string planner;
            std::string status;
            bool exact{false};
            unsigned long checks{0};
            unsigned long evaluations{0};
            bool fired{false};
            bool firedOnEvaluations{false};
            /** Checks made after the condition first returned true (0 if it never did). */
            unsigned long afterFired{0};
            /**
             * Checks made beyond kBudget: when the check budget fired, afterFired plus those the planner made
             * before it next asked the condition.
             */
            unsigned long overrun{0};
            /** Wall time of solve(), s: reported, never asserted. */
            double seconds{0.0};
        };

        bool properStatus(const ompl::base::PlannerStatus &status)
        {
            const auto type = status.operator ompl::base::PlannerStatus::StatusType();
            return type == ompl::base::PlannerStatus::TIMEOUT ||
                   type == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION ||
                   type == ompl::base::PlannerStatus::EXACT_SOLUTION;
        }

        /** Plans `scenario` with the planner on a fresh setup under the check budget, as planScenario would. */
        RunOutcome runWithBudget(const Scenario &scenario, const PlannerInfo &info)
        {
            RunOutcome outcome;
            outcome.planner = info.name;
            // ST-RRT* plans in space-time only: it gets the space-time space of the static world.
            const ScenarioSetup setup(scenario, {}, info.name == "strrtstar");
            auto counter = std::make_shared<CheckCounter>();
            installCounters(setup, counter);
            const ompl::base::SpaceInformationPtr &si = setup.spaceInformation();

            ompl::time::point started = ompl::time::now();
            bool multithreaded = false;
            try
            {
                ompl::base::PlannerPtr planner = info.make(si);
                multithreaded = planner->getSpecs().multithreaded;
                ompl::base::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
                auto objective = std::make_shared<RejectionPathLengthObjective>(si);
                if (!info.optimizing)
                    objective->setCostThreshold(objective->infiniteCost());
                pdef->setOptimizationObjective(objective);
                planner->setProblemDefinition(pdef);
                // Prioritised planning plans the scenario pair by pair (planScenario on each, with its own setup,
                // whose checks are not counted here): it stops on the condition's own evaluations, passed on to
                // every pair's planner, with no time limit of its own.
                if (auto *prioritized = dynamic_cast<PrioritizedPlanner *>(planner.get()))
                {
                    PlanRequest request;
                    request.planner = info.name;
                    request.timeLimit = 1e6;
                    prioritized->setScenario(scenario, request);
                }
                planner->setup();
                counter->checks.store(0);
                started = ompl::time::now();
                const ompl::base::PlannerStatus status =
                    planner->solve(checkBudget(counter, {kBudget, kEvaluationBudget, kBackstopSeconds}));
                outcome.status = status.asString();
                outcome.exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
                BOOST_CHECK_MESSAGE(properStatus(status), info.name << " returned " << outcome.status);
            }
            catch (const std::exception &e)
            {
                outcome.status = "threw";
                BOOST_ERROR(info.name << " threw: " << e.what());
            }
            outcome.seconds = ompl::time::seconds(ompl::time::now() - started);
            outcome.checks = counter->checks.load();
            outcome.evaluations = counter->evaluations.load();
            outcome.fired = counter->fired.load();
            outcome.firedOnEvaluations = counter->firedOnEvaluations.load();
            outcome.afterFired = outcome.fired ? outcome.checks - counter->firedAt.load() : 0;
            outcome.overrun = outcome.checks > kBudget ? outcome.checks - kBudget : 0;
            BOOST_CHECK_MESSAGE(!counter->backstopFired.load(),
                                info.name << " was stopped by the " << kBackstopSeconds
                                          << " s backstop, not by its check budget, after " << outcome.checks
                                          << " checks");
            BOOST_CHECK_MESSAGE(outcome.overrun <= kMaxBeyondBudget,
                                info.name << " made " << outcome.overrun << " checks beyond its budget of "
                                          << kBudget << " (at most " << kMaxBeyondBudget << " allowed)");
            const unsigned long afterFiredLimit = multithreaded ? kMaxAfterFiredMultithreaded : kMaxAfterFired;
            BOOST_CHECK_MESSAGE(outcome.afterFired <= afterFiredLimit,
                                info.name << " made " << outcome.afterFired << " checks after its condition fired "
                                          << "(at most " << afterFiredLimit << " allowed)");
            return outcome;
        }

        /**
         * Runs every built-in planner (none is excluded) on `scenario` and reports the overruns. If
         * `mustFire`, the world cannot be solved: no planner may claim an exact solution, and the condition must
         * have stopped every planner (none may return before it fires).
         */
        void everyPlannerStops(const Scenario &scenario, bool mustFire)
        {
            std::vector<RunOutcome> outcomes;
            for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
            {
                BOOST_TEST_CONTEXT("planner " << info.name << " on " << scenario.name())
                {
                    outcomes.push_back(runWithBudget(scenario, info));
                    const RunOutcome &o = outcomes.back();
                    if (mustFire)
                    {
                        BOOST_CHECK_MESSAGE(!o.exact, info.name << " solved a sealed world");
                        BOOST_CHECK_MESSAGE(o.fired, info.name << " returned before its condition fired, so this "
                                                                  "world no longer tests its termination");
                    }
                }
            }
            std::string table = scenario.name() + ": planner | status | checks | condition evaluations | fired on | "
                                                  "checks beyond the budget | of them after firing | solve s\n";
            for (const RunOutcome &o : outcomes)
            {
                const std::string firedOn = !o.fired ? "not fired" : o.firedOnEvaluations ? "evaluations" : "checks";
                std::ostringstream line;
                line << "  " << o.planner << " | " << o.status << " | " << o.checks << " | " << o.evaluations << " | "
                     << firedOn << " | " << o.overrun << " | " << o.afterFired << " | " << std::fixed
                     << std::setprecision(2) << o.seconds << "\n";
                table += line.str();
            }
            BOOST_TEST_MESSAGE(table);
        }

        /** narrow-gap with its gap closed: one wall across the whole height, so no plan exists. */
        Scenario sealedNarrowGap()
        {
            const Scenario open = loadScenario("scenarios/narrow-gap.yaml");
            const WorldBounds &b = open.bounds();
            std::vector<Obstacle> wall{Obstacle::rectangle(Vec2(275.0, 0.5 * (b.ymin() + b.ymax())),
                                                           Vec2(20.0, b.height()), 0.0)};
            return Scenario("narrow-gap-sealed", b, open.robot(), open.stick(), open.goalTolerance(), wall,
                            open.pairs());
        }
    }  // namespace

    BOOST_AUTO_TEST_CASE(everyPlannerStopsPromptlyOnTheNarrowGap)
    {
        everyPlannerStops(loadScenario("scenarios/narrow-gap.yaml"), false);
    }

    BOOST_AUTO_TEST_CASE(everyPlannerStopsPromptlyInASealedWorld)
    {
        everyPlannerStops(sealedNarrowGap(), true);
    }
}  // namespace twinmcs
