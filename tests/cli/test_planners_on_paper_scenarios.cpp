// SPDX-License-Identifier: BSD-3-Clause
// Every registered planner, on every shipped static paper scenario with a fixed seed and a fixed iteration
// budget, returns an exact plan that the independent `twinmcs validate` accepts; so does every planner that
// supports moving obstacles on every shipped dynamic scenario and on a scenario of two pairs and one opening.
#define BOOST_TEST_MODULE planners_on_paper_scenarios
#include <boost/test/unit_test.hpp>

#include "CliRunner.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PlannerRegistry.h>

#include <boost/filesystem.hpp>

#include <algorithm>
#include <string>
#include <vector>

using namespace twinmcs;

namespace
{
    // The shipped scenarios whose file names start with one of `prefixes` or equal one of `names`, sorted.
    std::vector<std::string> scenariosNamed(const std::vector<std::string> &prefixes,
                                            const std::vector<std::string> &names = {})
    {
        std::vector<std::string> found;
        for (const auto &entry : boost::filesystem::directory_iterator("scenarios"))
        {
            const std::string file = entry.path().filename().string();
            bool wanted = std::find(names.begin(), names.end(), file) != names.end();
            for (const std::string &prefix : prefixes)
                wanted = wanted || file.rfind(prefix, 0) == 0;
            if (wanted)
                found.push_back(entry.path().string());
        }
        std::sort(found.begin(), found.end());
        return found;
    }

    // The deterministic budget of `twinmcs plan --iterations` for each planner, so that with a fixed seed a plan
    // does not depend on the machine's speed or load. Anytime planners use all of it: 2000 is twice what the
    // hungriest of them needs for an exact plan on the static paper scenarios with seed 7 (at 500, RRT*,
    // Informed RRT*, LBT-RRT and BIT* still miss some). The others stop at their first path; their budget only
    // bounds a planner that finds none (BKPIECE, the hungriest, is not done after 20,000 iterations on
    // paper-static-8, and is after 200,000; a step-wise planner evaluates the condition once per fitness
    // evaluation, up to about 33,000 here). PRM and PRM* are the exception to determinism: a second thread of
    // theirs also evaluates the condition, once a millisecond, while it looks for a solution; PRM* is exact
    // after 200 iterations on each static paper scenario, so its budget keeps a margin of ten for that.
    std::string iterationsFor(const PlannerInfo &info)
    {
        return info.optimizing ? "2000" : "1000000";
    }

    // Only a backstop: the iteration budgets above end every run in at most a few seconds of a Release build.
    const std::string kTimeLimit = "600";

    // Plans `scenario` with the planner `info` (seed 7, its iteration budget, `extra` options) through
    // `twinmcs plan`, and requires an exact plan with every scenario pair, each with a motion (two waypoints or
    // more), that `twinmcs validate` accepts.
    void requireExactValidPlan(const CliRunner &cli, const PlannerInfo &info, const std::string &scenario,
                               const std::string &name, const std::string &extra = "")
    {
        const auto dir = boost::filesystem::temp_directory_path() / "twinmcs-planner-tests";
        boost::filesystem::create_directories(dir);
        const std::string out = (dir / (name + ".json")).string();
        const std::string log = (dir / (name + ".log")).string();
        boost::filesystem::remove(out);
        const int code = cli.run("plan " + scenario + " --planner " + info.name + extra + " --seed 7 --iterations " +
                                     iterationsFor(info) + " --time-limit " + kTimeLimit + " --out " + out,
                                 log);
        BOOST_TEST(code == 0, name << " exit " << code << ": " << CliRunner::slurp(log));
        if (code != 0)
            return;
        const Plan plan = readPlanFile(out);
        BOOST_TEST((plan.status == PlanStatus::Exact), name << ": status " << toString(plan.status));
        const Scenario loaded = loadScenario(scenario);
        BOOST_TEST(plan.pairs.size() == loaded.pairs().size(), name);
        for (const PlanPair &pair : plan.pairs)
            BOOST_TEST(pair.waypoints.size() >= 2u, name << ": " << pair.name);
        BOOST_TEST(cli.run("validate " + scenario + " " + out, log) == 0, name << ": " << CliRunner::slurp(log));
    }

    // ST-RRT* (space-time only, its budgets per scenario) and the prioritised planners (one pair at a time over
    // each of the planners here) have their own tests: tests/planners/test_strrtstar.cpp and
    // tests/planners/test_prioritized_planner.cpp.
    bool testedElsewhere(const PlannerInfo &info)
    {
        return info.name == "strrtstar" || info.name.rfind("prioritized:", 0) == 0;
    }

    // requireExactValidPlan for every registered planner (only those that support moving obstacles, with
    // `dynamicOnly`) on every scenario of `scenarios`, except those tested elsewhere.
    void everyPlannerValidatesOn(const std::vector<std::string> &scenarios, bool dynamicOnly)
    {
        const CliRunner cli;
        for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
        {
            if ((dynamicOnly && !info.dynamic) || testedElsewhere(info))
                continue;
            for (const std::string &scenario : scenarios)
                requireExactValidPlan(cli, info, scenario,
                                      info.name + "-" + boost::filesystem::path(scenario).stem().string());
        }
    }
}  // namespace

// CTest runs these test cases as separate tests, each named by --run_test in tests/cli/CMakeLists.txt, so
// that they share the cores: a new test case here must be named there too, or CTest will not run it.

BOOST_AUTO_TEST_CASE(every_planner_every_static_paper_scenario_validates)
{
    const std::vector<std::string> scenarios = scenariosNamed({"paper-static-"});
    BOOST_TEST_REQUIRE(scenarios.size() >= 4u);
    everyPlannerValidatesOn(scenarios, false);
}

BOOST_AUTO_TEST_CASE(every_dynamic_planner_every_dynamic_scenario_validates)
{
    const std::vector<std::string> scenarios = scenariosNamed({"paper-dynamic-"}, {"corridor-sweep.yaml"});
    BOOST_TEST_REQUIRE(scenarios.size() >= 5u);
    everyPlannerValidatesOn(scenarios, true);
}

BOOST_AUTO_TEST_CASE(two_pairs_through_one_opening)
{
    // Two pairs swap sides through an opening that only one pair fits through at a time. Every planner that
    // supports moving obstacles solves it with its budget, the step-wise (local) ones too within 150 steps (all
    // of them for seeds 1 to 7), so an approximate plan, or a timeout without pairs, fails here.
    const CliRunner cli;
    for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
    {
        if (!info.dynamic || testedElsewhere(info))
            continue;
        const bool global = info.name == "rrt" || info.name == "rrtconnect";
        requireExactValidPlan(cli, info, "scenarios/two-pairs-opening.yaml", info.name + "-opening",
                              global ? "" : " --param max_steps=150");
    }
}
