// SPDX-License-Identifier: BSD-3-Clause
// ST-RRT* (strrtstar): valid plans on the dynamic paper scenarios (independent PlanValidator); the arrival
// time does not get worse with a larger iteration budget (deterministic budgets, same seed); the same seed
// gives the same plan; parameters are validated; a static scenario is an error, not a crash.
#define BOOST_TEST_MODULE strrtstar
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PlanSeeding.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/STRRTstar.h>
#include <twinmcs/planners/ScenarioPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

using namespace twinmcs;

namespace
{
    struct Quiet
    {
        Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
    };

    Plan plan(const Scenario &scenario, unsigned long iterations, std::uint64_t seed = 1)
    {
        PlanRequest request;
        request.planner = "strrtstar";
        request.seed = seed;
        request.timeLimit = 120.0;  // a backstop: the iteration budget ends the run
        request.maxIterations = iterations;
        return planScenario(scenario, request);
    }

    double arrival(const Plan &p)
    {
        double t = 0.0;
        for (const PlanPair &pair : p.pairs)
            t = std::max(t, pair.waypoints.back()[0]);
        return t;
    }
}  // namespace

BOOST_GLOBAL_FIXTURE(Quiet);

BOOST_AUTO_TEST_CASE(plans_on_the_dynamic_paper_scenarios_validate)
{
    // paper-dynamic-15 is the hardest (RRT-Connect returns an approximate path in 10 s).
    for (const auto &[name, iterations] : {std::pair<const char *, unsigned long>{"paper-dynamic-8", 8000},
                                           {"paper-dynamic-10", 8000}, {"paper-dynamic-12", 8000},
                                           {"paper-dynamic-15", 20000}})
    {
        const Scenario scenario = loadScenario(std::string("scenarios/") + name + ".yaml");
        const Plan p = plan(scenario, iterations);
        BOOST_TEST_CONTEXT(name)
        {
            BOOST_TEST_REQUIRE((p.status == PlanStatus::Exact), toString(p.status) << ": " << p.message);
            const auto violations = PlanValidator(scenario).validate(p);
            BOOST_TEST(violations.empty(), (violations.empty() ? "" : violations.front().what));
        }
    }
}

BOOST_AUTO_TEST_CASE(arrival_does_not_get_worse_with_more_iterations)
{
    const Scenario scenario = loadScenario("scenarios/paper-dynamic-8.yaml");
    double previous = 1e300;
    double first = 0.0;
    for (const unsigned long iterations : {3000ul, 6000ul, 12000ul})
    {
        const Plan p = plan(scenario, iterations, 5);
        BOOST_TEST_REQUIRE((p.status == PlanStatus::Exact), iterations << ": " << p.message);
        const double t = arrival(p);
        BOOST_TEST(t <= previous, iterations << " iterations: " << t << " s after " << previous << " s");
        if (first == 0.0)
            first = t;
        previous = t;
    }
    // It improves at all: the first plan is not the optimum (the lower bound is the straight line at max speed).
    BOOST_TEST(previous < first);
}

BOOST_AUTO_TEST_CASE(the_same_seed_gives_the_same_plan)
{
    const Scenario scenario = loadScenario("scenarios/paper-dynamic-10.yaml");
    const Plan a = plan(scenario, 8000, 1), b = plan(scenario, 8000, 1);
    BOOST_TEST_REQUIRE((a.status == PlanStatus::Exact));
    for (std::size_t k = 0; k < a.pairs.size(); ++k)
        BOOST_TEST((a.pairs[k].waypoints == b.pairs[k].waypoints));
}

BOOST_AUTO_TEST_CASE(parameters_are_checked_and_planner_data_has_both_trees)
{
    const Scenario scenario = loadScenario("scenarios/paper-dynamic-8.yaml");
    // Made with a plan's seeds (PlanSeeding), as planScenario makes its planners: reproducible in any order.
    PlanSeeding seeding(11);
    std::optional<ScenarioSetup> setup;
    std::optional<STRRTstar> made;
    seeding.run([&] {
        setup.emplace(scenario);
        made.emplace(setup->spaceInformation());
    });
    STRRTstar &planner = *made;
    BOOST_CHECK_THROW(planner.setOptimumApproxFactor(0.0), ompl::Exception);
    BOOST_CHECK_THROW(planner.setOptimumApproxFactor(1.5), ompl::Exception);
    BOOST_CHECK_THROW(planner.setBatchSize(0), ompl::Exception);
    BOOST_CHECK_THROW(planner.setTimeBoundFactorIncrease(1.0), ompl::Exception);
    BOOST_CHECK_THROW(planner.setInitialTimeBoundFactor(0.5), ompl::Exception);
    BOOST_CHECK_THROW(planner.setRewiring("sometimes"), ompl::Exception);
    BOOST_CHECK_THROW(planner.setRange(-1.0), ompl::Exception);
    BOOST_TEST(planner.params().setParam("rewiring", "radius"));
    BOOST_TEST(planner.getRewiring() == "radius");
    seeding.run([&] {
        planner.setProblemDefinition(setup->makeProblemDefinition());
        planner.setup();
    });
    unsigned long calls = 0;
    const auto status = planner.solve(ompl::base::PlannerTerminationCondition([&] { return ++calls > 20000; }));
    BOOST_TEST_REQUIRE((status == ompl::base::PlannerStatus::EXACT_SOLUTION),
                       status.asString() << ", " << planner.getPlannerProgressProperties().at("iterations INTEGER")()
                                         << " iterations, time bound "
                                         << planner.getPlannerProgressProperties().at("time bound REAL")());
    ompl::base::PlannerData data(setup->spaceInformation());
    planner.getPlannerData(data);
    BOOST_TEST(data.numStartVertices() == 1u);
    BOOST_TEST(data.numGoalVertices() >= 1u);
    BOOST_TEST(data.numEdges() > 0u);
    const double reported = std::stod(planner.getPlannerProgressProperties().at("best cost REAL")());
    BOOST_TEST(std::abs(reported - planner.bestArrival()) < 1e-5);
    planner.clear();
    BOOST_TEST(!std::isfinite(planner.bestArrival()));
}

BOOST_AUTO_TEST_CASE(a_static_scenario_is_an_error)
{
    const Scenario scenario = loadScenario("scenarios/paper-static-8.yaml");
    const Plan p = plan(scenario, 1000);
    BOOST_TEST((p.status == PlanStatus::Error), toString(p.status));
}
