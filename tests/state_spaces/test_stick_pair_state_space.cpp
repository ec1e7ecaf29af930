// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_state_spaces_stick_pair
#include <boost/test/unit_test.hpp>

#include <twinmcs/state_spaces/StickPairStateSpace.h>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
    constexpr double kPi = boost::math::constants::pi<double>();

    // The paper's geometry: robot radius 5, stick width 10, length 20, tolerance 0.5.
    constexpr double kRadius = 5.0;
    constexpr double kWidth = 10.0;
    constexpr double kLength = 20.0;
    constexpr double kTolerance = 0.5;

    double reachAt(double separation)
    {
        return std::max(0.5 * separation + kRadius, std::hypot(0.5 * separation, 0.5 * kWidth));
    }

    /** Seeds OMPL once, before any OMPL object exists. */
    struct SeedOmpl
    {
        SeedOmpl()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            ompl::RNG::setSeed(4242);
        }
    };

    twinmcs::StickPairStateSpacePtr makeSpace()
    {
        auto space = std::make_shared<twinmcs::StickPairStateSpace>(kLength, kTolerance, reachAt(kLength + kTolerance));
        space->setCenterBounds(0.0, 0.0, 550.0, 400.0);
        space->setup();
        return space;
    }

    using State = twinmcs::StickPairStateSpace::StateType;

    void setState(State *s, double x, double y, double heading, double separation)
    {
        s->setCenter(x, y);
        s->setHeading(heading);
        s->setSeparation(separation);
    }

    /** A point fixed to the pair, in body coordinates that scale with the separation as the pair's parts do. */
    struct BodyPoint
    {
        double alongHalfSeparation;  // multiple of separation / 2 along the axis
        double along;                // px along the axis, independent of the separation
        double across;               // px across the axis
    };

    /** Points of both discs (boundary and interior) and of the stick rectangle. */
    std::vector<BodyPoint> bodyPoints()
    {
        std::vector<BodyPoint> points;
        for (double side : {-1.0, 1.0})
        {
            points.push_back({side, 0.0, 0.0});
            for (int k = 0; k < 16; ++k)
            {
                const double phi = 2.0 * kPi * k / 16.0;
                for (double rho : {0.5, 1.0})
                {
                    points.push_back({side, rho * kRadius * std::cos(phi), rho * kRadius * std::sin(phi)});
                }
            }
        }
        for (int a = -4; a <= 4; ++a)
        {
            for (int b = -2; b <= 2; ++b)
            {
                points.push_back({a / 4.0, 0.0, b / 2.0 * 0.5 * kWidth});
            }
        }
        return points;
    }

    Eigen::Vector2d worldPoint(const State *s, const BodyPoint &p)
    {
        const Eigen::Vector2d axis(std::cos(s->heading()), std::sin(s->heading()));
        const Eigen::Vector2d normal(-axis.y(), axis.x());
        return s->center() + (p.alongHalfSeparation * 0.5 * s->separation() + p.along) * axis + p.across * normal;
    }

    /** The largest displacement from `from` of any sampled body point over a fine sampling of the motion. */
    double maxDisplacement(const ompl::base::StateSpace &space, const State *from, const State *to,
                           const std::vector<BodyPoint> &points)
    {
        ompl::base::State *mid = space.allocState();
        double worst = 0.0;
        constexpr int kSamples = 100;
        for (int k = 1; k <= kSamples; ++k)
        {
            space.interpolate(from, to, static_cast<double>(k) / kSamples, mid);
            for (const BodyPoint &p : points)
            {
                worst = std::max(worst, (worldPoint(mid->as<State>(), p) - worldPoint(from, p)).norm());
            }
        }
        space.freeState(mid);
        return worst;
    }

    /** Whether the heading component lies within the SO2 subspace's bounds. */
    bool headingInBounds(const twinmcs::StickPairStateSpace &space, const State *s)
    {
        return space.getSubspace(twinmcs::StickPairStateSpace::kHeading)
            ->satisfiesBounds(s->components[twinmcs::StickPairStateSpace::kHeading]);
    }

    bool messageContains(const ompl::Exception &e, const std::string &text)
    {
        return std::string(e.what()).find(text) != std::string::npos;
    }
}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(SeedOmpl);

BOOST_AUTO_TEST_SUITE(stick_pair_state_space)

BOOST_AUTO_TEST_CASE(sanity_checks_pass)
{
    auto space = makeSpace();
    BOOST_CHECK_NO_THROW(space->sanityChecks());
    BOOST_CHECK_EQUAL(space->getDimension(), 4u);
    BOOST_CHECK_EQUAL(space->getSubspaceCount(), 3u);
    BOOST_CHECK_CLOSE(space->getSubspaceWeight(twinmcs::StickPairStateSpace::kCenter), 1.0, 1e-12);
    BOOST_CHECK_CLOSE(space->getSubspaceWeight(twinmcs::StickPairStateSpace::kHeading), 15.25, 1e-12);
    BOOST_CHECK_CLOSE(space->getSubspaceWeight(twinmcs::StickPairStateSpace::kSeparation), 0.5, 1e-12);
    BOOST_CHECK(space->getName().rfind("StickPair", 0) == 0);
    BOOST_CHECK(space->isLocked());
}

BOOST_AUTO_TEST_CASE(allocated_states_are_pair_states)
{
    auto space = makeSpace();
    ompl::base::State *s = space->allocState();
    BOOST_CHECK(dynamic_cast<State *>(s) != nullptr);
    space->freeState(s);
}

BOOST_AUTO_TEST_CASE(interpolation_midpoint_across_the_seam)
{
    auto space = makeSpace();
    ompl::base::ScopedState<twinmcs::StickPairStateSpace> a(space), b(space), m(space);
    setState(a.get(), 100.0, 200.0, kPi - 0.1, 19.6);
    setState(b.get(), 140.0, 170.0, -kPi + 0.3, 20.4);
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    BOOST_CHECK_CLOSE(m->centerX(), 120.0, 1e-9);
    BOOST_CHECK_CLOSE(m->centerY(), 185.0, 1e-9);
    BOOST_CHECK_CLOSE(m->separation(), 20.0, 1e-9);
    // The shorter arc from pi - 0.1 to -pi + 0.3 is +0.4 rad through the seam, so the midpoint is pi + 0.1,
    // i.e. -pi + 0.1.
    BOOST_CHECK_SMALL(std::remainder(m->heading() - (-kPi + 0.1), 2.0 * kPi), 1e-9);
    BOOST_CHECK(space->satisfiesBounds(m.get()));

    // A quarter of the way, the other direction (from b to a): heading -pi + 0.3 - 0.1.
    space->interpolate(b.get(), a.get(), 0.25, m.get());
    BOOST_CHECK_SMALL(std::remainder(m->heading() - (-kPi + 0.2), 2.0 * kPi), 1e-9);
    BOOST_CHECK_CLOSE(m->separation(), 20.2, 1e-9);

    // Headings on the same side: plain linear interpolation.
    setState(a.get(), 0.0, 0.0, 0.2, 20.0);
    setState(b.get(), 0.0, 0.0, 1.0, 20.0);
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    BOOST_CHECK_CLOSE(m->heading(), 0.6, 1e-9);
}

BOOST_AUTO_TEST_CASE(interpolation_matches_plan_rule)
{
    // FORMATS.md section 2: centre and separation linear, heading along the shorter arc.
    auto space = makeSpace();
    auto sampler = space->allocStateSampler();
    ompl::base::ScopedState<twinmcs::StickPairStateSpace> a(space), b(space), m(space);
    for (int trial = 0; trial < 500; ++trial)
    {
        sampler->sampleUniform(a.get());
        sampler->sampleUniform(b.get());
        const double u = (trial % 11) / 10.0;
        space->interpolate(a.get(), b.get(), u, m.get());
        const Eigen::Vector2d center = (1.0 - u) * a->center() + u * b->center();
        const double dh = std::remainder(b->heading() - a->heading(), 2.0 * kPi);
        BOOST_CHECK_SMALL((m->center() - center).norm(), 1e-9);
        BOOST_CHECK_SMALL(m->separation() - ((1.0 - u) * a->separation() + u * b->separation()), 1e-9);
        BOOST_CHECK_SMALL(std::remainder(m->heading() - (a->heading() + u * dh), 2.0 * kPi), 1e-9);
        BOOST_CHECK(space->satisfiesBounds(m.get()));
    }
}

BOOST_AUTO_TEST_CASE(distance_is_the_weighted_sum)
{
    auto space = makeSpace();
    ompl::base::ScopedState<twinmcs::StickPairStateSpace> a(space), b(space);
    setState(a.get(), 10.0, 20.0, kPi - 0.1, 19.6);
    setState(b.get(), 13.0, 24.0, -kPi + 0.3, 20.4);
    BOOST_CHECK_CLOSE(space->distance(a.get(), b.get()), 5.0 + 15.25 * 0.4 + 0.5 * 0.8, 1e-9);
}

BOOST_AUTO_TEST_CASE(robots_round_trip)
{
    auto space = makeSpace();
    ompl::base::ScopedState<twinmcs::StickPairStateSpace> s(space);
    const Eigen::Vector2d i(40.0, 60.0), j(60.0, 60.0);
    s->setRobots(i, j);
    BOOST_CHECK_SMALL((s->center() - Eigen::Vector2d(50.0, 60.0)).norm(), 1e-12);
    BOOST_CHECK_SMALL(s->heading(), 1e-12);
    BOOST_CHECK_CLOSE(s->separation(), 20.0, 1e-12);
    BOOST_CHECK_SMALL((s->robotI() - i).norm(), 1e-12);
    BOOST_CHECK_SMALL((s->robotJ() - j).norm(), 1e-12);

    // j to the left of i: heading pi, stored as -pi (OMPL's SO2 bounds are [-pi, pi)).
    s->setRobots(j, i);
    BOOST_CHECK_CLOSE(s->heading(), -kPi, 1e-12);
    BOOST_CHECK(headingInBounds(*space, s.get()));
    BOOST_CHECK(space->satisfiesBounds(s.get()));
    BOOST_CHECK_SMALL((s->robotI() - j).norm(), 1e-12);
    BOOST_CHECK(space->satisfiesBounds(s.get()));

    ompl::RNG rng;
    for (int trial = 0; trial < 200; ++trial)
    {
        const Eigen::Vector2d pi(rng.uniformReal(0.0, 550.0), rng.uniformReal(0.0, 400.0));
        const double h = rng.uniformReal(-4.0 * kPi, 4.0 * kPi);
        const double sep = rng.uniformReal(kLength - kTolerance, kLength + kTolerance);
        const Eigen::Vector2d pj = pi + sep * Eigen::Vector2d(std::cos(h), std::sin(h));
        s->setRobots(pi, pj);
        BOOST_CHECK_SMALL((s->robotI() - pi).norm(), 1e-9);
        BOOST_CHECK_SMALL((s->robotJ() - pj).norm(), 1e-9);
        BOOST_CHECK_CLOSE(s->separation(), sep, 1e-9);
        BOOST_CHECK(s->heading() >= -kPi && s->heading() < kPi);
        BOOST_CHECK(headingInBounds(*space, s.get()));
    }
}

BOOST_AUTO_TEST_CASE(set_heading_wraps)
{
    auto space = makeSpace();
    ompl::base::ScopedState<twinmcs::StickPairStateSpace> s(space);
    s->setHeading(3.0 * kPi / 2.0);
    BOOST_CHECK_CLOSE(s->heading(), -kPi / 2.0, 1e-9);
    s->setHeading(-kPi);
    BOOST_CHECK_CLOSE(s->heading(), -kPi, 1e-12);
    s->setHeading(kPi);
    BOOST_CHECK_CLOSE(s->heading(), -kPi, 1e-12);
    BOOST_CHECK(headingInBounds(*space, s.get()));
    s->setHeading(-5.0 * kPi / 2.0);
    BOOST_CHECK_CLOSE(s->heading(), -kPi / 2.0, 1e-9);
    s->setHeading(0.5);
    BOOST_CHECK_CLOSE(s->heading(), 0.5, 1e-12);
}

BOOST_AUTO_TEST_CASE(distance_bounds_the_motion_of_every_point)
{
    auto space = makeSpace();
    auto sampler = space->allocStateSampler();
    const std::vector<BodyPoint> points = bodyPoints();
    ompl::base::ScopedState<twinmcs::StickPairStateSpace> a(space), b(space);
    double tightest = 0.0;
    double worstExcess = -1.0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        sampler->sampleUniform(a.get());
        // Mostly short motions (where the bound is tight), some long ones.
        if (trial % 3 == 0)
        {
            sampler->sampleUniform(b.get());
        }
        else
        {
            sampler->sampleUniformNear(b.get(), a.get(), 2.0 + trial % 7);
        }
        const double d = space->distance(a.get(), b.get());
        const double moved = maxDisplacement(*space, a.get(), b.get(), points);
        worstExcess = std::max(worstExcess, moved - d);
        if (d > 0.0)
        {
            tightest = std::max(tightest, moved / d);
        }
    }
    BOOST_CHECK_LE(worstExcess, 1e-9);
    // The bound is attained for pure rotations at the largest separation; be sure the test exercises it.
    setState(a.get(), 200.0, 200.0, 0.3, kLength + kTolerance);
    setState(b.get(), 200.0, 200.0, 0.3 + 1e-3, kLength + kTolerance);
    const double d = space->distance(a.get(), b.get());
    const double moved = maxDisplacement(*space, a.get(), b.get(), points);
    BOOST_CHECK_LE(moved, d);
    BOOST_CHECK_GT(moved, 0.999 * d);
    BOOST_CHECK_GT(tightest, 0.5);
}

BOOST_AUTO_TEST_CASE(constructor_rejects_bad_arguments)
{
    const double reach = reachAt(kLength + kTolerance);
    BOOST_CHECK_EXCEPTION(twinmcs::StickPairStateSpace(kLength, -0.5, reach), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "-0.5"); });
    BOOST_CHECK_EXCEPTION(twinmcs::StickPairStateSpace(kLength, 0.0, reach), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "tolerance"); });
    BOOST_CHECK_EXCEPTION(twinmcs::StickPairStateSpace(0.25, kTolerance, reach), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "0.25"); });
    BOOST_CHECK_EXCEPTION(twinmcs::StickPairStateSpace(kLength, kTolerance, 7.5), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "7.5"); });
    BOOST_CHECK_EXCEPTION(twinmcs::StickPairStateSpace(std::nan(""), kTolerance, reach), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "nan"); });
    BOOST_CHECK_NO_THROW(twinmcs::StickPairStateSpace(kLength, kTolerance, 0.5 * (kLength + kTolerance)));

    twinmcs::StickPairStateSpace space(kLength, kTolerance, reach);
    BOOST_CHECK_EXCEPTION(space.setCenterBounds(10.0, 0.0, 3.5, 400.0), ompl::Exception,
                          [](const ompl::Exception &e) { return messageContains(e, "3.5"); });
}

BOOST_AUTO_TEST_CASE(sampled_states_stay_in_bounds)
{
    auto space = makeSpace();
    auto sampler = space->allocStateSampler();
    ompl::base::ScopedState<twinmcs::StickPairStateSpace> s(space), near(space);
    setState(near.get(), 2.0, 398.0, kPi - 0.01, kLength + kTolerance);
    for (int trial = 0; trial < 1000; ++trial)
    {
        sampler->sampleUniform(s.get());
        BOOST_CHECK(space->satisfiesBounds(s.get()));
        BOOST_CHECK(s->centerX() >= 0.0 && s->centerX() <= 550.0);
        BOOST_CHECK(s->centerY() >= 0.0 && s->centerY() <= 400.0);
        BOOST_CHECK(s->separation() >= kLength - kTolerance && s->separation() <= kLength + kTolerance);
        sampler->sampleUniformNear(s.get(), near.get(), 10.0);
        BOOST_CHECK(space->satisfiesBounds(s.get()));
    }
}

BOOST_AUTO_TEST_CASE(projection_is_the_centre)
{
    auto space = makeSpace();
    const ompl::base::ProjectionEvaluatorPtr &projection = space->getDefaultProjection();
    BOOST_REQUIRE(projection);
    BOOST_CHECK_EQUAL(projection->getDimension(), 2u);
    BOOST_REQUIRE_EQUAL(projection->getCellSizes().size(), 2u);
    BOOST_CHECK_CLOSE(projection->getCellSizes()[0], 550.0 / 20.0, 1e-9);
    BOOST_CHECK_CLOSE(projection->getCellSizes()[1], 400.0 / 20.0, 1e-9);
    ompl::base::ScopedState<twinmcs::StickPairStateSpace> s(space);
    setState(s.get(), 123.0, 45.0, 1.0, 20.0);
    Eigen::VectorXd p(2);
    projection->project(s.get(), p);
    BOOST_CHECK_CLOSE(p[0], 123.0, 1e-12);
    BOOST_CHECK_CLOSE(p[1], 45.0, 1e-12);
}

BOOST_AUTO_TEST_SUITE_END()
