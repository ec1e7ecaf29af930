// SPDX-License-Identifier: BSD-3-Clause
// PlanSeeding: a plan's RNGs take the seeds of its stream however its code is split into runs and whatever other
// threads do meanwhile, so that planScenario gives the same plan for the same seed in parallel threads too.
#define BOOST_TEST_MODULE test_planners_plan_seeding
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PlanSeeding.h>
#include <twinmcs/planners/ScenarioPlanner.h>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

using namespace twinmcs;

namespace
{
    struct Quiet
    {
        Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
    };

    std::vector<std::uint_fast32_t> seedsOf(unsigned int count)
    {
        std::vector<std::uint_fast32_t> seeds;
        for (unsigned int k = 0; k < count; ++k)
            seeds.push_back(ompl::RNG().getLocalSeed());
        return seeds;
    }

    struct Job
    {
        std::string scenario;
        std::string planner;
        unsigned long iterations;
    };

    Plan planJob(const Job &job)
    {
        PlanRequest request;
        request.planner = job.planner;
        request.seed = 11;
        request.timeLimit = 60.0;
        request.maxIterations = job.iterations;
        return planScenario(loadScenario("scenarios/" + job.scenario + ".yaml"), request);
    }

    bool samePairs(const Plan &a, const Plan &b)
    {
        if (a.pairs.size() != b.pairs.size())
            return false;
        for (std::size_t k = 0; k < a.pairs.size(); ++k)
            if (a.pairs[k].name != b.pairs[k].name || a.pairs[k].waypoints != b.pairs[k].waypoints)
                return false;
        return true;
    }
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(Quiet);

BOOST_AUTO_TEST_CASE(the_seeds_of_a_stream_do_not_depend_on_how_its_code_is_split_into_runs)
{
    std::vector<std::uint_fast32_t> whole, split;
    {
        PlanSeeding seeding(7);
        seeding.run([&] { whole = seedsOf(5); });
        BOOST_TEST(seeding.position() == 5u);
    }
    {
        PlanSeeding seeding(7);
        seeding.run([&] { split = seedsOf(2); });
        (void)seedsOf(3);  // made outside the plan's runs: they take no seeds of its stream
        seeding.run([&] {
            const auto more = seedsOf(1);
            split.insert(split.end(), more.begin(), more.end());
            seeding.run([&] {  // a nested run is part of the one around it
                const auto rest = seedsOf(2);
                split.insert(split.end(), rest.begin(), rest.end());
            });
        });
        BOOST_TEST(seeding.position() == 5u);
    }
    BOOST_TEST(whole == split);
    std::vector<std::uint_fast32_t> other;
    PlanSeeding seeding(8);
    seeding.run([&] { other = seedsOf(5); });
    BOOST_TEST(other != whole);
}

BOOST_AUTO_TEST_CASE(seeded_runs_through_the_seeding_of_this_thread_and_only_there)
{
    std::vector<std::uint_fast32_t> direct, throughSeeded;
    {
        PlanSeeding seeding(21);
        seeding.run([&] { direct = seedsOf(3); });
    }
    {
        PlanSeeding seeding(21);
        PlanSeeding::seeded([&] { throughSeeded = seedsOf(3); });
        BOOST_TEST(seeding.position() == 3u);
        // Another thread has no seeding in use: its RNGs take none of this plan's seeds.
        std::thread([] { PlanSeeding::seeded([] { (void)seedsOf(4); }); }).join();
        BOOST_TEST(seeding.position() == 3u);
    }
    BOOST_TEST(direct == throughSeeded);
    bool ran = false;
    PlanSeeding::seeded([&] { ran = true; });
    BOOST_TEST(ran);
}

BOOST_AUTO_TEST_CASE(seed_zero_is_refused)
{
    BOOST_CHECK_THROW(PlanSeeding(0), ompl::Exception);
}

// OMPL's PRM is left out: it grows its roadmap while a second thread looks for a solution, so its plans depend
// on timing even one plan at a time.
BOOST_AUTO_TEST_CASE(plans_made_in_parallel_threads_equal_the_plans_made_one_at_a_time)
{
    const std::vector<Job> jobs = {{"paper-static-10", "rrtconnect", 0},     {"concave-trap", "kpiece", 0},
                                   {"concave-trap", "bitstar", 200},         {"paper-static-10", "informedrrtstar", 300},
                                   {"paper-dynamic-10", "rrtconnect", 0},    {"paper-static-10", "twin-mcs", 0},
                                   {"narrow-gap", "twin-mcs", 0},            {"paper-dynamic-10", "sda", 0}};
    std::vector<Plan> alone;
    for (const Job &job : jobs)
        alone.push_back(planJob(job));
    // Meanwhile another "plan" keeps moving OMPL's generator to its own stream (and off it, by the RNG it makes):
    // an RNG of the jobs made outside their seeding would take one of its seeds.
    std::atomic<bool> done{false};
    std::atomic<unsigned long> noiseRuns{0};
    std::thread noise([&] {
        while (!done)
        {
            PlanSeeding seeding(999);
            seeding.run([] { (void)seedsOf(1); });
            ++noiseRuns;
        }
    });
    while (noiseRuns == 0)
        std::this_thread::yield();
    std::vector<Plan> together(jobs.size());
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < jobs.size(); ++k)
        threads.emplace_back([&, k] { together[k] = planJob(jobs[k]); });
    for (std::thread &t : threads)
        t.join();
    done = true;
    noise.join();
    for (std::size_t k = 0; k < jobs.size(); ++k)
    {
        BOOST_TEST_CONTEXT(jobs[k].planner << " on " << jobs[k].scenario)
        {
            BOOST_TEST(toString(alone[k].status) == std::string("exact"));
            BOOST_TEST(toString(together[k].status) == toString(alone[k].status));
            BOOST_TEST(samePairs(together[k], alone[k]));
        }
    }
}
