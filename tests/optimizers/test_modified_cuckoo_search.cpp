// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_optimizers_modified_cuckoo_search
#include <boost/test/unit_test.hpp>

#include "OptimizerTestSupport.h"

#include <twinmcs/optimizers/ModifiedCuckooSearch.h>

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
    using twinmcs::ModifiedCuckooSearch;
    using twinmcs_test::MessageHas;

    /** Seeds OMPL once, before any OMPL object exists. */
    struct SeedOmpl
    {
        SeedOmpl()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(2011);
        }
    };

    const ompl::base::PlannerTerminationCondition kNever = ompl::base::plannerNonTerminatingCondition();

    /**
     * One egg of a recorded search, matched with the nest that laid it. The evaluation order is that of
     * ModifiedCuckooSearch::minimize: n initial nests, then per iteration n global-walk eggs and n
     * local-walk eggs in nest order, each phase followed by greedy replacement (<=).
     */
    struct Egg
    {
        std::size_t iteration;
        bool global;
        std::vector<double> parent;
        std::vector<double> egg;
    };

    /** Replays the greedy selection of a complete recorded search to recover every egg's parent. */
    std::vector<Egg> replay(const twinmcs_test::Record &record, std::size_t n)
    {
        std::vector<std::vector<double>> nests(record.points.begin(), record.points.begin() + n);
        std::vector<double> fitness(record.values.begin(), record.values.begin() + n);
        std::vector<Egg> eggs;
        for (std::size_t e = n; e < record.points.size(); ++e)
        {
            const std::size_t t = (e - n) / (2 * n);
            const std::size_t phase = (e - n) % (2 * n) / n;
            const std::size_t i = (e - n) % n;
            eggs.push_back({t, phase == 0, nests[i], record.points[e]});
            if (record.values[e] <= fitness[i])
            {
                nests[i] = record.points[e];
                fitness[i] = record.values[e];
            }
        }
        return eggs;
    }

    /** The offset of an egg from its parent, normalised by the box widths (the ELR's per-variable scale). */
    double normalizedDistance(const Egg &egg, const std::vector<double> &width)
    {
        double sum = 0.0;
        for (std::size_t k = 0; k < width.size(); ++k)
        {
            const double t = (egg.egg[k] - egg.parent[k]) / width[k];
            sum += t * t;
        }
        return std::sqrt(sum);
    }

    /** The median of |egg_k - parent_k| over the global-walk eggs of one iteration. */
    double medianGlobalOffset(const std::vector<Egg> &eggs, std::size_t iteration)
    {
        std::vector<double> offsets;
        for (const Egg &egg : eggs)
        {
            if (egg.global && egg.iteration == iteration)
            {
                for (std::size_t k = 0; k < egg.egg.size(); ++k)
                {
                    offsets.push_back(std::abs(egg.egg[k] - egg.parent[k]));
                }
            }
        }
        std::nth_element(offsets.begin(), offsets.begin() + offsets.size() / 2, offsets.end());
        return offsets[offsets.size() / 2];
    }

    /** The fraction of components a local-walk egg of one iteration changed (an estimate of p_s). */
    double switchedFraction(const std::vector<Egg> &eggs, std::size_t iteration)
    {
        std::size_t changed = 0;
        std::size_t total = 0;
        for (const Egg &egg : eggs)
        {
            if (!egg.global && egg.iteration == iteration)
            {
                for (std::size_t k = 0; k < egg.egg.size(); ++k)
                {
                    changed += egg.egg[k] != egg.parent[k] ? 1 : 0;
                    ++total;
                }
            }
        }
        return static_cast<double>(changed) / static_cast<double>(total);
    }

    /**
     * A search whose eggs are all rejected (the initial nests score 0, every egg 1), so every egg's parent is
     * an initial nest, with a huge ELR (E = 10^4) so that no egg is redrawn (a redraw would bias the local
     * walk towards fewer switched components) and tiny steps (alphaMax = 1, alpha0 = 0.001) in a box 2000
     * wide so that clipping is negligible: the recorded offsets then show alpha and p_s directly. 200 nests
     * give 800 components per iteration and walk.
     */
    std::vector<Egg> rejectingSearch(ModifiedCuckooSearch mcs, unsigned int seed)
    {
        constexpr std::size_t kNests = 200;
        mcs.setNestCount(kNests);
        mcs.setMaxStepSize(1.0);
        mcs.setInitialStepFraction(0.001);
        mcs.setEggLayingCoefficient(1e4);
        auto record = std::make_shared<twinmcs_test::Record>();
        twinmcs::StepProblem problem = twinmcs_test::sphereProblem(record);
        problem.lower.assign(4, -1000.0);
        problem.upper.assign(4, 1000.0);
        problem.fitness = [record](const std::vector<double> &x) {
            const double value = record->points.size() < kNests ? 0.0 : 1.0;
            record->points.push_back(x);
            record->values.push_back(value);
            return value;
        };
        ompl::RNG rng(seed);
        mcs.minimize(problem, rng, kNever);
        return replay(*record, kNests);
    }
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_SUITE(modified_cuckoo_search)

BOOST_AUTO_TEST_CASE(defaults_are_the_papers)
{
    const ModifiedCuckooSearch mcs;
    BOOST_TEST(std::string(mcs.name()) == "MCS");
    BOOST_TEST(mcs.getNestCount() == 25u);
    BOOST_TEST(mcs.getMaxIterations() == 50u);
    BOOST_TEST(mcs.getInitialSwitchingProbability() == 0.25);
    BOOST_TEST(mcs.getSwitchingClamp() == 0.75);
    BOOST_TEST(mcs.getMaxStepSize() == 20.0);
    BOOST_TEST(mcs.getInitialStepFraction() == 0.1);
    BOOST_TEST(mcs.getInitialStepSize() == 2.0);
    BOOST_TEST(mcs.getLevyExponent() == 1.5);
    BOOST_TEST(mcs.getEggLayingCoefficient() == 5.0);
    BOOST_TEST(mcs.getMinEggs() == 2u);
    BOOST_TEST(mcs.getMaxEggs() == 4u);
    BOOST_TEST(mcs.getMaxRedraws() == 10u);
    BOOST_TEST((mcs.getAlphaUpdate() == ModifiedCuckooSearch::AlphaUpdate::Increasing));
    BOOST_TEST((mcs.getSwitchingUpdate() == ModifiedCuckooSearch::SwitchingUpdate::Paper));
    BOOST_TEST((mcs.getLocalWalkScale() == ModifiedCuckooSearch::LocalWalkScale::Relative));
}

BOOST_AUTO_TEST_CASE(alpha_follows_eq_11_with_its_clamp)
{
    using Update = ModifiedCuckooSearch::AlphaUpdate;
    BOOST_TEST(ModifiedCuckooSearch::nextAlpha(2.0, 50, Update::Increasing, 20.0) == 2.0 * std::exp(0.02),
               boost::test_tools::tolerance(1e-15));
    BOOST_TEST(ModifiedCuckooSearch::nextAlpha(2.0, 50, Update::Decreasing, 20.0) == 2.0 * std::exp(-0.02),
               boost::test_tools::tolerance(1e-15));
    // Over one planning step (Max_ITER = 50 updates) alpha grows by e, about 2.7x, unless clamped.
    double up = 2.0;
    double down = 2.0;
    double clamped = 2.0;
    for (int t = 0; t < 50; ++t)
    {
        up = ModifiedCuckooSearch::nextAlpha(up, 50, Update::Increasing, 20.0);
        down = ModifiedCuckooSearch::nextAlpha(down, 50, Update::Decreasing, 20.0);
        clamped = ModifiedCuckooSearch::nextAlpha(clamped, 50, Update::Increasing, 3.0);
        BOOST_REQUIRE(clamped <= 3.0);
    }
    BOOST_TEST(up == 2.0 * std::exp(1.0), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(down == 2.0 * std::exp(-1.0), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(clamped == 3.0);
}

BOOST_AUTO_TEST_CASE(switching_follows_eq_10_with_its_clamp)
{
    BOOST_TEST(ModifiedCuckooSearch::nextSwitching(0.25, 0.5, 50, 0.75) == 0.25 + 0.5 * 0.25 / 50.0,
               boost::test_tools::tolerance(1e-15));
    BOOST_TEST(ModifiedCuckooSearch::nextSwitching(0.25, 0.0, 50, 0.75) == 0.25);
    BOOST_TEST(ModifiedCuckooSearch::nextSwitching(0.74, 1.0, 1, 0.75) == 0.75);
    // With rand at its supremum every time, 50 updates give 0.25 * 1.02^50, about 0.67: still below 0.75.
    double p = 0.25;
    for (int t = 0; t < 50; ++t)
    {
        p = ModifiedCuckooSearch::nextSwitching(p, 1.0, 50, 0.75);
    }
    BOOST_TEST(p == 0.25 * std::pow(1.02, 50), boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(egg_laying_radius_follows_eq_1)
{
    // The planners' box: 2 s_max = 40 px wide; 25 nests with 3 eggs each out of 75.
    BOOST_TEST(ModifiedCuckooSearch::eggLayingRadius(5.0, 3, 75, 40.0) == 8.0, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(ModifiedCuckooSearch::eggLayingRadius(5.0, 4, 8, 1.0) == 2.5);
}

BOOST_AUTO_TEST_CASE(the_search_applies_the_alpha_schedule)
{
    // Global-walk offsets are alpha * Levy; their median is alpha * 0.63, so the ratio of the medians of the
    // last and first iterations shows the schedule: e^(49/50) = 2.66 increasing, e^(-49/50) = 0.375 decreasing.
    ModifiedCuckooSearch mcs;
    const std::vector<Egg> increasing = rejectingSearch(mcs, 21);
    const double alpha0 = 0.001;
    BOOST_TEST(medianGlobalOffset(increasing, 0) / alpha0 > 0.55);
    BOOST_TEST(medianGlobalOffset(increasing, 0) / alpha0 < 0.72);
    const double up = medianGlobalOffset(increasing, 49) / medianGlobalOffset(increasing, 0);
    BOOST_TEST_MESSAGE("median offset / alpha0 " << medianGlobalOffset(increasing, 0) / alpha0 << ", ratio " << up);
    BOOST_TEST(up > 2.66 * 0.85);
    BOOST_TEST(up < 2.66 * 1.15);

    mcs.setAlphaUpdate(ModifiedCuckooSearch::AlphaUpdate::Decreasing);
    const std::vector<Egg> decreasing = rejectingSearch(mcs, 21);
    const double down = medianGlobalOffset(decreasing, 49) / medianGlobalOffset(decreasing, 0);
    BOOST_TEST_MESSAGE("decreasing ratio " << down);
    BOOST_TEST(down > 0.375 * 0.85);
    BOOST_TEST(down < 0.375 * 1.15);
}

BOOST_AUTO_TEST_CASE(the_search_applies_the_switching_schedule)
{
    // The fraction of components a local egg changes estimates p_s (800 components: about +-0.03).
    ModifiedCuckooSearch mcs;
    const std::vector<Egg> paper = rejectingSearch(mcs, 22);
    BOOST_TEST(std::abs(switchedFraction(paper, 0) - 0.25) < 0.05);
    // Eq. 10 grows p_s by a factor in [1, 1.02^49]; its expected value at the last iteration is about 0.41.
    BOOST_TEST_MESSAGE("switched fractions " << switchedFraction(paper, 0) << " -> " << switchedFraction(paper, 49));
    BOOST_TEST(switchedFraction(paper, 49) > 0.33);
    BOOST_TEST(switchedFraction(paper, 49) < 0.50);

    mcs.setSwitchingUpdate(ModifiedCuckooSearch::SwitchingUpdate::Fixed);
    const std::vector<Egg> fixed = rejectingSearch(mcs, 22);
    BOOST_TEST(std::abs(switchedFraction(fixed, 49) - 0.25) < 0.05);

    mcs.setSwitchingUpdate(ModifiedCuckooSearch::SwitchingUpdate::Paper);
    mcs.setInitialSwitchingProbability(0.9);
    mcs.setSwitchingClamp(0.3);
    const std::vector<Egg> clamped = rejectingSearch(mcs, 22);
    BOOST_TEST(std::abs(switchedFraction(clamped, 0) - 0.3) < 0.05);
    BOOST_TEST(std::abs(switchedFraction(clamped, 49) - 0.3) < 0.05);
}

BOOST_AUTO_TEST_CASE(evaluated_eggs_lie_within_the_egg_laying_radius)
{
    // A small E and a large alpha: most Levy eggs fall outside the ELR and must be redrawn or pulled in.
    // ELR_i = E * eggs_i / sum(eggs) * width <= E * Max_egg / (Max_egg + (n - 1) Min_egg) * width.
    constexpr std::size_t kNests = 5;
    const auto search = [](double coefficient) {
        ModifiedCuckooSearch mcs;
        mcs.setNestCount(kNests);
        mcs.setMaxIterations(40);
        mcs.setMaxStepSize(5.0);
        mcs.setInitialStepFraction(1.0);
        mcs.setEggLayingCoefficient(coefficient);
        auto record = std::make_shared<twinmcs_test::Record>();
        ompl::RNG rng(404);
        const twinmcs::StepResult result = mcs.minimize(twinmcs_test::sphereProblem(record), rng, kNever);
        BOOST_REQUIRE_EQUAL(record->points.size(), result.evaluations);
        return replay(*record, kNests);
    };
    const std::vector<double> width(4, 10.0);
    const double bound = 0.5 * 4.0 / (4.0 + (kNests - 1) * 2.0);

    double largest = 0.0;
    for (const Egg &egg : search(0.5))
    {
        largest = std::max(largest, normalizedDistance(egg, width));
    }
    BOOST_TEST_MESSAGE("largest normalised egg distance " << largest << ", bound " << bound);
    BOOST_TEST(largest <= bound * (1.0 + 1e-12));
    BOOST_TEST(largest > 0.5 * bound);

    // The check is not vacuous: with a huge radius the same walks go beyond that bound.
    double unconstrained = 0.0;
    for (const Egg &egg : search(1000.0))
    {
        unconstrained = std::max(unconstrained, normalizedDistance(egg, width));
    }
    BOOST_TEST_MESSAGE("without the ELR " << unconstrained);
    BOOST_TEST(unconstrained > bound);
}

BOOST_AUTO_TEST_CASE(minimizes_a_shifted_sphere)
{
    // A pure optimisation test: the box is 10 wide, so alphaMax = 1 (alpha0 = 0.1, a hundredth of the box,
    // growing by e over the run); 2000 iterations, so Eq. 10-11 (n = Max_ITER) change slowly. The other
    // parameters are the defaults.
    ModifiedCuckooSearch mcs;
    mcs.setMaxIterations(2000);
    mcs.setMaxStepSize(1.0);
    ompl::RNG rng(12345);
    const twinmcs::StepResult result = mcs.minimize(twinmcs_test::sphereProblem(), rng, kNever);
    BOOST_TEST_MESSAGE("MCS sphere fitness " << result.fitness);
    BOOST_TEST(result.fitness < 1e-6);
    BOOST_TEST(result.fitness == twinmcs_test::sphere(result.best));
    for (std::size_t k = 0; k < 4; ++k)
    {
        BOOST_TEST(std::abs(result.best[k] - twinmcs_test::kOptimum[k]) < 1e-3);
    }
    BOOST_TEST(!result.interrupted);
    BOOST_TEST(result.iterations == 2000u);
}

BOOST_AUTO_TEST_CASE(same_seed_gives_the_same_result)
{
    ModifiedCuckooSearch mcs;
    mcs.setMaxStepSize(2.0);
    twinmcs_test::checkSameSeedGivesTheSameResult(mcs);
}

BOOST_AUTO_TEST_CASE(counts_two_n_evaluations_per_iteration_for_every_reading)
{
    using AlphaUpdate = ModifiedCuckooSearch::AlphaUpdate;
    using SwitchingUpdate = ModifiedCuckooSearch::SwitchingUpdate;
    using LocalWalkScale = ModifiedCuckooSearch::LocalWalkScale;
    for (const AlphaUpdate alpha : {AlphaUpdate::Increasing, AlphaUpdate::Decreasing})
    {
        for (const SwitchingUpdate switching : {SwitchingUpdate::Paper, SwitchingUpdate::Fixed})
        {
            for (const LocalWalkScale scale : {LocalWalkScale::Relative, LocalWalkScale::Literal})
            {
                ModifiedCuckooSearch mcs;
                mcs.setNestCount(3);
                mcs.setMaxIterations(17);
                mcs.setAlphaUpdate(alpha);
                mcs.setSwitchingUpdate(switching);
                mcs.setLocalWalkScale(scale);
                auto record = std::make_shared<twinmcs_test::Record>();
                const twinmcs::StepProblem problem = twinmcs_test::sphereProblem(record);
                ompl::RNG rng(6);
                const twinmcs::StepResult result = mcs.minimize(problem, rng, kNever);
                BOOST_TEST(result.iterations == 17u);
                BOOST_TEST(result.evaluations == 3u + 2u * 3u * 17u);
                BOOST_TEST(record->points.size() == result.evaluations);
                BOOST_TEST(!result.interrupted);
                BOOST_TEST(twinmcs_test::insideBox(result.best, problem));
                BOOST_TEST(result.fitness <= record->values.front());
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(every_point_is_inside_the_box_and_the_best_is_the_minimum_seen)
{
    ModifiedCuckooSearch mcs;  // alphaMax = 20 on a box 2 wide: the walks hit the box all the time
    mcs.setInitialStepFraction(1.0);
    mcs.setLocalWalkScale(ModifiedCuckooSearch::LocalWalkScale::Literal);
    twinmcs_test::checkPointsStayInTheBox(mcs, false);
}

BOOST_AUTO_TEST_CASE(the_termination_condition_interrupts)
{
    ModifiedCuckooSearch mcs;
    mcs.setMaxIterations(1000);
    const twinmcs::StepResult result = twinmcs_test::interruptedAfter(mcs, 160);
    BOOST_TEST(result.iterations == 2u);
    twinmcs_test::checkAFiredConditionReturnsTheInitialPoint(mcs);
}

BOOST_AUTO_TEST_CASE(invalid_parameters_throw_naming_the_parameter_and_value)
{
    ModifiedCuckooSearch mcs;
    BOOST_CHECK_EXCEPTION(mcs.setNestCount(2), ompl::Exception, (MessageHas{{"nestCount", "2"}}));
    BOOST_CHECK_EXCEPTION(mcs.setMaxIterations(0), ompl::Exception, (MessageHas{{"maxIterations", "0"}}));
    BOOST_CHECK_EXCEPTION(mcs.setInitialSwitchingProbability(0.0), ompl::Exception,
                          (MessageHas{{"initialSwitchingProbability", "0"}}));
    BOOST_CHECK_EXCEPTION(mcs.setInitialSwitchingProbability(1.25), ompl::Exception,
                          (MessageHas{{"initialSwitchingProbability", "1.25"}}));
    BOOST_CHECK_EXCEPTION(mcs.setSwitchingClamp(-0.5), ompl::Exception, (MessageHas{{"switchingClamp", "-0.5"}}));
    BOOST_CHECK_EXCEPTION(mcs.setMaxStepSize(0.0), ompl::Exception, (MessageHas{{"maxStepSize", "0"}}));
    BOOST_CHECK_EXCEPTION(mcs.setMaxStepSize(std::numeric_limits<double>::infinity()), ompl::Exception,
                          (MessageHas{{"maxStepSize", "inf"}}));
    BOOST_CHECK_EXCEPTION(mcs.setInitialStepFraction(1.5), ompl::Exception,
                          (MessageHas{{"initialStepFraction", "1.5"}}));
    BOOST_CHECK_EXCEPTION(mcs.setLevyExponent(2.0), ompl::Exception, (MessageHas{{"levyExponent", "2"}}));
    BOOST_CHECK_EXCEPTION(mcs.setEggLayingCoefficient(-5.0), ompl::Exception,
                          (MessageHas{{"eggLayingCoefficient", "-5"}}));
    BOOST_CHECK_EXCEPTION(mcs.setEggRange(0, 4), ompl::Exception, (MessageHas{{"minEggs = 0", "maxEggs = 4"}}));
    BOOST_CHECK_EXCEPTION(mcs.setEggRange(5, 4), ompl::Exception, (MessageHas{{"minEggs = 5", "maxEggs = 4"}}));
    // A failed setter leaves the value unchanged; a valid one takes.
    BOOST_TEST(mcs.getNestCount() == 25u);
    BOOST_TEST(mcs.getMinEggs() == 2u);
    BOOST_TEST(mcs.getMaxEggs() == 4u);
    mcs.setEggRange(3, 3);
    BOOST_TEST(mcs.getMinEggs() == 3u);
    BOOST_TEST(mcs.getMaxEggs() == 3u);
    mcs.setMaxStepSize(10.0);
    mcs.setInitialStepFraction(0.5);
    BOOST_TEST(mcs.getInitialStepSize() == 5.0);
}

BOOST_AUTO_TEST_CASE(invalid_problems_throw)
{
    const ModifiedCuckooSearch mcs;
    ompl::RNG rng(1);
    twinmcs::StepProblem sizes = twinmcs_test::sphereProblem();
    sizes.upper.push_back(1.0);
    BOOST_CHECK_EXCEPTION(mcs.minimize(sizes, rng, kNever), ompl::Exception, (MessageHas{{"same size"}}));
    twinmcs::StepProblem inverted = twinmcs_test::sphereProblem();
    inverted.upper[1] = -7.0;
    BOOST_CHECK_EXCEPTION(mcs.minimize(inverted, rng, kNever), ompl::Exception, (MessageHas{{"variable 1", "-7"}}));
}

BOOST_AUTO_TEST_CASE(an_evaluation_budget_replaces_the_iteration_budget)
{
    // 337 is not a multiple of the 2n evaluations of an iteration; 10 is below the population size.
    twinmcs::ModifiedCuckooSearch optimizer;
    optimizer.setMaxIterations(1);
    twinmcs_test::checkBudgetsAreSpentExactly(optimizer, {337, 10});
}

BOOST_AUTO_TEST_SUITE_END()
