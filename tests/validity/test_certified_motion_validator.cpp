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

#include "../TestScale.h"

#include <twinmcs/model/PairTrajectory.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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

    Scenario world(std::vector<Obstacle> obstacles, const std::string &name = "motion")
    {
        return Scenario(name, WorldBounds(0, 0, 200, 200), RobotSpec(5), StickSpec(20, 10), 2.0,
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

namespace
{
    namespace bg = boost::geometry;
    using BgPoint = bg::model::d2::point_xy<double>;
    using BgPolygon = bg::model::polygon<BgPoint>;

    BgPoint bgPoint(const Vec2 &p)
    {
        return {p.x(), p.y()};
    }

    BgPolygon bgPolygon(const std::vector<Vec2> &points, const Vec2 &shift)
    {
        BgPolygon out;
        for (const Vec2 &p : points)
            bg::append(out.outer(), bgPoint(p + shift));
        bg::correct(out);  // closes the ring and fixes its winding
        return out;
    }

    /**
     * The oracle the validator is checked against, independent of the collision code it is built on (no convex
     * decomposition, no broadphase, no clearance code of ours): Boost.Geometry's distances between the pair's
     * two discs and stick rectangle and every obstacle, as given (circle, rotated rectangle or non-convex
     * polygon) and moved to where its motion has taken it at time t, and the pair's distance from the bounds.
     * 0 or less means touching or overlapping.
     */
    class GeometryOracle
    {
    public:
        GeometryOracle(const Scenario &scenario) : scenario_(scenario) {}

        double clearance(const PairPose &pose, double t) const
        {
            const double r = scenario_.robot().radius();
            const double w = 0.5 * scenario_.stick().width();
            const Vec2 along = 0.5 * pose.separation * pose.axis(), across = w * Vec2(-pose.axis().y(), pose.axis().x());
            const std::vector<Vec2> stickCorners{pose.center - along - across, pose.center + along - across,
                                                 pose.center + along + across, pose.center - along + across};
            const BgPolygon stick = bgPolygon(stickCorners, Vec2::Zero());
            const Vec2 discs[2] = {pose.robotI(), pose.robotJ()};
            const WorldBounds &b = scenario_.bounds();
            double lowest = 1e300;
            for (const Vec2 &d : discs)
                lowest = std::min({lowest, d.x() - r - b.xmin(), b.xmax() - d.x() - r, d.y() - r - b.ymin(),
                                   b.ymax() - d.y() - r});
            for (const Vec2 &c : stickCorners)
                lowest = std::min({lowest, c.x() - b.xmin(), b.xmax() - c.x(), c.y() - b.ymin(), b.ymax() - c.y()});
            // Beyond this distance from the stick centre nothing of the pair reaches.
            const double reach = std::hypot(0.5 * pose.separation, w) + r;
            for (const Obstacle &o : scenario_.obstacles())
            {
                const Vec2 shift = o.motion().displacementAt(t);
                // An obstacle whose bounding circle is farther than the nearest thing so far cannot be nearer.
                double extent = o.radius();
                for (const Vec2 &p : o.outline())
                    extent = std::max(extent, (p - o.center()).norm());
                if ((o.center() + shift - pose.center).norm() - extent - reach > lowest)
                    continue;
                if (o.shape() == Obstacle::Shape::Circle)
                {
                    const BgPoint c = bgPoint(o.center() + shift);
                    for (const Vec2 &d : discs)
                        lowest = std::min(lowest, bg::distance(bgPoint(d), c) - r - o.radius());
                    lowest = std::min(lowest, bg::distance(c, stick) - o.radius());
                    continue;
                }
                const BgPolygon outline = bgPolygon(o.outline(), shift);
                for (const Vec2 &d : discs)
                    lowest = std::min(lowest, bg::distance(bgPoint(d), outline) - r);
                lowest = std::min(lowest, bg::intersects(stick, outline) ? 0.0 : bg::distance(stick, outline));
            }
            return lowest;
        }

    private:
        const Scenario &scenario_;
    };

    Vec2 randomPoint(ompl::RNG &rng)
    {
        return {rng.uniformReal(30, 170), rng.uniformReal(30, 170)};
    }

    /** A random obstacle: a circle, a rotated rectangle, an L or a star (non-convex), moving if `moving`. */
    Obstacle randomObstacle(ompl::RNG &rng, int kind, bool moving)
    {
        ObstacleMotion motion;
        if (moving)
            motion = rng.uniformBool()
                         ? ObstacleMotion::linear(Vec2(rng.uniformReal(-8, 8), rng.uniformReal(-8, 8)))
                         : ObstacleMotion::waypoints({Vec2::Zero(), Vec2(rng.uniformReal(-40, 40), rng.uniformReal(-40, 40))},
                                                     rng.uniformReal(2, 10), ObstacleMotion::Cycle::PingPong);
        const Vec2 at = randomPoint(rng);
        const double angle = rng.uniformReal(-M_PI, M_PI);
        const auto turned = [&](const Vec2 &p) -> Vec2 {
            return at + Vec2(std::cos(angle) * p.x() - std::sin(angle) * p.y(), std::sin(angle) * p.x() + std::cos(angle) * p.y());
        };
        switch (kind % 4)
        {
            case 0:
                return Obstacle::circle(at, rng.uniformReal(3, 12), motion);
            case 1:
                return Obstacle::rectangle(at, Vec2(rng.uniformReal(1, 25), rng.uniformReal(1, 25)), angle, motion);
            case 2:
            {
                const double s = rng.uniformReal(4, 9);
                std::vector<Vec2> l;
                for (const Vec2 &p : {Vec2(0, 0), Vec2(3, 0), Vec2(3, 1), Vec2(1, 1), Vec2(1, 3), Vec2(0, 3)})
                    l.push_back(turned(s * p));
                return Obstacle::polygon(l, motion);
            }
            default:
            {
                std::vector<Vec2> star;
                for (int k = 0; k < 10; ++k)
                {
                    const double a = 2.0 * M_PI * k / 10, radius = k % 2 == 0 ? rng.uniformReal(8, 16) : rng.uniformReal(2, 5);
                    star.push_back(turned(radius * Vec2(std::cos(a), std::sin(a))));
                }
                return Obstacle::polygon(star, motion);
            }
        }
    }

    /**
     * Random motions per world: 600, scaled by TWINMCS_TEST_SCALE (tests/TestScale.h), at least 300. About half
     * have valid ends; of 600 (seeds 7 and 8) 270 and 241 were accepted, 31 and 36 refused, every refused one
     * colliding by the oracle.
     */
    const int kTrials = static_cast<int>(twinmcs_test::scaledTrials(600, 300));

    struct Tally
    {
        int accepted{0};
        int refused{0};
        int refusedHit{0};  // refused, and the oracle finds a collision along the motion
        double leastAccepted{1e300};
    };

    /**
     * Random short motions between valid states of `scenario`, forward in time at up to three times the
     * slowest allowed pace on a space-time space: every motion the validator accepts must be at least half
     * the safety margin clear at each of 1000 evenly spaced instants, by the oracle.
     */
    Tally crossCheck(const Scenario &scenario, int trials)
    {
        const ScenarioSetup setup(scenario);
        const GeometryOracle oracle(scenario);
        const auto &si = setup.spaceInformation();
        const PairStateView &view = setup.view();
        ompl::base::ScopedState<> a(si), b(si), m(si);
        auto sampler = si->allocStateSampler();
        ompl::RNG rng;
        Tally tally;
        PairStateView::Poses poses, from, to;
        for (int trial = 0; trial < trials; ++trial)
        {
            sampler->sampleUniform(a.get());
            sampler->sampleUniformNear(b.get(), a.get(), 40.0);
            si->enforceBounds(b.get());
            if (view.timed())
            {
                view.read(a.get(), from);
                view.read(b.get(), to);
                const double needed = PairTrajectory::minimumDuration(from[0], to[0], scenario.robot().maxSpeed());
                view.setTime(b.get(), view.time(a.get()) + 0.01 + needed * rng.uniformReal(1.0, 3.0));
            }
            if (!si->isValid(a.get()) || !si->isValid(b.get()))
                continue;
            const bool accepted = si->checkMotion(a.get(), b.get());
            double lowest = 1e300;
            for (int k = 0; k <= 1000; ++k)
            {
                si->getStateSpace()->interpolate(a.get(), b.get(), k / 1000.0, m.get());
                view.read(m.get(), poses);
                lowest = std::min(lowest, oracle.clearance(poses[0], view.time(m.get())));
            }
            if (accepted)
            {
                ++tally.accepted;
                tally.leastAccepted = std::min(tally.leastAccepted, lowest);
                BOOST_TEST(lowest >= 0.5 * PairValidityChecker::kDefaultSafetyMargin - 1e-9,
                           "trial " << trial << ": accepted motion comes within " << lowest << " px");
            }
            else
            {
                ++tally.refused;
                tally.refusedHit += lowest <= 0.0 ? 1 : 0;
            }
        }
        BOOST_TEST_MESSAGE(scenario.name() << ": " << tally.accepted << " accepted, " << tally.refused << " refused ("
                                           << tally.refusedHit << " colliding by the oracle), least oracle clearance "
                                           << "of an accepted motion " << tally.leastAccepted << " px");
        return tally;
    }

    Scenario randomWorld(const std::string &name, ompl::RNG &rng, bool moving)
    {
        std::vector<Obstacle> obstacles;
        for (int k = 0; k < 12; ++k)
            obstacles.push_back(randomObstacle(rng, k, moving && k % 2 == 0));
        return world(obstacles, name);
    }
}  // namespace

BOOST_AUTO_TEST_CASE(random_accepted_motions_are_clear_by_an_independent_oracle)
{
    // Circles, rotated rectangles and non-convex polygons, static.
    ompl::RNG rng(7);
    const Tally tally = crossCheck(randomWorld("mixed", rng, false), kTrials);
    BOOST_TEST(tally.accepted > kTrials / 6);
    BOOST_TEST(tally.refusedHit > kTrials / 60);
}

BOOST_AUTO_TEST_CASE(random_accepted_motions_among_moving_obstacles_are_clear_by_an_independent_oracle)
{
    // The same shapes, half of them moving (linear, or back and forth along a segment): space-time motions.
    ompl::RNG rng(8);
    const Scenario scenario = randomWorld("moving", rng, true);
    BOOST_TEST_REQUIRE(ScenarioSetup(scenario).timed());
    const Tally tally = crossCheck(scenario, kTrials);
    BOOST_TEST(tally.accepted > kTrials / 6);
    BOOST_TEST(tally.refusedHit > kTrials / 60);
}
