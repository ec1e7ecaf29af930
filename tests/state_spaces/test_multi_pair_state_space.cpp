// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_state_spaces_multi_pair
#include <boost/test/unit_test.hpp>

#include <twinmcs/state_spaces/MultiPairStateSpace.h>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <string>

namespace
{
    constexpr double kLength = 20.0;
    constexpr double kTolerance = 0.5;
    constexpr double kReach = 15.25;

    /** Seeds OMPL once, before any OMPL object exists. */
    struct SeedOmpl
    {
        SeedOmpl()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(1717);
        }
    };

    twinmcs::MultiPairStateSpacePtr makeSpace(unsigned int pairs)
    {
        auto space = std::make_shared<twinmcs::MultiPairStateSpace>(pairs, kLength, kTolerance, kReach);
        space->setCenterBounds(0.0, 0.0, 550.0, 400.0);
        space->setup();
        return space;
    }

    bool messageContains(const ompl::Exception &e, const std::string &text)
    {
        return std::string(e.what()).find(text) != std::string::npos;
    }
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_SUITE(multi_pair_state_space)

BOOST_AUTO_TEST_CASE(sanity_checks_pass)
{
    for (unsigned int pairs : {1u, 2u, 3u})
    {
        auto space = makeSpace(pairs);
        BOOST_CHECK_NO_THROW(space->sanityChecks());
        BOOST_CHECK_EQUAL(space->pairCount(), pairs);
        BOOST_CHECK_EQUAL(space->getDimension(), 4u * pairs);
        BOOST_CHECK(space->isLocked());
        for (unsigned int k = 0; k < pairs; ++k)
        {
            BOOST_CHECK_CLOSE(space->getSubspaceWeight(k), 1.0, 1e-12);
            BOOST_CHECK(space->getSubspace(k) == space->pairSpace(k));
            BOOST_CHECK_CLOSE(space->pairSpace(k)->reach(), kReach, 1e-12);
        }
    }
}

BOOST_AUTO_TEST_CASE(states_and_distance)
{
    auto space = makeSpace(2);
    ompl::base::ScopedState<twinmcs::MultiPairStateSpace> a(space), b(space), m(space);
    BOOST_CHECK(dynamic_cast<twinmcs::MultiPairStateSpace::StateType *>(a.get()) != nullptr);
    a->pair(0)->setRobots({40.0, 60.0}, {60.0, 60.0});
    a->pair(1)->setRobots({40.0, 340.0}, {60.0, 340.0});
    b->pair(0)->setRobots({43.0, 64.0}, {63.0, 64.0});
    b->pair(1)->setRobots({40.0, 340.0}, {60.0, 340.0});
    BOOST_CHECK_CLOSE(space->distance(a.get(), b.get()), 5.0, 1e-9);
    BOOST_CHECK_CLOSE(space->distance(a.get(), b.get()),
                      space->pairSpace(0)->distance(a->pair(0), b->pair(0)) +
                          space->pairSpace(1)->distance(a->pair(1), b->pair(1)),
                      1e-9);
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    BOOST_CHECK_CLOSE(m->pair(0)->centerX(), 51.5, 1e-9);
    BOOST_CHECK_CLOSE(m->pair(0)->centerY(), 62.0, 1e-9);
    BOOST_CHECK_CLOSE(m->pair(1)->centerY(), 340.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(sampled_states_stay_in_bounds)
{
    auto space = makeSpace(3);
    auto sampler = space->allocStateSampler();
    ompl::base::ScopedState<twinmcs::MultiPairStateSpace> s(space);
    for (int trial = 0; trial < 500; ++trial)
    {
        sampler->sampleUniform(s.get());
        BOOST_CHECK(space->satisfiesBounds(s.get()));
        for (unsigned int k = 0; k < 3; ++k)
        {
            BOOST_CHECK(s->pair(k)->centerX() >= 0.0 && s->pair(k)->centerX() <= 550.0);
            BOOST_CHECK(s->pair(k)->centerY() >= 0.0 && s->pair(k)->centerY() <= 400.0);
        }
    }
}

BOOST_AUTO_TEST_CASE(projection_dimensions)
{
    for (unsigned int pairs : {1u, 2u, 3u})
    {
        auto space = makeSpace(pairs);
        const ompl::base::ProjectionEvaluatorPtr &projection = space->getDefaultProjection();
        BOOST_REQUIRE(projection);
        const unsigned int dim = pairs == 1 ? 2u : 4u;
        BOOST_CHECK_EQUAL(projection->getDimension(), dim);
        BOOST_REQUIRE_EQUAL(projection->getCellSizes().size(), dim);
        BOOST_CHECK_CLOSE(projection->getCellSizes()[0], 550.0 / 20.0, 1e-9);
        BOOST_CHECK_CLOSE(projection->getCellSizes()[1], 400.0 / 20.0, 1e-9);

        ompl::base::ScopedState<twinmcs::MultiPairStateSpace> s(space);
        for (unsigned int k = 0; k < pairs; ++k)
        {
            s->pair(k)->setCenter(10.0 + k, 20.0 + k);
            s->pair(k)->setHeading(0.0);
            s->pair(k)->setSeparation(kLength);
        }
        Eigen::VectorXd p(dim);
        projection->project(s.get(), p);
        for (unsigned int k = 0; 2 * k < dim; ++k)
        {
            BOOST_CHECK_CLOSE(p[2 * k], 10.0 + k, 1e-12);
            BOOST_CHECK_CLOSE(p[2 * k + 1], 20.0 + k, 1e-12);
        }
    }
}

BOOST_AUTO_TEST_CASE(constructor_rejects_bad_arguments)
{
    BOOST_CHECK_EXCEPTION(twinmcs::MultiPairStateSpace(0, kLength, kTolerance, kReach), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "given 0"); });
    BOOST_CHECK_EXCEPTION(twinmcs::MultiPairStateSpace(2, kLength, -1.5, kReach), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "-1.5"); });
    twinmcs::MultiPairStateSpace space(2, kLength, kTolerance, kReach);
    BOOST_CHECK_EXCEPTION(space.pairSpace(2), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "given 2"); });
}

BOOST_AUTO_TEST_SUITE_END()
