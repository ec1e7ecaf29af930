// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE certified_motion_validator
#include <boost/test/unit_test.hpp>

#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/state_spaces/StickPairStateSpace.h>
#include <twinmcs/validity/CertifiedMotionValidator.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

using namespace twinmcs;

namespace
{
    struct Seeded
    {
        Seeded()
        {
            static const bool once = [] {
                ompl::RNG::setSeed(11);
                ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
                return true;
            }();
            (void)once;
        }
    };

    Scenario world(std::vector<Obstacle> obstacles)
    {
        return Scenario("motion", WorldBounds(0, 0, 200, 200), RobotSpec(5), StickSpec(20, 10), 2.0,
                        std::move(obstacles), {PairSpec("p", {Vec2(20, 20), Vec2(40, 20)}, {Vec2(160, 20), Vec2(180, 20)})});
    }

    void setPose(ompl::base::State *s, double x, double y, double heading)
    {
        auto *st = s->as<StickPairStateSpace::StateType>();
        st->setCenter(x, y);
        st->setHeading(heading);
        st->setSeparation(20);
    }
}  // namespace

BOOST_GLOBAL_FIXTURE(Seeded);

BOOST_AUTO_TEST_CASE(refuses_translation_tunnelling_through_thin_wall)
{
    // A wall 1 px thick at x = 100; both end states are far from it, the straight motion crosses it.
    const ScenarioSetup setup(world({Obstacle::rectangle(Vec2(100, 100), Vec2(1, 150), 0.0)}));
    const auto &si = setup.spaceInformation();
    ompl::base::State *a = si->allocState(), *b = si->allocState();
    setPose(a, 60, 100, 0.0);
    setPose(b, 140, 100, 0.0);
    BOOST_TEST(si->isValid(a));
    BOOST_TEST(si->isValid(b));
    BOOST_TEST(!si->checkMotion(a, b));
    std::pair<ompl::base::State *, double> last(si->allocState(), 0.0);
    BOOST_TEST(!si->checkMotion(a, b, last));
    // The last valid state is before the wall: its right-most point (disc j) is left of x = 99.5.
    const auto *lv = last.first->as<StickPairStateSpace::StateType>();
    BOOST_TEST(lv->robotJ().x() + 5.0 < 99.5);
    BOOST_TEST(si->isValid(last.first));
    BOOST_TEST(last.second < 1.0);
    // The same motion well below the wall's lower end is fine.
    setPose(a, 60, 12, 0.0);
    setPose(b, 140, 12, 0.0);
    BOOST_TEST(si->checkMotion(a, b));
    si->freeState(a);
    si->freeState(b);
    si->freeState(last.first);
}

BOOST_AUTO_TEST_CASE(refuses_rotation_sweeping_stick_through_small_obstacle)
{
    // A circle of radius 1 at distance 8 from the stick centre, at 45 degrees: the stick (half-length 10,
    // half-width 5) is clear of it at heading 0 and at heading pi/2 but sweeps through it in between.
    const Vec2 c(100, 100);
    const Vec2 obstacle = c + 9.0 * Vec2(std::cos(M_PI / 4), std::sin(M_PI / 4));
    const ScenarioSetup setup(world({Obstacle::circle(obstacle, 1.0)}));
    const auto &si = setup.spaceInformation();
    ompl::base::State *a = si->allocState(), *b = si->allocState();
    setPose(a, c.x(), c.y(), 0.0);
    setPose(b, c.x(), c.y(), M_PI / 2);
    BOOST_TEST(si->isValid(a));
    BOOST_TEST(si->isValid(b));
    BOOST_TEST(!si->checkMotion(a, b));
    // Turning the other way round (the shorter arc from 0 to -pi/2) misses it.
    setPose(b, c.x(), c.y(), -M_PI / 2);
    BOOST_TEST(si->checkMotion(a, b));
    si->freeState(a);
    si->freeState(b);
}

BOOST_AUTO_TEST_CASE(accepts_clear_motion_and_refuses_touching)
{
    const ScenarioSetup setup(world({Obstacle::rectangle(Vec2(100, 100), Vec2(20, 20), 0.0)}));
    const auto &si = setup.spaceInformation();
    ompl::base::State *a = si->allocState(), *b = si->allocState();
    // Pass under the square (bottom edge y = 90): stick top edge at y = center + 5, disc tops also + 5.
    setPose(a, 40, 84, 0.0);
    setPose(b, 160, 84, 0.0);
    BOOST_TEST(si->checkMotion(a, b));
    // Exactly touching the bottom edge while passing: refused.
    setPose(a, 40, 85, 0.0);
    setPose(b, 160, 85, 0.0);
    BOOST_TEST(si->isValid(a));
    BOOST_TEST(!si->checkMotion(a, b));
    si->freeState(a);
    si->freeState(b);
}

BOOST_AUTO_TEST_CASE(random_accepted_motions_are_clear_everywhere)
{
    // Property: for random motions the validator accepts, the exact clearance sampled densely along the
    // motion is always above zero.
    std::vector<Obstacle> obstacles;
    ompl::RNG rng;
    for (int k = 0; k < 12; ++k)
        obstacles.push_back(Obstacle::circle(Vec2(rng.uniformReal(30, 170), rng.uniformReal(30, 170)),
                                             rng.uniformReal(3, 12)));
    const ScenarioSetup setup(world(obstacles));
    const auto &si = setup.spaceInformation();
    const auto checker = std::dynamic_pointer_cast<const PairValidityChecker>(si->getStateValidityChecker());
    ompl::base::State *a = si->allocState(), *b = si->allocState(), *m = si->allocState();
    auto sampler = si->allocStateSampler();
    int accepted = 0, refused = 0;
    for (int trial = 0; trial < 400; ++trial)
    {
        sampler->sampleUniform(a);
        sampler->sampleUniformNear(b, a, 40.0);
        si->enforceBounds(b);
        if (!si->isValid(a) || !si->isValid(b))
            continue;
        if (!si->checkMotion(a, b))
        {
            ++refused;
            continue;
        }
        ++accepted;
        for (int k = 0; k <= 2000; ++k)
        {
            si->getStateSpace()->interpolate(a, b, k / 2000.0, m);
            BOOST_TEST_REQUIRE(checker->clearance(m) > 0.0);
        }
    }
    BOOST_TEST(accepted > 20);
    BOOST_TEST(refused > 5);
    si->freeState(a);
    si->freeState(b);
    si->freeState(m);
}
