// SPDX-License-Identifier: BSD-3-Clause
// A static scenario plans exactly as before planning among moving obstacles existed: the plans of fixed
// seeds equal, waypoint by waypoint, the plan files written by the tool at commit 07e6f0c (before space-time
// planning), kept in tests/data/golden/. Regenerate them only for an intended change of static planning.
// The step-wise planners run in the paper's reading (reading = paper: goal_term = straight, habitat = goal,
// recovery = none and the rest of StepwisePlanner::setReading),
// the one docs/results.md reports: the guide, its habitat and the recovery leave that reading as it was.
#define BOOST_TEST_MODULE static_plans_unchanged
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioPlanner.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/util/Console.h>

#include <cmath>
#include <filesystem>
#include <string>

using namespace twinmcs;

namespace
{
    struct Quiet
    {
        Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    std::vector<std::pair<std::string, std::string>> paperReading()
    {
        return {{"reading", "paper"}};
    }

    void expectSamePlan(const std::string &planner, std::uint64_t seed)
    {
        const Scenario scenario = loadScenario("scenarios/paper-static-10.yaml");
        const Plan golden =
            readPlanFile("tests/data/golden/paper-static-10." + planner + ".seed" + std::to_string(seed) + ".json");
        PlanRequest request;
        request.planner = planner;
        request.seed = seed;
        request.timeLimit = 30.0;
        if (planner != "rrtconnect")
            request.params = paperReading();
        const Plan plan = planScenario(scenario, request, PlannerRegistry::builtIn());
        BOOST_TEST_REQUIRE((plan.status == golden.status));
        BOOST_TEST_REQUIRE(plan.pairs.size() == golden.pairs.size());
        for (std::size_t k = 0; k < plan.pairs.size(); ++k)
        {
            const auto &a = plan.pairs[k].waypoints, &b = golden.pairs[k].waypoints;
            BOOST_TEST_REQUIRE(a.size() == b.size(), planner << " pair " << k);
            for (std::size_t w = 0; w < a.size(); ++w)
                for (std::size_t c = 0; c < 5; ++c)
                    BOOST_TEST_REQUIRE(std::abs(a[w][c] - b[w][c]) <= 1e-9,
                                       planner << " pair " << k << " waypoint " << w << " value " << c << ": "
                                               << a[w][c] << " vs " << b[w][c]);
        }
    }
}  // namespace

BOOST_GLOBAL_FIXTURE(Quiet);

BOOST_AUTO_TEST_CASE(twin_mcs_plans_as_before)
{
    expectSamePlan("twin-mcs", 7);
}

BOOST_AUTO_TEST_CASE(rrtconnect_plans_as_before)
{
    expectSamePlan("rrtconnect", 7);
}

BOOST_AUTO_TEST_CASE(golden_plans_are_valid_and_reach_their_goals)
{
    // The plans the others are compared with must themselves be right: what `twinmcs validate` checks (the
    // independent PlanValidator: format, speeds, contacts at every instant, goals) finds nothing in any of them.
    std::size_t count = 0;
    for (const auto &entry : std::filesystem::directory_iterator("tests/data/golden"))
    {
        const Plan golden = readPlanFile(entry.path().string());
        BOOST_TEST_CONTEXT(entry.path().string())
        {
            const PlanValidator validator(loadScenario("scenarios/" + golden.scenario + ".yaml"));
            const std::vector<Violation> violations = validator.validate(golden);
            BOOST_TEST(violations.empty(), (violations.empty() ? "" : violations.front().what));
            BOOST_TEST((golden.status == PlanStatus::Exact));
            BOOST_TEST(validator.goalMisses(golden).empty());
            BOOST_TEST(!golden.pairs.empty());
        }
        ++count;
    }
    BOOST_TEST(count == 2u);
}
