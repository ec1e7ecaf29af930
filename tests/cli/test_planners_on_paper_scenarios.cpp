// SPDX-License-Identifier: BSD-3-Clause
// Every registered planner, on every shipped static paper scenario with a fixed seed, returns a plan that
// the independent `twinmcs validate` accepts; so does every planner that supports moving obstacles on every
// shipped dynamic scenario.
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

    // Plans `scenario` with every registered planner that `use` accepts (seed 7) through `twinmcs plan`, and
    // requires an exact plan holding every pair that `twinmcs validate` accepts.
    void everyPlannerValidatesOn(const std::vector<std::string> &scenarios, bool dynamicOnly)
    {
        const CliRunner cli;
        const auto dir = boost::filesystem::temp_directory_path() / "twinmcs-planner-tests";
        boost::filesystem::create_directories(dir);
        for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
        {
            if (dynamicOnly && !info.dynamic)
                continue;
            for (const std::string &scenario : scenarios)
            {
                const std::string name = info.name + "-" + boost::filesystem::path(scenario).stem().string();
                const std::string out = (dir / (name + ".json")).string();
                const std::string log = (dir / (name + ".log")).string();
                // Anytime planners get a short time limit: they use all of it. The others stop at their first
                // path; their generous limit only matters on a loaded machine (CI runs tests in parallel).
                const std::string limit = info.optimizing ? "2" : "60";
                const int code = cli.run("plan " + scenario + " --planner " + info.name + " --seed 7 --time-limit " +
                                             limit + " --out " + out,
                                         log);
                BOOST_TEST(code == 0, name << " exit " << code << ": " << CliRunner::slurp(log));
                if (code != 0)
                    continue;
                const Plan plan = readPlanFile(out);
                BOOST_TEST(plan.pairs.size() == loadScenario(scenario).pairs().size(), name);
                BOOST_TEST(cli.run("validate " + scenario + " " + out, log) == 0,
                           name << ": " << CliRunner::slurp(log));
            }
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
    // Two pairs swap sides through an opening that only one pair fits through at a time. The global
    // planners solve it; the step-wise (local) ones may get stuck, but whatever they return must be valid at
    // every instant.
    const CliRunner cli;
    const auto dir = boost::filesystem::temp_directory_path() / "twinmcs-planner-tests";
    boost::filesystem::create_directories(dir);
    const std::string scenario = "scenarios/two-pairs-opening.yaml";
    for (const PlannerInfo &info : PlannerRegistry::builtIn().planners())
    {
        if (!info.dynamic)
            continue;
        const std::string out = (dir / (info.name + "-opening.json")).string();
        const std::string log = (dir / (info.name + "-opening.log")).string();
        const bool global = info.name == "rrt" || info.name == "rrtconnect";
        // A stuck step-wise planner wanders for hundreds of steps before it gives up (456 for twin-mcs); 150
        // steps show the same (a valid, approximate plan) in a third of the time.
        const std::string bound = global ? "" : " --param max_steps=150";
        const int code = cli.run("plan " + scenario + " --planner " + info.name + bound +
                                     " --seed 7 --time-limit 60 --out " + out,
                                 log);
        BOOST_TEST((global ? code == 0 : (code == 0 || code == 3)), info.name << " exit " << code << ": " << CliRunner::slurp(log));
        if (code == 0 || code == 3)
            BOOST_TEST(cli.run("validate " + scenario + " " + out, log) == 0, info.name << ": " << CliRunner::slurp(log));
    }
}
