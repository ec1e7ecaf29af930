// SPDX-License-Identifier: BSD-3-Clause
// Every step-wise planner, guided (the default goal term, habitat and recovery), plans every solvable world of
// scenarios/worlds/ exactly, and PlanValidator (the independent checker behind `twinmcs validate`) accepts the
// plan; on the sealed goal each one ends with an approximate solution or a timeout, after few steps. The
// sweep over all planners is labelled "long" and left out of the sanitizer suite, which runs
// twin_mcs_on_every_world instead (labelled "sanitizer", and left out of the normal suite).
#define BOOST_TEST_MODULE guided_worlds
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>
#include <string>
#include <vector>

using namespace twinmcs;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Seeded
    {
        Seeded()
        {
            ompl::RNG::setSeed(4242);
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        }
    };
    const Seeded seeded;

    const std::vector<std::string> kPlanners = {"twin-mcs", "cs", "icfa", "abco", "sda"};
    const std::vector<std::string> kOnePairWorlds = {
        "field-50-q1",  "field-50-q2",  "field-50-q3", "field-75-q1", "field-75-q2", "field-75-q3",  "field-100-q1",
        "field-100-q2", "field-100-q3", "cup-1pair",   "utrap-1pair", "maze-44",     "door-narrow"};
    const std::vector<std::string> kTwoPairWorlds = {"cup-2pairs", "utrap-2pairs", "door-swap-2pairs", "parked-2pairs"};

    /** Plans `world` with `planners`; exact plans are validated. */
    void planWith(const std::vector<std::string> &planners, const std::string &world, bool solvable)
    {
        const std::string file = "scenarios/worlds/" + world + ".yaml";
        // One setup for all planners: they share its world, so the guides are built once (GuideCache).
        const ScenarioSetup setup(loadScenario(file));
        const PlanValidator validator(setup.scenario());
        for (const std::string &name : planners)
        {
            const std::string what = name + " on " + world;
            const ob::PlannerPtr planner = PlannerRegistry::builtIn().find(name).make(setup.spaceInformation());
            const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
            planner->setProblemDefinition(pdef);
            // A bound far above what they need: they stop by themselves, so the outcome does not depend on it.
            const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(120.0));
            const auto *stepwise = dynamic_cast<const StepwisePlanner *>(planner.get());
            BOOST_TEST_REQUIRE(stepwise != nullptr, what);
            BOOST_TEST_MESSAGE(what << ": " << status.asString() << " after " << stepwise->getStepCount() << " steps, "
                                    << stepwise->getRecoveryCount() << " recoveries, " << stepwise->getBridgeCount()
                                    << " bridges, guides " << stepwise->getGuideSeconds() << " s");
            if (!solvable)
            {
                BOOST_TEST((status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::TIMEOUT),
                           what << ": " << status.asString());
                // Promptly: one bridge, not a thousand steps of wandering.
                BOOST_TEST(stepwise->getStepCount() < 100u, what);
                BOOST_TEST(stepwise->getBridgeCount() <= 1u, what);
                continue;
            }
            BOOST_TEST((status == ob::PlannerStatus::EXACT_SOLUTION), what << ": " << status.asString());
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
                continue;
            const auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
            const Plan plan = setup.makePlan(*path, name, 4242, 0.0);
            BOOST_TEST((plan.status == PlanStatus::Exact), what);
            for (const Violation &v : validator.validate(plan))
                BOOST_TEST(false, what << ": " << v.what);
        }
    }
}  // namespace

BOOST_AUTO_TEST_CASE(one_pair_worlds)
{
    for (const std::string &world : kOnePairWorlds)
        planWith(kPlanners, world, true);
}

BOOST_AUTO_TEST_CASE(two_pair_worlds)
{
    for (const std::string &world : kTwoPairWorlds)
        planWith(kPlanners, world, true);
}

BOOST_AUTO_TEST_CASE(sealed_goal_ends_promptly)
{
    planWith(kPlanners, "sealed-goal", false);
}

// The sanitizer suite's share of the sweep (scripts/test-asan.sh): Twin-MCS alone on every world, which takes
// every path of the guide, the carrot, the recovery and the bridge at a fifth of the cost.
BOOST_AUTO_TEST_CASE(twin_mcs_on_every_world)
{
    for (const std::string &world : kOnePairWorlds)
        planWith({"twin-mcs"}, world, true);
    for (const std::string &world : kTwoPairWorlds)
        planWith({"twin-mcs"}, world, true);
    planWith({"twin-mcs"}, "sealed-goal", false);
}
