// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_optimizers_levy_flight
#include <boost/test/unit_test.hpp>

#include <twinmcs/optimizers/LevyFlight.h>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace
{
    /** Seeds OMPL once, before any OMPL object exists. */
    struct SeedOmpl
    {
        SeedOmpl()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(1509);
        }
    };

    bool messageContains(const ompl::Exception &e, const std::string &text)
    {
        return std::string(e.what()).find(text) != std::string::npos;
    }

    /** The statistics of |step| over `count` steps from a fixed seed. */
    struct TailFigures
    {
        double median;
        double beyond10;
        double beyond100;
    };

    TailFigures tailFigures(double beta, std::size_t count, unsigned int seed)
    {
        const twinmcs::LevyFlight levy(beta);
        ompl::RNG rng(seed);
        std::vector<double> magnitudes(count);
        for (double &m : magnitudes)
        {
            m = std::abs(levy.sample(rng));
        }
        const auto beyond = [&magnitudes](double limit) {
            return std::count_if(magnitudes.begin(), magnitudes.end(), [limit](double m) { return m > limit; });
        };
        const auto beyond10 = beyond(10.0);
        const auto beyond100 = beyond(100.0);
        std::nth_element(magnitudes.begin(), magnitudes.begin() + count / 2, magnitudes.end());
        const double total = static_cast<double>(count);
        return {magnitudes[count / 2], static_cast<double>(beyond10) / total, static_cast<double>(beyond100) / total};
    }
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_SUITE(levy_flight)

BOOST_AUTO_TEST_CASE(mantegna_sigma_matches_the_reference_value)
{
    BOOST_TEST(twinmcs::mantegnaSigma(1.5) == 0.6965745025576967, boost::test_tools::tolerance(1e-15));
    // beta = 1 is the Cauchy case: Gamma(2) sin(pi/2) / (Gamma(1) * 1 * 2^0) = 1.
    BOOST_TEST(twinmcs::mantegnaSigma(1.0) == 1.0, boost::test_tools::tolerance(1e-15));
    const twinmcs::LevyFlight levy(1.5);
    BOOST_TEST(levy.beta() == 1.5);
    BOOST_TEST(levy.sigma() == 0.6965745025576967, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(steps_have_the_published_heavy_tail)
{
    // The figures for beta = 1.5 in docs/algorithms.md (Per-step optimisers): median |step| about 0.63, about
    // 1.3 % beyond 10, about 0.04 % beyond 100 (measured here: 0.631, 1.25 %, 0.039 %). The power-law tail
    // P(|s| > x) ~ x^-1.5 makes the two tail fractions differ by about 10^1.5 = 32.
    const TailFigures figures = tailFigures(1.5, 1000000, 20240601);
    BOOST_TEST_MESSAGE("median " << figures.median << ", beyond 10 " << figures.beyond10 << ", beyond 100 "
                                 << figures.beyond100);
    BOOST_TEST(figures.median >= 0.60);
    BOOST_TEST(figures.median <= 0.66);
    BOOST_TEST(figures.beyond10 >= 0.010);
    BOOST_TEST(figures.beyond10 <= 0.016);
    BOOST_TEST(figures.beyond100 >= 0.0002);
    BOOST_TEST(figures.beyond100 <= 0.0007);
}

BOOST_AUTO_TEST_CASE(a_smaller_beta_has_a_heavier_tail)
{
    const TailFigures heavy = tailFigures(1.0, 200000, 7);
    const TailFigures light = tailFigures(1.9, 200000, 7);
    BOOST_TEST(heavy.beyond10 > 2.0 * light.beyond10);
}

BOOST_AUTO_TEST_CASE(steps_are_finite_symmetric_and_deterministic)
{
    const twinmcs::LevyFlight levy(1.5);
    ompl::RNG a(99);
    ompl::RNG b(99);
    std::size_t positive = 0;
    constexpr std::size_t kCount = 200000;
    for (std::size_t k = 0; k < kCount; ++k)
    {
        const double step = levy.sample(a);
        BOOST_REQUIRE(std::isfinite(step));
        BOOST_REQUIRE_EQUAL(step, levy.sample(b));
        positive += step > 0.0 ? 1 : 0;
    }
    // Binomial(200000, 0.5) has a standard deviation of about 224; allow about 5 of them.
    BOOST_TEST(std::abs(static_cast<double>(positive) - kCount / 2.0) < 1100.0);
}

BOOST_AUTO_TEST_CASE(beta_outside_mantegnas_range_throws)
{
    for (const double beta : {0.0, -1.0, 2.0, 2.5, std::nan("")})
    {
        BOOST_CHECK_EXCEPTION(twinmcs::LevyFlight{beta}, ompl::Exception,
                              [](const ompl::Exception &e) { return messageContains(e, "beta"); });
    }
    BOOST_CHECK_EXCEPTION(twinmcs::mantegnaSigma(2.5), ompl::Exception, [](const ompl::Exception &e) {
        return messageContains(e, "beta") && messageContains(e, "2.5");
    });
    BOOST_CHECK_EXCEPTION(twinmcs::LevyFlight{2.0}, ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "given 2"); });
}

BOOST_AUTO_TEST_SUITE_END()
