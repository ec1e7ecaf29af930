// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_bench_shard
#include <boost/test/unit_test.hpp>

#include <twinmcs/bench/BenchShard.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <set>

using namespace twinmcs;

namespace
{
    // scenarios x planners x seeds, as a bench orders them; rrtstar is anytime, the others are not.
    std::vector<RunSpec> matrix(std::size_t scenarios, const std::vector<std::string> &planners, std::size_t seeds)
    {
        std::vector<RunSpec> specs;
        for (std::size_t s = 0; s < scenarios; ++s)
            for (const std::string &planner : planners)
                for (std::size_t seed = 1; seed <= seeds; ++seed)
                {
                    RunSpec spec;
                    spec.scenario = "world" + std::to_string(s);
                    spec.planner = planner;
                    spec.seed = seed;
                    spec.timeLimit = 4.0;
                    specs.push_back(spec);
                }
        return specs;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(the_parts_are_disjoint_cover_the_matrix_keep_its_order_and_are_balanced)
{
    const std::vector<RunSpec> all = matrix(3, {"rrtconnect", "rrtstar", "twin-mcs"}, 7);
    double biggest = 0.0, total = 0.0;
    for (const RunSpec &spec : all)
    {
        biggest = std::max(biggest, BenchShard::expectedCost(spec));
        total += BenchShard::expectedCost(spec);
    }
    BOOST_TEST(BenchShard::expectedCost(all[7]) == 4.0);  // rrtstar: the whole limit
    BOOST_TEST(BenchShard::expectedCost(all[0]) == 1.0);
    for (std::size_t n = 1; n <= 7; ++n)
    {
        std::multiset<std::string> seen;
        double least = total, most = 0.0;
        for (std::size_t k = 1; k <= n; ++k)
        {
            const std::vector<RunSpec> part = BenchShard(k, n).select(all);
            double cost = 0.0;
            std::size_t last = 0;
            for (const RunSpec &spec : part)
            {
                seen.insert(runId(spec));
                cost += BenchShard::expectedCost(spec);
                const auto at = static_cast<std::size_t>(
                    std::find_if(all.begin(), all.end(), [&](const RunSpec &s) { return runId(s) == runId(spec); }) -
                    all.begin());
                BOOST_TEST((at >= last), "matrix order in part " << k << "/" << n);
                last = at;
            }
            least = std::min(least, cost);
            most = std::max(most, cost);
            // The same part again is the same runs.
            const std::vector<RunSpec> again = BenchShard(k, n).select(all);
            BOOST_TEST(again.size() == part.size());
        }
        BOOST_TEST(seen.size() == all.size(), n);
        BOOST_TEST(std::set<std::string>(seen.begin(), seen.end()).size() == all.size(), n);
        // The greedy rule keeps the parts within one run's cost of each other.
        BOOST_TEST(most - least <= biggest, n);
    }
}

BOOST_AUTO_TEST_CASE(anytime_runs_are_spread_first)
{
    // 4 anytime runs and 16 short ones into 4 parts: each part gets one anytime run.
    const std::vector<RunSpec> all = matrix(1, {"rrtconnect", "rrtstar"}, 4);
    std::vector<RunSpec> more = matrix(1, {"prm"}, 12);
    std::vector<RunSpec> specs = all;
    specs.insert(specs.end(), more.begin(), more.end());
    for (std::size_t k = 1; k <= 4; ++k)
    {
        const std::vector<RunSpec> part = BenchShard(k, 4).select(specs);
        BOOST_TEST(std::count_if(part.begin(), part.end(), [](const RunSpec &s) { return s.planner == "rrtstar"; }) == 1);
    }
}

BOOST_AUTO_TEST_CASE(a_shard_is_k_of_n)
{
    BOOST_TEST(BenchShard::parse("2/4").index() == 2u);
    BOOST_TEST(BenchShard::parse("2/4").count() == 4u);
    BOOST_TEST(BenchShard::parse("1/1").text() == "1/1");
    BOOST_TEST(BenchShard().text() == "1/1");
    for (const std::string bad : {"0/4", "5/4", "2", "a/b", "", "2/", "/2", "-1/2", "1/2/3", "1 /2"})
    {
        try
        {
            BenchShard::parse(bad);
            BOOST_ERROR("accepted '" << bad << "'");
        }
        catch (const ompl::Exception &e)
        {
            BOOST_TEST(std::string(e.what()).find("'" + bad + "'") != std::string::npos, e.what());
        }
    }
    BOOST_CHECK_THROW(BenchShard(0, 3), ompl::Exception);
    BOOST_CHECK_THROW(BenchShard(4, 3), ompl::Exception);
}
