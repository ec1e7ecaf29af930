// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_optimizers_imperialist_firefly_search
#include <boost/test/unit_test.hpp>

#include "OptimizerTestSupport.h"

#include <twinmcs/optimizers/ImperialistFireflySearch.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace
{
    using twinmcs::ImperialistFireflySearch;
    using twinmcs_test::MessageHas;

    /** Seeds OMPL once, before any OMPL object exists. */
    struct SeedOmpl
    {
        SeedOmpl()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(2016);
        }
    };

    const ompl::base::PlannerTerminationCondition kNever = ompl::base::plannerNonTerminatingCondition();

    /** The evaluations of a search of `iterations` iterations on the sphere from seed `seed`. */
    std::size_t evaluationsAfter(ImperialistFireflySearch icfa, std::size_t iterations, std::uint_fast32_t seed)
    {
        icfa.setMaxIterations(iterations);
        ompl::RNG rng(seed);
        return icfa.minimize(twinmcs_test::sphereProblem(), rng, kNever).evaluations;
    }
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_SUITE(imperialist_firefly_search)

BOOST_AUTO_TEST_CASE(defaults_are_the_papers)
{
    const ImperialistFireflySearch icfa;
    BOOST_TEST(std::string(icfa.name()) == "ICFA");
    BOOST_TEST(icfa.getCountryCount() == 25u);
    BOOST_TEST(icfa.getImperialistCount() == 4u);
    BOOST_TEST(icfa.getMaxIterations() == 50u);
    BOOST_TEST(icfa.getBeta0() == 1.0);
    BOOST_TEST(icfa.getBetaMin() == 0.2);
    BOOST_TEST(icfa.getGamma() == 1.0);
    BOOST_TEST(icfa.getRandomization() == 0.5);
    BOOST_TEST((icfa.getRandomWalk() == ImperialistFireflySearch::RandomWalk::Position));
    BOOST_TEST(icfa.getRevolutionProbability() == 0.05);
    BOOST_TEST(icfa.getRevolutionScale() == 0.1);
    BOOST_TEST(icfa.getRevolutionFraction() == 0.1);
    BOOST_TEST(icfa.getColonyCostWeight() == 0.2);
    BOOST_TEST(icfa.getPowerExponent() == 1.0);
}

BOOST_AUTO_TEST_CASE(minimizes_a_shifted_sphere)
{
    ImperialistFireflySearch icfa;
    icfa.setMaxIterations(1000);
    ompl::RNG rng(12345);
    const twinmcs::StepResult result = icfa.minimize(twinmcs_test::sphereProblem(), rng, kNever);
    BOOST_TEST_MESSAGE("ICFA sphere fitness after 1000 iterations: " << result.fitness);
    BOOST_TEST(result.fitness < 1e-6);
    BOOST_TEST(result.fitness == twinmcs_test::sphere(result.best));
    BOOST_REQUIRE_EQUAL(result.best.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k)
    {
        BOOST_TEST(std::abs(result.best[k] - twinmcs_test::kOptimum[k]) < 1e-3);
    }
    BOOST_TEST(!result.interrupted);
    BOOST_TEST(result.iterations == 1000u);
}

BOOST_AUTO_TEST_CASE(the_fixed_random_walk_also_minimizes)
{
    ImperialistFireflySearch icfa;
    icfa.setRandomWalk(ImperialistFireflySearch::RandomWalk::Fixed);
    icfa.setRandomization(0.01);
    icfa.setMaxIterations(1000);
    ompl::RNG rng(12345);
    const twinmcs::StepResult result = icfa.minimize(twinmcs_test::sphereProblem(), rng, kNever);
    BOOST_TEST_MESSAGE("ICFA (fixed walk, a_FA = 0.01) sphere fitness after 1000 iterations: " << result.fitness);
    BOOST_TEST(result.fitness < 1e-2);
}

BOOST_AUTO_TEST_CASE(same_seed_gives_the_same_result)
{
    const ImperialistFireflySearch icfa;
    twinmcs_test::checkSameSeedGivesTheSameResult(icfa);
}

BOOST_AUTO_TEST_CASE(one_evaluation_per_colony_and_iteration)
{
    // 7 countries, 2 imperialists: 7 to start, then 5 colonies move in the first iteration.
    ImperialistFireflySearch icfa;
    icfa.setCountryCount(7);
    icfa.setImperialistCount(2);
    icfa.setMaxIterations(1);
    auto record = std::make_shared<twinmcs_test::Record>();
    ompl::RNG rng(5);
    const twinmcs::StepResult result = icfa.minimize(twinmcs_test::sphereProblem(record), rng, kNever);
    BOOST_TEST(result.iterations == 1u);
    BOOST_TEST(result.evaluations == 7u + 5u);
    BOOST_TEST(record->points.size() == result.evaluations);
    // More imperialists than countries allow: one colony is kept.
    icfa.setImperialistCount(50);
    ompl::RNG rng2(5);
    BOOST_TEST(icfa.minimize(twinmcs_test::sphereProblem(), rng2, kNever).evaluations == 7u + 1u);
}

BOOST_AUTO_TEST_CASE(empires_are_absorbed_until_one_is_left)
{
    // Absorption shows in the count: an iteration evaluates every colony, N - (empires) of them. With 4
    // empires that is 21; once every other empire is absorbed, 24.
    const ImperialistFireflySearch icfa;
    BOOST_TEST(evaluationsAfter(icfa, 1, 99) == 25u + 21u);
    const std::size_t late = evaluationsAfter(icfa, 301, 99) - evaluationsAfter(icfa, 300, 99);
    BOOST_TEST(late == 24u);

    // And the countries gather around the one imperialist: most colonies of the last iteration are close
    // to the best point.
    ImperialistFireflySearch longer;
    longer.setMaxIterations(300);
    auto record = std::make_shared<twinmcs_test::Record>();
    ompl::RNG rng(99);
    const twinmcs::StepResult result = longer.minimize(twinmcs_test::sphereProblem(record), rng, kNever);
    std::size_t near = 0;
    for (std::size_t e = record->points.size() - 24; e < record->points.size(); ++e)
    {
        double d2 = 0.0;
        for (std::size_t k = 0; k < 4; ++k)
        {
            d2 += (record->points[e][k] - result.best[k]) * (record->points[e][k] - result.best[k]);
        }
        near += std::sqrt(d2) < 1e-3 ? 1 : 0;
    }
    BOOST_TEST_MESSAGE("ICFA: " << near << " of the last 24 colonies within 1e-3 of the best");
    BOOST_TEST(near >= 16u);  // two thirds; four empires of about 6 colonies each would leave at most ~8
}

BOOST_AUTO_TEST_CASE(every_point_is_inside_the_box_and_the_best_is_the_minimum_seen)
{
    ImperialistFireflySearch icfa;
    icfa.setRandomWalk(ImperialistFireflySearch::RandomWalk::Fixed);
    icfa.setRandomization(3.0);  // large steps, so that clipping is exercised
    icfa.setRevolutionProbability(0.5);
    twinmcs_test::checkPointsStayInTheBox(icfa, true);
}

BOOST_AUTO_TEST_CASE(an_evaluation_budget_is_spent_exactly)
{
    const ImperialistFireflySearch icfa;
    twinmcs_test::checkBudgetsAreSpentExactly(icfa, {337, 10, 1, 5000});
    // A budget beyond the iteration budget's 25 + 50 * 21 evaluations runs past 50 iterations.
    twinmcs::StepProblem problem = twinmcs_test::sphereProblem();
    problem.maxEvaluations = 5000;
    ompl::RNG rng(3);
    BOOST_TEST(icfa.minimize(problem, rng, kNever).iterations > 50u);
}

BOOST_AUTO_TEST_CASE(the_termination_condition_interrupts)
{
    ImperialistFireflySearch icfa;
    icfa.setMaxIterations(1000);
    const twinmcs::StepResult result = twinmcs_test::interruptedAfter(icfa, 160);
    BOOST_TEST(result.iterations < 7u);
}

BOOST_AUTO_TEST_CASE(a_fired_condition_still_returns_the_initial_point)
{
    const ImperialistFireflySearch icfa;
    twinmcs_test::checkAFiredConditionReturnsTheInitialPoint(icfa);
}

BOOST_AUTO_TEST_CASE(invalid_parameters_throw_naming_the_parameter_and_value)
{
    ImperialistFireflySearch icfa;
    BOOST_CHECK_EXCEPTION(icfa.setCountryCount(1), ompl::Exception, (MessageHas{{"countryCount", "1"}}));
    BOOST_CHECK_EXCEPTION(icfa.setImperialistCount(0), ompl::Exception, (MessageHas{{"imperialistCount", "0"}}));
    BOOST_CHECK_EXCEPTION(icfa.setMaxIterations(0), ompl::Exception, (MessageHas{{"maxIterations", "0"}}));
    BOOST_CHECK_EXCEPTION(icfa.setBeta0(1.5), ompl::Exception, (MessageHas{{"beta0", "1.5"}}));
    BOOST_CHECK_EXCEPTION(icfa.setBeta0(-0.1), ompl::Exception, (MessageHas{{"beta0", "-0.1"}}));
    BOOST_CHECK_EXCEPTION(icfa.setBetaMin(2.0), ompl::Exception, (MessageHas{{"betaMin", "2"}}));
    BOOST_CHECK_EXCEPTION(icfa.setBetaMin(std::nan("")), ompl::Exception, (MessageHas{{"betaMin", "nan"}}));
    BOOST_CHECK_EXCEPTION(icfa.setGamma(-1.0), ompl::Exception, (MessageHas{{"gamma", "-1"}}));
    BOOST_CHECK_EXCEPTION(icfa.setGamma(std::numeric_limits<double>::infinity()), ompl::Exception,
                          (MessageHas{{"gamma", "inf"}}));
    BOOST_CHECK_EXCEPTION(icfa.setRandomization(-0.5), ompl::Exception, (MessageHas{{"randomization", "-0.5"}}));
    BOOST_CHECK_EXCEPTION(icfa.setRevolutionProbability(1.25), ompl::Exception,
                          (MessageHas{{"revolutionProbability", "1.25"}}));
    BOOST_CHECK_EXCEPTION(icfa.setRevolutionScale(0.0), ompl::Exception, (MessageHas{{"revolutionScale", "0"}}));
    BOOST_CHECK_EXCEPTION(icfa.setRevolutionFraction(0.0), ompl::Exception,
                          (MessageHas{{"revolutionFraction", "0"}}));
    BOOST_CHECK_EXCEPTION(icfa.setRevolutionFraction(1.5), ompl::Exception,
                          (MessageHas{{"revolutionFraction", "1.5"}}));
    BOOST_CHECK_EXCEPTION(icfa.setColonyCostWeight(-0.2), ompl::Exception,
                          (MessageHas{{"colonyCostWeight", "-0.2"}}));
    BOOST_CHECK_EXCEPTION(icfa.setPowerExponent(0.0), ompl::Exception, (MessageHas{{"powerExponent", "0"}}));
    // A failed setter leaves the value unchanged; the bounds of the ranges are accepted.
    BOOST_TEST(icfa.getCountryCount() == 25u);
    BOOST_TEST(icfa.getBeta0() == 1.0);
    BOOST_TEST(icfa.getGamma() == 1.0);
    icfa.setBeta0(0.0);
    icfa.setBetaMin(1.0);
    icfa.setGamma(0.0);
    icfa.setRevolutionProbability(1.0);
    icfa.setRevolutionFraction(1.0);
    icfa.setColonyCostWeight(0.0);
    BOOST_TEST(icfa.getBeta0() == 0.0);
    BOOST_TEST(icfa.getBetaMin() == 1.0);
    BOOST_TEST(icfa.getRevolutionFraction() == 1.0);
}

BOOST_AUTO_TEST_CASE(invalid_problems_throw)
{
    const ImperialistFireflySearch icfa;
    ompl::RNG rng(1);
    twinmcs::StepProblem sizes = twinmcs_test::sphereProblem();
    sizes.initial.pop_back();
    BOOST_CHECK_EXCEPTION(icfa.minimize(sizes, rng, kNever), ompl::Exception, (MessageHas{{"same size"}}));
    twinmcs::StepProblem noFitness = twinmcs_test::sphereProblem();
    noFitness.fitness = nullptr;
    BOOST_CHECK_THROW(icfa.minimize(noFitness, rng, kNever), ompl::Exception);
}

BOOST_AUTO_TEST_SUITE_END()
