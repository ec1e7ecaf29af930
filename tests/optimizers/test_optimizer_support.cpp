// SPDX-License-Identifier: BSD-3-Clause
// What every optimiser inherits from the shared evaluator and population (src/optimizers/OptimizerSupport.h): a
// patience ends a search once that many evaluations in a row found nothing better, and unchanged eggs can be
// left unevaluated without changing the search's result.
#define BOOST_TEST_MODULE test_optimizers_optimizer_support
#include <boost/test/unit_test.hpp>

#include "OptimizerTestSupport.h"

#include <twinmcs/optimizers/ArtificialBeeColony.h>
#include <twinmcs/optimizers/CuckooSearch.h>
#include <twinmcs/optimizers/ImperialistFireflySearch.h>
#include <twinmcs/optimizers/ModifiedCuckooSearch.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace
{
    struct Quiet
    {
        Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    const ompl::base::PlannerTerminationCondition kNever = ompl::base::plannerNonTerminatingCondition();

    std::vector<std::shared_ptr<twinmcs::StepOptimizer>> allOptimizers()
    {
        return {std::make_shared<twinmcs::CuckooSearch>(), std::make_shared<twinmcs::ModifiedCuckooSearch>(),
                std::make_shared<twinmcs::ImperialistFireflySearch>(),
                std::make_shared<twinmcs::ArtificialBeeColony>()};
    }

    // Evaluations after the last strict improvement of the best value, in a recorded search.
    std::size_t evaluationsSinceBest(const std::vector<double> &values)
    {
        std::size_t last = 0;
        for (std::size_t i = 1; i < values.size(); ++i)
            if (values[i] < values[last])
                last = i;
        return values.size() - 1 - last;
    }
}  // namespace

BOOST_GLOBAL_FIXTURE(Quiet);

BOOST_AUTO_TEST_CASE(a_flat_fitness_ends_after_the_patience)
{
    for (const auto &optimizer : allOptimizers())
    {
        twinmcs::StepProblem problem = twinmcs_test::sphereProblem();
        problem.fitness = [](const std::vector<double> &) { return 1.0; };
        problem.patience = 7;
        ompl::RNG rng(3);
        const twinmcs::StepResult result = optimizer->minimize(problem, rng, kNever);
        // The first evaluation sets the best; seven more find nothing better.
        BOOST_TEST(result.evaluations == 8u, optimizer->name());
        BOOST_TEST(!result.interrupted, optimizer->name());
    }
}

BOOST_AUTO_TEST_CASE(a_search_with_patience_stops_when_it_runs_out_and_not_before)
{
    for (const auto &optimizer : allOptimizers())
    {
        auto record = std::make_shared<twinmcs_test::Record>();
        twinmcs::StepProblem problem = twinmcs_test::sphereProblem(record);
        problem.patience = 40;
        ompl::RNG rng(11);
        const twinmcs::StepResult result = optimizer->minimize(problem, rng, kNever);
        BOOST_TEST_REQUIRE(result.evaluations == record->values.size(), optimizer->name());
        // Without a patience the same search makes this many evaluations.
        twinmcs::StepProblem unlimited = twinmcs_test::sphereProblem();
        ompl::RNG again(11);
        const twinmcs::StepResult full = optimizer->minimize(unlimited, again, kNever);
        BOOST_TEST(result.evaluations <= full.evaluations, optimizer->name());
        if (result.evaluations < full.evaluations)
            BOOST_TEST(evaluationsSinceBest(record->values) == 40u, optimizer->name());
        else
            BOOST_TEST(evaluationsSinceBest(record->values) <= 40u, optimizer->name());
        BOOST_TEST(result.fitness == twinmcs_test::sphere(result.best), optimizer->name());
    }
}

BOOST_AUTO_TEST_CASE(unchanged_eggs_are_skipped_and_the_result_is_the_same)
{
    const std::vector<std::shared_ptr<twinmcs::StepOptimizer>> layingEggs = {
        std::make_shared<twinmcs::CuckooSearch>(), std::make_shared<twinmcs::ModifiedCuckooSearch>()};
    for (const auto &optimizer : layingEggs)
    {
        auto everyEgg = std::make_shared<twinmcs_test::Record>(), changedEggs = std::make_shared<twinmcs_test::Record>();
        twinmcs::StepProblem plain = twinmcs_test::sphereProblem(everyEgg);
        twinmcs::StepProblem skipping = twinmcs_test::sphereProblem(changedEggs);
        skipping.skipUnchanged = true;
        ompl::RNG a(5), b(5);
        const twinmcs::StepResult all = optimizer->minimize(plain, a, kNever);
        const twinmcs::StepResult fewer = optimizer->minimize(skipping, b, kNever);
        BOOST_TEST(fewer.best == all.best, optimizer->name());
        BOOST_TEST(fewer.fitness == all.fitness, optimizer->name());
        BOOST_TEST(fewer.iterations == all.iterations, optimizer->name());
        BOOST_TEST(fewer.evaluations < all.evaluations, optimizer->name());
        // What was left out are repeats: every point of the skipping search was also evaluated by the plain one,
        // in the same order.
        std::size_t j = 0;
        for (const std::vector<double> &point : changedEggs->points)
        {
            while (j < everyEgg->points.size() && everyEgg->points[j] != point)
                ++j;
            BOOST_TEST_REQUIRE(j < everyEgg->points.size(), optimizer->name());
            ++j;
        }
    }
}
