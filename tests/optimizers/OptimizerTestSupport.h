// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/optimizers/StepOptimizer.h>

#include <boost/test/unit_test.hpp>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

// Shared by the optimiser tests: a shifted sphere problem whose fitness records every point it evaluates.
namespace twinmcs_test
{
    /** The optimum of the test sphere, inside the box [-5, 5]^4. */
    inline const std::vector<double> kOptimum{1.0, -2.0, 0.5, 3.0};

    /** Every point a fitness evaluated, in order, with its value. */
    struct Record
    {
        std::vector<std::vector<double>> points;
        std::vector<double> values;
    };

    /** sum_k (x_k - optimum_k)^2. */
    inline double sphere(const std::vector<double> &x)
    {
        double sum = 0.0;
        for (std::size_t k = 0; k < x.size(); ++k)
        {
            const double d = x[k] - kOptimum[k];
            sum += d * d;
        }
        return sum;
    }

    /**
     * The 4-D shifted sphere on [-5, 5]^4 from the origin. If `record` is non-null the fitness appends every
     * evaluated point and value to it.
     */
    inline twinmcs::StepProblem sphereProblem(const std::shared_ptr<Record> &record = nullptr)
    {
        twinmcs::StepProblem problem;
        problem.lower.assign(4, -5.0);
        problem.upper.assign(4, 5.0);
        problem.initial.assign(4, 0.0);
        problem.fitness = [record](const std::vector<double> &x) {
            const double value = sphere(x);
            if (record)
            {
                record->points.push_back(x);
                record->values.push_back(value);
            }
            return value;
        };
        return problem;
    }

    /** True if every component of `x` is in [lower, upper]. */
    inline bool insideBox(const std::vector<double> &x, const twinmcs::StepProblem &problem)
    {
        if (x.size() != problem.lower.size())
        {
            return false;
        }
        for (std::size_t k = 0; k < x.size(); ++k)
        {
            if (!(x[k] >= problem.lower[k] && x[k] <= problem.upper[k]))
            {
                return false;
            }
        }
        return true;
    }

    /**
     * Checks that `optimizer` makes exactly `budget` fitness evaluations on the sphere for each of `budgets`
     * when the problem sets that evaluation budget (StepProblem::maxEvaluations, whatever the optimiser's
     * iteration budget), is not marked interrupted, and returns the best value it evaluated.
     */
    inline void checkBudgetsAreSpentExactly(const twinmcs::StepOptimizer &optimizer, const std::vector<std::size_t> &budgets)
    {
        const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();
        for (const std::size_t budget : budgets)
        {
            auto record = std::make_shared<Record>();
            twinmcs::StepProblem problem = sphereProblem(record);
            problem.maxEvaluations = budget;
            ompl::RNG rng(3);
            const twinmcs::StepResult result = optimizer.minimize(problem, rng, never);
            BOOST_TEST(result.evaluations == budget, optimizer.name() << " budget " << budget);
            BOOST_TEST(record->points.size() == budget, optimizer.name() << " budget " << budget);
            BOOST_TEST(!result.interrupted, optimizer.name() << " budget " << budget);
            BOOST_TEST(result.fitness == *std::min_element(record->values.begin(), record->values.end()));
        }
    }

    /**
     * Checks that two searches on the sphere from the same seed (77) give the same result, bit for bit, and
     * that one from another seed (78) ends at another point.
     */
    inline void checkSameSeedGivesTheSameResult(const twinmcs::StepOptimizer &optimizer)
    {
        const ompl::base::PlannerTerminationCondition never = ompl::base::plannerNonTerminatingCondition();
        ompl::RNG a(77);
        ompl::RNG b(77);
        ompl::RNG c(78);
        const twinmcs::StepResult first = optimizer.minimize(sphereProblem(), a, never);
        const twinmcs::StepResult second = optimizer.minimize(sphereProblem(), b, never);
        const twinmcs::StepResult other = optimizer.minimize(sphereProblem(), c, never);
        BOOST_TEST(first.best == second.best, boost::test_tools::per_element());
        BOOST_TEST(first.fitness == second.fitness);
        BOOST_TEST(first.evaluations == second.evaluations);
        BOOST_TEST(first.iterations == second.iterations);
        BOOST_TEST(first.interrupted == second.interrupted);
        BOOST_TEST(first.best != other.best);
    }

    /**
     * Runs `optimizer` (seed 31) on the sphere in the box [-1, 1] x [-1, 1] x [0, 0.25] x [0, 0] (a zero-width
     * variable too) from (0.5, -3, 0.1, 0), which lies outside, and checks that the first point evaluated is
     * the initial point clipped onto the box, that every point evaluated and the best lie inside it, and that
     * the result is the least value evaluated. With `expectBoundaryHits`, some points must also lie on the
     * first variable's bounds (the optimiser's steps reach the box and are clipped).
     */
    inline void checkPointsStayInTheBox(const twinmcs::StepOptimizer &optimizer, bool expectBoundaryHits)
    {
        auto record = std::make_shared<Record>();
        twinmcs::StepProblem problem = sphereProblem(record);
        problem.lower = {-1.0, -1.0, 0.0, 0.0};
        problem.upper = {1.0, 1.0, 0.25, 0.0};
        problem.initial = {0.5, -3.0, 0.1, 0.0};
        ompl::RNG rng(31);
        const twinmcs::StepResult result =
            optimizer.minimize(problem, rng, ompl::base::plannerNonTerminatingCondition());
        BOOST_TEST(insideBox(result.best, problem));
        std::size_t onBoundary = 0;
        for (const std::vector<double> &point : record->points)
        {
            BOOST_REQUIRE(insideBox(point, problem));
            onBoundary += point[0] == 1.0 || point[0] == -1.0 ? 1 : 0;
        }
        if (expectBoundaryHits)
            BOOST_TEST(onBoundary > 0u);
        const std::vector<double> clippedInitial{0.5, -1.0, 0.1, 0.0};
        BOOST_REQUIRE(!record->points.empty());
        BOOST_TEST(record->points.front() == clippedInitial, boost::test_tools::per_element());
        BOOST_TEST(result.fitness == *std::min_element(record->values.begin(), record->values.end()));
    }

    /**
     * Runs `optimizer` (seed 8) on the sphere with a termination condition that fires once `evaluations`
     * points were evaluated, checks that it stopped there, marked interrupted, with no worse a value than the
     * initial point's, and returns its result (for the caller's check of the iterations completed).
     */
    inline twinmcs::StepResult interruptedAfter(const twinmcs::StepOptimizer &optimizer, std::size_t evaluations)
    {
        auto record = std::make_shared<Record>();
        const ompl::base::PlannerTerminationCondition ptc(
            [record, evaluations] { return record->points.size() >= evaluations; });
        ompl::RNG rng(8);
        const twinmcs::StepResult result = optimizer.minimize(sphereProblem(record), rng, ptc);
        BOOST_TEST(result.interrupted);
        BOOST_TEST(result.evaluations == evaluations);
        BOOST_REQUIRE(!record->values.empty());
        BOOST_TEST(result.fitness <= record->values.front());
        return result;
    }

    /**
     * Checks that a condition that has already fired still gets the initial point evaluated (once) and
     * returned, with no iteration made.
     */
    inline void checkAFiredConditionReturnsTheInitialPoint(const twinmcs::StepOptimizer &optimizer)
    {
        const ompl::base::PlannerTerminationCondition fired([] { return true; });
        ompl::RNG rng(8);
        const twinmcs::StepResult result = optimizer.minimize(sphereProblem(), rng, fired);
        BOOST_TEST(result.interrupted);
        BOOST_TEST(result.evaluations == 1u);
        BOOST_TEST(result.iterations == 0u);
        BOOST_TEST(result.best == std::vector<double>(4, 0.0), boost::test_tools::per_element());
    }

    /** A predicate for BOOST_CHECK_EXCEPTION: the message contains every one of `parts`. */
    struct MessageHas
    {
        std::vector<std::string> parts;

        bool operator()(const ompl::Exception &e) const
        {
            const std::string what = e.what();
            for (const std::string &part : parts)
            {
                if (what.find(part) == std::string::npos)
                {
                    return false;
                }
            }
            return true;
        }
    };
}  // namespace twinmcs_test
