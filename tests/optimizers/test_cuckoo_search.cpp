// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_optimizers_cuckoo_search
#include <boost/test/unit_test.hpp>

#include "OptimizerTestSupport.h"

#include <twinmcs/optimizers/CuckooSearch.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace
{
    using twinmcs_test::MessageHas;

    /** Seeds OMPL once, before any OMPL object exists. */
    struct SeedOmpl
    {
        SeedOmpl()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(2009);
        }
    };

    const ompl::base::PlannerTerminationCondition kNever = ompl::base::plannerNonTerminatingCondition();
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_SUITE(cuckoo_search)

BOOST_AUTO_TEST_CASE(defaults_are_yangs)
{
    const twinmcs::CuckooSearch cs;
    BOOST_TEST(std::string(cs.name()) == "CS");
    BOOST_TEST(cs.getNestCount() == 25u);
    BOOST_TEST(cs.getDiscoveryProbability() == 0.25);
    BOOST_TEST(cs.getLevyExponent() == 1.5);
    BOOST_TEST(cs.getStepScale() == 0.01);
    BOOST_TEST(cs.getMaxIterations() == 50u);
}

BOOST_AUTO_TEST_CASE(minimizes_a_shifted_sphere)
{
    twinmcs::CuckooSearch cs;
    cs.setMaxIterations(2000);
    ompl::RNG rng(12345);
    const twinmcs::StepResult result = cs.minimize(twinmcs_test::sphereProblem(), rng, kNever);
    BOOST_TEST_MESSAGE("CS sphere fitness " << result.fitness);
    BOOST_TEST(result.fitness < 1e-6);
    BOOST_TEST(result.fitness == twinmcs_test::sphere(result.best));
    BOOST_REQUIRE_EQUAL(result.best.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k)
    {
        BOOST_TEST(std::abs(result.best[k] - twinmcs_test::kOptimum[k]) < 1e-3);
    }
    BOOST_TEST(!result.interrupted);
    BOOST_TEST(result.iterations == 2000u);
}

BOOST_AUTO_TEST_CASE(same_seed_gives_the_same_result)
{
    twinmcs::CuckooSearch cs;
    twinmcs_test::checkSameSeedGivesTheSameResult(cs);
}

BOOST_AUTO_TEST_CASE(counts_two_n_evaluations_per_iteration)
{
    twinmcs::CuckooSearch cs;
    cs.setNestCount(7);
    cs.setMaxIterations(13);
    auto record = std::make_shared<twinmcs_test::Record>();
    ompl::RNG rng(5);
    const twinmcs::StepResult result = cs.minimize(twinmcs_test::sphereProblem(record), rng, kNever);
    BOOST_TEST(result.iterations == 13u);
    BOOST_TEST(result.evaluations == 7u + 2u * 7u * 13u);
    BOOST_TEST(record->points.size() == result.evaluations);
    BOOST_TEST(!result.interrupted);
}

BOOST_AUTO_TEST_CASE(every_point_is_inside_the_box_and_the_best_is_the_minimum_seen)
{
    twinmcs::CuckooSearch cs;
    cs.setStepScale(5.0);  // large steps, so that clipping is exercised
    twinmcs_test::checkPointsStayInTheBox(cs, true);
}

BOOST_AUTO_TEST_CASE(the_termination_condition_interrupts)
{
    twinmcs::CuckooSearch cs;
    cs.setMaxIterations(1000);
    const twinmcs::StepResult result = twinmcs_test::interruptedAfter(cs, 160);
    // 25 to start, then 50 per iteration: 160 evaluations complete 2 iterations.
    BOOST_TEST(result.iterations == 2u);
}

BOOST_AUTO_TEST_CASE(a_fired_condition_still_returns_the_initial_point)
{
    const twinmcs::CuckooSearch cs;
    twinmcs_test::checkAFiredConditionReturnsTheInitialPoint(cs);
}

BOOST_AUTO_TEST_CASE(invalid_parameters_throw_naming_the_parameter_and_value)
{
    twinmcs::CuckooSearch cs;
    BOOST_CHECK_EXCEPTION(cs.setNestCount(1), ompl::Exception, (MessageHas{{"nestCount", "1"}}));
    BOOST_CHECK_EXCEPTION(cs.setDiscoveryProbability(0.0), ompl::Exception,
                          (MessageHas{{"discoveryProbability", "0"}}));
    BOOST_CHECK_EXCEPTION(cs.setDiscoveryProbability(1.5), ompl::Exception,
                          (MessageHas{{"discoveryProbability", "1.5"}}));
    BOOST_CHECK_EXCEPTION(cs.setLevyExponent(2.5), ompl::Exception, (MessageHas{{"levyExponent", "2.5"}}));
    BOOST_CHECK_EXCEPTION(cs.setStepScale(-0.01), ompl::Exception, (MessageHas{{"stepScale", "-0.01"}}));
    BOOST_CHECK_EXCEPTION(cs.setStepScale(std::nan("")), ompl::Exception, (MessageHas{{"stepScale", "nan"}}));
    BOOST_CHECK_EXCEPTION(cs.setMaxIterations(0), ompl::Exception, (MessageHas{{"maxIterations", "0"}}));
    // A failed setter leaves the value unchanged.
    BOOST_TEST(cs.getNestCount() == 25u);
    BOOST_TEST(cs.getDiscoveryProbability() == 0.25);
    BOOST_TEST(cs.getLevyExponent() == 1.5);
    cs.setLevyExponent(1.2);
    BOOST_TEST(cs.getLevyExponent() == 1.2);
}

BOOST_AUTO_TEST_CASE(invalid_problems_throw)
{
    const twinmcs::CuckooSearch cs;
    ompl::RNG rng(1);
    twinmcs::StepProblem sizes = twinmcs_test::sphereProblem();
    sizes.initial.pop_back();
    BOOST_CHECK_EXCEPTION(cs.minimize(sizes, rng, kNever), ompl::Exception, (MessageHas{{"same size"}}));
    twinmcs::StepProblem inverted = twinmcs_test::sphereProblem();
    inverted.lower[2] = 6.0;
    BOOST_CHECK_EXCEPTION(cs.minimize(inverted, rng, kNever), ompl::Exception, (MessageHas{{"variable 2", "6"}}));
    twinmcs::StepProblem empty;
    empty.fitness = twinmcs_test::sphere;
    BOOST_CHECK_THROW(cs.minimize(empty, rng, kNever), ompl::Exception);
    twinmcs::StepProblem noFitness = twinmcs_test::sphereProblem();
    noFitness.fitness = nullptr;
    BOOST_CHECK_THROW(cs.minimize(noFitness, rng, kNever), ompl::Exception);
}

BOOST_AUTO_TEST_CASE(an_evaluation_budget_replaces_the_iteration_budget)
{
    // 337 is not a multiple of the 2n evaluations of an iteration; 10 is below the population size.
    twinmcs::CuckooSearch optimizer;
    optimizer.setMaxIterations(1);
    twinmcs_test::checkBudgetsAreSpentExactly(optimizer, {337, 10});
}

BOOST_AUTO_TEST_SUITE_END()
