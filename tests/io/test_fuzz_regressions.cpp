// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_io_fuzz_regressions
#include <boost/test/unit_test.hpp>

#include "FuzzHarness.h"

#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/validity/PlanValidator.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <typeinfo>
#include <vector>

using namespace twinmcs;
namespace utf = boost::unit_test;

namespace
{
    // The files of a folder, sorted by name (none if the folder does not exist).
    std::vector<std::filesystem::path> filesIn(const std::string &dir)
    {
        std::vector<std::filesystem::path> files;
        if (!std::filesystem::is_directory(dir))
            return files;
        for (const auto &entry : std::filesystem::directory_iterator(dir))
            if (entry.is_regular_file())
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        return files;
    }

    std::string bytesOf(const std::filesystem::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        BOOST_REQUIRE_MESSAGE(in, "cannot open " << path);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    /**
     * Feeds every file of `dir` to `run` (the fuzz target's entry point) and checks the contract: a result,
     * never an exception. A file named "accepted-..." must be read and one named "refused-..." refused
     * (with a message); other names only need the contract. Returns the number of files.
     */
    std::size_t replay(const std::string &dir, const std::function<FuzzOutcome(const std::string &)> &run)
    {
        const std::vector<std::filesystem::path> files = filesIn(dir);
        for (const std::filesystem::path &file : files)
        {
            const std::string name = file.filename().string();
            BOOST_TEST_CONTEXT(file.string())
            {
                try
                {
                    const FuzzOutcome outcome = run(bytesOf(file));
                    if (name.rfind("accepted-", 0) == 0)
                        BOOST_CHECK_MESSAGE(outcome.accepted, "refused: " << outcome.message);
                    if (name.rfind("refused-", 0) == 0)
                        BOOST_CHECK_MESSAGE(!outcome.accepted, "accepted, but the file name says refused");
                    if (!outcome.accepted)
                        BOOST_TEST(!outcome.message.empty());
                }
                catch (const std::exception &e)
                {
                    BOOST_ERROR("contract broken: " << typeid(e).name() << ": " << e.what());
                }
            }
        }
        return files.size();
    }
}  // namespace

BOOST_AUTO_TEST_CASE(scenario_loader_regressions, *utf::timeout(120))
{
    BOOST_TEST(replay("tests/data/fuzz-regressions/fuzz_scenario_loader", fuzzScenarioInput) >= 3u);
}

BOOST_AUTO_TEST_CASE(huge_polygon_coordinates_are_checked)
{
    // Found by fuzz_scenario_loader: Boost.Geometry's self-crossing check threw
    // boost::numeric::positive_overflow (not a ScenarioError) for a vertex coordinate of 1e19 or more. The
    // outline is now scaled by a power of two (exact) before the check: a simple one is accepted, a crossing
    // one refused, as at any other size.
    const std::string dir = "tests/data/fuzz-regressions/fuzz_scenario_loader/";
    const Scenario accepted = loadScenario(dir + "accepted-polygon-coordinate-1e19.yaml");
    BOOST_TEST_REQUIRE(accepted.obstacles().size() == 1u);
    BOOST_TEST(accepted.obstacles()[0].outline()[1].x() == 1e19);
    BOOST_CHECK_EXCEPTION(loadScenario(dir + "refused-polygon-crossing-at-1e19.yaml"), ScenarioError,
                          [](const ScenarioError &e) { return e.keyPath() == "obstacles[0].points"; });
}

BOOST_AUTO_TEST_CASE(huge_plan_times_are_read_and_bounded, *utf::timeout(60))
{
    // Found by fuzz_plan_reader: with moving obstacles, PlanValidator's work grew with a plan's duration, and
    // a 300-byte plan that waits 1e9 s (or 1e300 s) kept `twinmcs validate` busy for minutes (or for ever).
    // Such a plan keeps the format, so it is read; the validator's work budget stops it and says so.
    for (const std::string wait : {"1e9", "1e300"})
    {
        const Plan plan =
            readPlanFile("tests/data/fuzz-regressions/fuzz_plan_reader/accepted-dynamic-wait-" + wait + "s.json");
        const PlanValidator validator(loadScenario("scenarios/paper-dynamic-8.yaml"), 20000);
        const std::vector<Violation> violations = validator.validate(plan);
        BOOST_TEST_CONTEXT(wait)
        {
            BOOST_TEST(std::count_if(violations.begin(), violations.end(), [](const Violation &v) {
                           return v.what.find("work budget of 20000 interval splits is spent") != std::string::npos;
                       }) == 1);
        }
    }
}

BOOST_AUTO_TEST_CASE(plan_reader_regressions, *utf::timeout(120))
{
    const PlanFuzzContext context(".");
    BOOST_TEST(replay("tests/data/fuzz-regressions/fuzz_plan_reader",
                      [&](const std::string &bytes) { return fuzzPlanInput(bytes, context); }) >= 6u);
}

BOOST_AUTO_TEST_CASE(plan_seed_corpus_is_read, *utf::timeout(120))
{
    // The plans of fuzz/corpus/plans/ are real `twinmcs plan` output: all of them must be read and validated.
    const PlanFuzzContext context(".");
    const std::size_t count = replay("fuzz/corpus/plans", [&](const std::string &bytes) {
        const FuzzOutcome outcome = fuzzPlanInput(bytes, context);
        BOOST_CHECK_MESSAGE(outcome.accepted, "refused: " << outcome.message);
        return outcome;
    });
    BOOST_TEST(count >= 5u);
    // Each is valid for its scenario, with the default work budget: a shipped one, or a test fixture of
    // tests/data/ (the invalid_start plan's); a plan whose scenario is in neither place fails.
    for (const std::filesystem::path &file : filesIn("fuzz/corpus/plans"))
    {
        const Plan plan = readPlanFile(file.string());
        std::string scenario = "scenarios/" + plan.scenario + ".yaml";
        if (!std::filesystem::exists(scenario))
            scenario = "tests/data/" + plan.scenario + ".yaml";
        BOOST_TEST_REQUIRE(std::filesystem::exists(scenario), file << ": no scenario " << plan.scenario);
        const std::vector<Violation> violations = PlanValidator(loadScenario(scenario)).validate(plan);
        BOOST_TEST(violations.empty(), file << ": " << (violations.empty() ? "" : violations.front().what));
    }
}

BOOST_AUTO_TEST_CASE(the_invalid_start_seed_plan_is_right, *utf::timeout(60))
{
    // A plan with status invalid_start and no pairs has only its format checked by the validator, so its claim
    // is checked here: the pair it names, held still at its start for 1 s, overlaps an obstacle.
    const Plan plan = readPlanFile("fuzz/corpus/plans/invalid-start.rrt.json");
    BOOST_TEST_REQUIRE((plan.status == PlanStatus::InvalidStart));
    BOOST_TEST(plan.pairs.empty());
    BOOST_TEST(plan.message == "pair 'pair1' start overlaps or touches an obstacle");
    const Scenario scenario = loadScenario("tests/data/" + plan.scenario + ".yaml");
    BOOST_TEST_REQUIRE(scenario.pairs().size() == 1u);
    const PairPlacement &start = scenario.pairs()[0].start();
    Plan standing = plan;
    standing.status = PlanStatus::Approximate;
    standing.message.clear();
    standing.pairs = {{scenario.pairs()[0].name(),
                       {{0.0, start.i.x(), start.i.y(), start.j.x(), start.j.y()},
                        {1.0, start.i.x(), start.i.y(), start.j.x(), start.j.y()}}}};
    const std::vector<Violation> violations = PlanValidator(scenario).validate(standing);
    BOOST_TEST_REQUIRE(!violations.empty());
    BOOST_TEST(violations.front().pair == "pair1");
    BOOST_TEST(violations.front().what.find("pair1 overlaps obstacles[0]") == 0u, violations.front().what);
}

BOOST_AUTO_TEST_CASE(scenario_seed_corpus_keeps_the_contract, *utf::timeout(120))
{
    // The fuzzer's scenario seeds: the shipped scenarios are read, every bad fixture is refused.
    for (const std::filesystem::path &file : filesIn("scenarios"))
        if (file.extension() == ".yaml")
            BOOST_CHECK_MESSAGE(fuzzScenarioInput(bytesOf(file)).accepted, file << " is refused");
    for (const std::filesystem::path &file : filesIn("tests/data/bad"))
        BOOST_CHECK_MESSAGE(!fuzzScenarioInput(bytesOf(file)).accepted, file << " is accepted");
}
