// SPDX-License-Identifier: BSD-3-Clause
// StepwisePlanner's guides: coarse guides first (guide_coarse_cells), kept where they reach every pair from the
// start, the fine ones at once where they do not and when the search gets stuck; every plan validated; a budget
// of polls spent the same whatever the scheduling of the guide threads.
#define BOOST_TEST_MODULE stepwise_guidance
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ScenarioPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/TwinMCS.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <memory>
#include <string>
#include <thread>

using namespace twinmcs;
namespace ob = ompl::base;

namespace
{
    struct Seeded
    {
        Seeded()
        {
            ompl::RNG::setSeed(5);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };
    const Seeded seeded;

    struct Outcome
    {
        ob::PlannerStatus status;
        unsigned long guideBytes;
        unsigned long refinements;
    };

    // Twin-MCS on `file` with guide_coarse_cells = `coarse` (anytime off: the first plan is the one of interest);
    // an exact plan must pass the independent validator.
    Outcome plan(const std::string &file, const std::string &coarse)
    {
        const ScenarioSetup setup(loadScenario(file));
        auto planner = std::make_shared<TwinMCS>(setup.spaceInformation());
        BOOST_TEST_REQUIRE(planner->params().setParam("guide_coarse_cells", coarse));
        BOOST_TEST_REQUIRE(planner->params().setParam("anytime", "0"));
        const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus status = planner->solve(120.0);
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            const Plan result = setup.makePlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>(),
                                               "twin-mcs", 5, 0.0);
            for (const Violation &v : PlanValidator(setup.scenario()).validate(result))
                BOOST_TEST(false, file << ": " << v.what);
        }
        return {status, planner->getGuideBytes(), planner->getGuideRefinements()};
    }
}  // namespace

BOOST_AUTO_TEST_CASE(coarse_guides_that_reach_the_start_are_kept)
{
    // The paper's world is open: the 16384-cell lattice reaches both pairs, and no fine guide is built.
    const Outcome coarse = plan("scenarios/paper-static-10.yaml", "16384");
    const Outcome fine = plan("scenarios/paper-static-10.yaml", "0");
    BOOST_TEST((coarse.status == ob::PlannerStatus::EXACT_SOLUTION));
    BOOST_TEST((fine.status == ob::PlannerStatus::EXACT_SOLUTION));
    BOOST_TEST(coarse.refinements == 0u);
    BOOST_TEST(fine.refinements == 0u);
    // A 16384-cell guide takes a sixteenth of the memory of a 262144-cell one.
    BOOST_TEST(coarse.guideBytes > 0u);
    BOOST_TEST(coarse.guideBytes * 8 < fine.guideBytes);
}

BOOST_AUTO_TEST_CASE(coarse_guides_that_miss_the_start_give_way_to_the_fine_ones_at_once)
{
    // The door is narrower than the stick is long: a 14.7 px lattice cannot pass it, so the fine guide is built
    // before the first step (coarse and fine both counted), and no refinement is needed later.
    const Outcome coarse = plan("scenarios/worlds/door-narrow.yaml", "16384");
    const Outcome fine = plan("scenarios/worlds/door-narrow.yaml", "0");
    BOOST_TEST((coarse.status == ob::PlannerStatus::EXACT_SOLUTION));
    BOOST_TEST(coarse.refinements == 0u);
    BOOST_TEST(coarse.guideBytes > fine.guideBytes);
}

BOOST_AUTO_TEST_CASE(a_search_stuck_with_coarse_guides_refines_them_and_arrives)
{
    // In the maze the coarse lattice reaches the start along corridors the pair cannot turn in: the search gets
    // stuck, the fine guides replace the coarse ones, and the plan is exact and valid.
    const Outcome coarse = plan("scenarios/worlds/maze-44.yaml", "16384");
    BOOST_TEST((coarse.status == ob::PlannerStatus::EXACT_SOLUTION));
    BOOST_TEST(coarse.refinements == 1u);
}

BOOST_AUTO_TEST_CASE(coarse_cells_below_a_thousand_are_refused)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    TwinMCS planner(setup.spaceInformation());
    BOOST_CHECK_EXCEPTION(planner.params().setParam("guide_coarse_cells", "500"), ompl::Exception,
                          [](const ompl::Exception &e) {
                              const std::string what = e.what();
                              return what.find("guide_coarse_cells") != std::string::npos &&
                                     what.find("500") != std::string::npos;
                          });
    BOOST_TEST(planner.params().setParam("guide_coarse_cells", "0"));
    BOOST_TEST(planner.getGuideCoarseCells() == 0u);
}

// The pairs' guides are built in threads; the thread that polls the termination condition polls once for each
// time the others ask, not on the clock, so that a budget of polls (PlanRequest::maxIterations) is spent the
// same however the threads are scheduled: here once alone and twice beside a thread that keeps a core busy.
BOOST_AUTO_TEST_CASE(a_budget_of_polls_is_spent_the_same_however_the_guide_threads_are_scheduled)
{
    const Scenario scenario = loadScenario("scenarios/paper-static-10.yaml");
    PlanRequest request;
    request.planner = "twin-mcs";
    request.seed = 3;
    request.timeLimit = 120.0;
    request.maxIterations = 3000;
    request.params = {{"guide_threads", "2"}, {"guide_coarse_cells", "0"}};
    const Plan alone = planScenario(scenario, request);
    BOOST_TEST_REQUIRE(!alone.pairs.empty());
    BOOST_TEST_REQUIRE(alone.metrics.at("pair1").count("fitness_evaluations") == 1u);
    std::atomic<bool> done{false};
    std::thread busy([&] {
        volatile unsigned long spin = 0;
        while (!done)
            spin = spin + 1;
    });
    for (int k = 0; k < 2; ++k)
    {
        const Plan loaded = planScenario(scenario, request);
        BOOST_TEST(loaded.metrics.at("pair1").at("fitness_evaluations") ==
                   alone.metrics.at("pair1").at("fitness_evaluations"));
        BOOST_TEST_REQUIRE(loaded.pairs.size() == alone.pairs.size());
        for (std::size_t p = 0; p < alone.pairs.size(); ++p)
            BOOST_TEST((loaded.pairs[p].waypoints == alone.pairs[p].waypoints));
    }
    done = true;
    busy.join();
}
