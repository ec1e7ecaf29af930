// SPDX-License-Identifier: BSD-3-Clause
// StepRecovery: pairs that make way for one another (yield) on the two-pair worlds where one pair stands on the
// other's only route; every motion is certified, and the plan it leads to is accepted by PlanValidator (the
// independent checker behind `twinmcs validate`). And the planners that use it.
#define BOOST_TEST_MODULE step_recovery
#include <boost/test/unit_test.hpp>

#include <twinmcs/guide/GuideCache.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/StepRecovery.h>
#include <twinmcs/planners/StepwisePlanner.h>
#include <twinmcs/validity/PairValidityChecker.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

using namespace twinmcs;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Quiet
    {
        Quiet()
        {
            ompl::RNG::setSeed(7);
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        }
    };
    const Quiet quiet;
    constexpr double kStep = 20.0;

    /** A world's setup and a StepRecovery over its pairs' guides. */
    struct Recovering
    {
        explicit Recovering(const std::string &world)
          : setup(loadScenario("scenarios/worlds/" + world + ".yaml")), recovery(setup.spaceInformation(), kStep)
        {
            const auto *checker =
                dynamic_cast<const PairValidityChecker *>(setup.spaceInformation()->getStateValidityChecker().get());
            BOOST_TEST_REQUIRE(checker != nullptr);
            PairStateView::Poses goals;
            setup.view().read(setup.goalState().get(), goals);
            const PairGuideOptions options(0.0, 16, 1u << 18, checker->safetyMargin());
            std::vector<std::shared_ptr<const PairGuide>> guides;
            for (std::size_t k = 0; k < setup.view().pairCount(); ++k)
                guides.push_back(GuideCache::get(setup.world(), goals[k], options));
            recovery.setPairs(&setup.view(), guides, {});
            recovery.setWorld(setup.world(), checker->safetyMargin());
        }
        ~Recovering()
        {
            for (ob::State *s : states)
                setup.spaceInformation()->freeState(s);
        }

        /** The state the path ends at (the start before any step). */
        const ob::State *last() const { return states.empty() ? setup.startState().get() : states.back(); }

        ScenarioSetup setup;
        StepRecovery recovery;
        std::vector<ob::State *> states;
    };

    double robotShift(const PairStateView &view, const ob::State *a, const ob::State *b)
    {
        PairStateView::Poses pa, pb;
        view.read(a, pa);
        view.read(b, pb);
        double most = 0.0;
        for (std::size_t k = 0; k < view.pairCount(); ++k)
            most = std::max({most, (pa[k].robotI() - pb[k].robotI()).norm(), (pa[k].robotJ() - pb[k].robotJ()).norm()});
        return most;
    }

    /** Yield from the start, then guide steps to the goal; checks every step and validates the plan. */
    void yieldThenFollow(const std::string &world)
    {
        Recovering r(world);
        const ob::SpaceInformationPtr &si = r.setup.spaceInformation();
        const ob::ScopedState<> start = r.setup.startState();
        BOOST_TEST_REQUIRE(r.recovery.yield(start.get(), kStep, 20000, r.states), world);
        BOOST_TEST_REQUIRE(!r.states.empty(), world);
        // Some pair is at its goal after the yield.
        PairStateView::Poses at, goals;
        r.setup.view().read(r.states.back(), at);
        r.setup.view().read(r.setup.goalState().get(), goals);
        bool arrived = false;
        for (std::size_t k = 0; k < r.setup.view().pairCount(); ++k)
            arrived = arrived || PairGuide::travel(at[k], goals[k]) < 1e-9;
        BOOST_TEST(arrived, world);
        // The others follow their guides home.
        for (int i = 0; i < 400 && !r.setup.reachesGoal(r.last()); ++i)
        {
            ob::State *next = si->allocState();
            if (!r.recovery.guideStep(r.last(), next, 0.0))
            {
                si->freeState(next);
                break;
            }
            r.states.push_back(next);
        }
        BOOST_TEST_REQUIRE(r.setup.reachesGoal(r.last()), world);
        og::PathGeometric path(si);
        path.append(start.get());
        for (std::size_t i = 0; i < r.states.size(); ++i)
        {
            const ob::State *from = i == 0 ? start.get() : r.states[i - 1];
            BOOST_TEST(si->checkMotion(from, r.states[i]), world << " step " << i);
            BOOST_TEST(robotShift(r.setup.view(), from, r.states[i]) <= kStep + 1e-9, world << " step " << i);
            path.append(r.states[i]);
        }
        const Plan plan = r.setup.makePlan(path, "yield", 7, 0.0);
        BOOST_TEST((plan.status == PlanStatus::Exact), world);
        for (const Violation &v : PlanValidator(r.setup.scenario()).validate(plan))
            BOOST_TEST(false, world << ": " << v.what);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(a_parked_pair_makes_way_into_the_niche_or_out_of_the_corridor)
{
    yieldThenFollow("parked-2pairs");
}

BOOST_AUTO_TEST_CASE(pairs_swapping_through_one_door_take_turns)
{
    yieldThenFollow("door-swap-2pairs");
}

BOOST_AUTO_TEST_CASE(yield_needs_two_pairs_and_a_place_off_the_route)
{
    Recovering one("cup-1pair");
    BOOST_TEST(!one.recovery.yield(one.setup.startState().get(), kStep, 20000, one.states));
    BOOST_TEST(one.states.empty());
    // A search that may settle a single cell finds no place off the route in the corridor.
    Recovering parked("parked-2pairs");
    BOOST_TEST(!parked.recovery.yield(parked.setup.startState().get(), kStep, 1, parked.states));
    BOOST_TEST(parked.states.empty());
}

BOOST_AUTO_TEST_CASE(a_stepwise_planner_yields_where_a_pair_blocks_the_way)
{
    const ScenarioSetup setup(loadScenario("scenarios/worlds/parked-2pairs.yaml"));
    for (const std::string name : {"twin-mcs", "sda"})
    {
        const ob::PlannerPtr planner = PlannerRegistry::builtIn().find(name).make(setup.spaceInformation());
        const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(120.0));
        BOOST_TEST((status == ob::PlannerStatus::EXACT_SOLUTION), name << ": " << status.asString());
        const auto *stepwise = dynamic_cast<const StepwisePlanner *>(planner.get());
        BOOST_TEST_REQUIRE(stepwise != nullptr);
        BOOST_TEST(stepwise->getYieldCount() >= 1u, name);
        std::string cells;
        BOOST_TEST(planner->params().getParam("yield_cells", cells));
        BOOST_TEST(cells == "20000");
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        const Plan plan = setup.makePlan(*pdef->getSolutionPath()->as<og::PathGeometric>(), name, 7, 0.0);
        for (const Violation &v : PlanValidator(setup.scenario()).validate(plan))
            BOOST_TEST(false, name << ": " << v.what);
    }
}
