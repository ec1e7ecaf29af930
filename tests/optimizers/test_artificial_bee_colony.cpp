// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_optimizers_artificial_bee_colony
#include <boost/test/unit_test.hpp>

#include "OptimizerTestSupport.h"

#include <twinmcs/optimizers/ArtificialBeeColony.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace
{
    using twinmcs::ArtificialBeeColony;
    using twinmcs_test::MessageHas;

    /** Seeds OMPL once, before any OMPL object exists. */
    struct SeedOmpl
    {
        SeedOmpl()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(2007);
        }
    };

    const ompl::base::PlannerTerminationCondition kNever = ompl::base::plannerNonTerminatingCondition();

    /** The number of coordinates in which a and b differ. */
    std::size_t differences(const std::vector<double> &a, const std::vector<double> &b)
    {
        std::size_t count = 0;
        for (std::size_t k = 0; k < a.size(); ++k)
        {
            count += a[k] != b[k] ? 1 : 0;
        }
        return count;
    }

    /**
     * Scout draws among the recorded points: after the first `sources` (the initial sources), a point that
     * differs from every earlier point in at least two coordinates. An employed or onlooker move changes one
     * coordinate of a source, and every source is an earlier evaluated point, so only a draw in the box can
     * do that.
     */
    std::size_t scoutDraws(const twinmcs_test::Record &record, std::size_t sources)
    {
        std::size_t draws = 0;
        for (std::size_t e = sources; e < record.points.size(); ++e)
        {
            bool derived = false;
            for (std::size_t earlier = 0; earlier < e && !derived; ++earlier)
            {
                derived = differences(record.points[e], record.points[earlier]) <= 1;
            }
            draws += derived ? 0 : 1;
        }
        return draws;
    }
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_SUITE(artificial_bee_colony)

BOOST_AUTO_TEST_CASE(defaults_are_the_papers)
{
    const ArtificialBeeColony abc;
    BOOST_TEST(std::string(abc.name()) == "ABCO");
    BOOST_TEST(abc.getFoodSourceCount() == 25u);
    BOOST_TEST(abc.getTrialLimit() == 10u);
    BOOST_TEST(abc.getMaxIterations() == 50u);
    BOOST_TEST(ArtificialBeeColony::quality(0.0) == 1.0);
    BOOST_TEST(ArtificialBeeColony::quality(3.0) == 0.25);
    BOOST_TEST(ArtificialBeeColony::quality(-2.0) == 3.0);
    BOOST_TEST(ArtificialBeeColony::quality(std::numeric_limits<double>::infinity()) == 0.0);
}

BOOST_AUTO_TEST_CASE(minimizes_a_shifted_sphere)
{
    ArtificialBeeColony abc;
    abc.setMaxIterations(1000);
    ompl::RNG rng(12345);
    const twinmcs::StepResult result = abc.minimize(twinmcs_test::sphereProblem(), rng, kNever);
    BOOST_TEST_MESSAGE("ABCO sphere fitness after 1000 cycles: " << result.fitness);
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

BOOST_AUTO_TEST_CASE(same_seed_gives_the_same_result)
{
    const ArtificialBeeColony abc;
    twinmcs_test::checkSameSeedGivesTheSameResult(abc);
}

BOOST_AUTO_TEST_CASE(counts_two_sn_evaluations_per_cycle_without_scouts)
{
    ArtificialBeeColony abc;
    abc.setFoodSourceCount(7);
    abc.setMaxIterations(13);
    abc.setTrialLimit(1000);  // no scout can fire in 13 cycles
    auto record = std::make_shared<twinmcs_test::Record>();
    ompl::RNG rng(5);
    const twinmcs::StepResult result = abc.minimize(twinmcs_test::sphereProblem(record), rng, kNever);
    BOOST_TEST(result.iterations == 13u);
    BOOST_TEST(result.evaluations == 7u + 2u * 7u * 13u);
    BOOST_TEST(record->points.size() == result.evaluations);
    BOOST_TEST(scoutDraws(*record, 7) == 0u);
    BOOST_TEST(!result.interrupted);
}

BOOST_AUTO_TEST_CASE(scouts_fire_within_the_default_budget_on_a_flat_fitness)
{
    // On a flat fitness no move is an improvement: every source gains one trial from its employed bee and
    // (all qualities equal, p = 1) one from its onlooker each cycle, so the counters reach the limit of 10
    // after cycle 5 and one scout fires in each of the cycles 5..50.
    const ArtificialBeeColony abc;
    auto record = std::make_shared<twinmcs_test::Record>();
    twinmcs::StepProblem problem = twinmcs_test::sphereProblem(record);
    problem.fitness = [record](const std::vector<double> &x) {
        record->points.push_back(x);
        record->values.push_back(1.0);
        return 1.0;
    };
    ompl::RNG rng(21);
    const twinmcs::StepResult result = abc.minimize(problem, rng, kNever);
    const std::size_t scouts = scoutDraws(*record, 25);
    BOOST_TEST_MESSAGE("ABCO: " << scouts << " scout draws in 50 cycles on a flat fitness");
    BOOST_TEST(scouts == 46u);
    BOOST_TEST(result.evaluations == 25u + 2u * 25u * 50u + scouts);
    BOOST_TEST(result.iterations == 50u);
}

BOOST_AUTO_TEST_CASE(a_scout_does_not_lose_the_best_point)
{
    // A deceptive fitness: 0 at the initial point only, 1 elsewhere. The initial source never improves, so
    // its counter grows fastest and a scout abandons it; the search must still return it.
    const ArtificialBeeColony abc;
    auto record = std::make_shared<twinmcs_test::Record>();
    twinmcs::StepProblem problem = twinmcs_test::sphereProblem(record);
    problem.initial = {0.5, 0.25, -1.0, 2.0};
    const std::vector<double> initial = problem.initial;
    problem.fitness = [record, initial](const std::vector<double> &x) {
        const double value = x == initial ? 0.0 : 1.0;
        record->points.push_back(x);
        record->values.push_back(value);
        return value;
    };
    ompl::RNG rng(4);
    const twinmcs::StepResult result = abc.minimize(problem, rng, kNever);
    BOOST_TEST(result.best == initial, boost::test_tools::per_element());
    BOOST_TEST(result.fitness == 0.0);
    BOOST_TEST(scoutDraws(*record, 25) > 0u);
    // The initial source is gone: no move of the last cycle starts from it (a move changes one coordinate).
    const std::size_t lastCycle = record->points.size() - 2 * 25 - 1;
    for (std::size_t e = lastCycle; e < record->points.size(); ++e)
    {
        BOOST_TEST(differences(record->points[e], initial) > 1u, "evaluation " << e);
    }
}

BOOST_AUTO_TEST_CASE(every_point_is_inside_the_box_and_the_best_is_the_minimum_seen)
{
    const ArtificialBeeColony abc;
    twinmcs_test::checkPointsStayInTheBox(abc, true);
}

BOOST_AUTO_TEST_CASE(moves_change_a_variable_of_positive_width)
{
    // Three of the four variables are fixed by the box: were the moved variable drawn among all four, three
    // moves in four would re-evaluate their source unchanged.
    const ArtificialBeeColony abc;
    auto record = std::make_shared<twinmcs_test::Record>();
    twinmcs::StepProblem problem = twinmcs_test::sphereProblem(record);
    problem.lower = {-5.0, 0.0, 0.0, 0.0};
    problem.upper = {5.0, 0.0, 0.0, 0.0};
    problem.initial = {0.0, 0.0, 0.0, 0.0};
    ompl::RNG rng(6);
    const twinmcs::StepResult result = abc.minimize(problem, rng, kNever);
    std::size_t unchanged = 0;
    for (std::size_t e = 25; e < record->points.size(); ++e)
    {
        const auto end = record->points.begin() + static_cast<std::ptrdiff_t>(e);
        unchanged += std::find(record->points.begin(), end, record->points[e]) != end ? 1 : 0;
    }
    BOOST_TEST_MESSAGE("ABCO: " << unchanged << " of " << record->points.size() - 25 << " moves repeat a point");
    BOOST_TEST(unchanged * 20 < record->points.size());
    BOOST_TEST(std::abs(result.best[0] - twinmcs_test::kOptimum[0]) < 1e-3);
}

BOOST_AUTO_TEST_CASE(an_evaluation_budget_is_spent_exactly)
{
    const ArtificialBeeColony abc;
    twinmcs_test::checkBudgetsAreSpentExactly(abc, {337, 10, 1, 5000});
    // A budget beyond the cycle budget's 25 + 50 * 50 (+ scouts) evaluations runs past 50 cycles.
    twinmcs::StepProblem problem = twinmcs_test::sphereProblem();
    problem.maxEvaluations = 5000;
    ompl::RNG rng(3);
    BOOST_TEST(abc.minimize(problem, rng, kNever).iterations > 50u);
}

BOOST_AUTO_TEST_CASE(the_termination_condition_interrupts)
{
    ArtificialBeeColony abc;
    abc.setMaxIterations(1000);
    const twinmcs::StepResult result = twinmcs_test::interruptedAfter(abc, 160);
    // 25 to start, then 50 (or 51) per cycle: 160 evaluations complete 2 cycles.
    BOOST_TEST(result.iterations == 2u);
}

BOOST_AUTO_TEST_CASE(a_fired_condition_still_returns_the_initial_point)
{
    const ArtificialBeeColony abc;
    twinmcs_test::checkAFiredConditionReturnsTheInitialPoint(abc);
}

BOOST_AUTO_TEST_CASE(invalid_parameters_throw_naming_the_parameter_and_value)
{
    ArtificialBeeColony abc;
    BOOST_CHECK_EXCEPTION(abc.setFoodSourceCount(1), ompl::Exception, (MessageHas{{"foodSourceCount", "1"}}));
    BOOST_CHECK_EXCEPTION(abc.setTrialLimit(0), ompl::Exception, (MessageHas{{"trialLimit", "0"}}));
    BOOST_CHECK_EXCEPTION(abc.setMaxIterations(0), ompl::Exception, (MessageHas{{"maxIterations", "0"}}));
    // A failed setter leaves the value unchanged.
    BOOST_TEST(abc.getFoodSourceCount() == 25u);
    BOOST_TEST(abc.getTrialLimit() == 10u);
    BOOST_TEST(abc.getMaxIterations() == 50u);
    abc.setFoodSourceCount(2);
    abc.setTrialLimit(1);
    BOOST_TEST(abc.getFoodSourceCount() == 2u);
    BOOST_TEST(abc.getTrialLimit() == 1u);
}

BOOST_AUTO_TEST_CASE(invalid_problems_throw)
{
    const ArtificialBeeColony abc;
    ompl::RNG rng(1);
    twinmcs::StepProblem inverted = twinmcs_test::sphereProblem();
    inverted.lower[2] = 6.0;
    BOOST_CHECK_EXCEPTION(abc.minimize(inverted, rng, kNever), ompl::Exception, (MessageHas{{"variable 2", "6"}}));
    twinmcs::StepProblem empty;
    empty.fitness = twinmcs_test::sphere;
    BOOST_CHECK_THROW(abc.minimize(empty, rng, kNever), ompl::Exception);
}

BOOST_AUTO_TEST_SUITE_END()
