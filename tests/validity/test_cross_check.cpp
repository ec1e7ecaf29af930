// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE cross_check
#include "../TestScale.h"

#include <boost/test/unit_test.hpp>

#include <twinmcs/model/ModelError.h>
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/PairValidityChecker.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace twinmcs
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        constexpr double kMargin = PairValidityChecker::kDefaultSafetyMargin;
        constexpr int kDenseSamples = 2000;

        struct Seeded
        {
            Seeded()
            {
                ompl::RNG::setSeed(20240611);
                ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            }
        };

        double wrap(double a)
        {
            a = std::remainder(a, 2.0 * kPi);
            return a >= kPi ? a - 2.0 * kPi : a;
        }

        Vec2 rotated(const Vec2 &p, double angle)
        {
            const double c = std::cos(angle), s = std::sin(angle);
            return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
        }

        // The outline `shape` scaled by `scale`, turned by `angle` and moved to `at`.
        std::vector<Vec2> placed(const std::vector<Vec2> &shape, double scale, double angle, const Vec2 &at)
        {
            std::vector<Vec2> out;
            for (const Vec2 &p : shape)
                out.push_back(at + rotated(scale * p, angle));
            return out;
        }

        // A random obstacle inside [0, w] x [0, h]: a circle, a rotated rectangle, a convex polygon, or a
        // non-convex L, U or star-shaped polygon.
        Obstacle randomShape(ompl::RNG &rng, double w, double h)
        {
            const Vec2 at(rng.uniformReal(0.0, w), rng.uniformReal(0.0, h));
            const double angle = rng.uniformReal(-kPi, kPi);
            switch (rng.uniformInt(0, 5))
            {
                case 0:
                    return Obstacle::circle(at, rng.uniformReal(3.0, 25.0));
                case 1:
                    return Obstacle::rectangle(at, Vec2(rng.uniformReal(1.0, 60.0), rng.uniformReal(1.0, 60.0)), angle);
                case 2:
                {
                    // Convex: vertices on a circle at sorted random angles.
                    const int n = rng.uniformInt(3, 8);
                    std::vector<double> angles;
                    for (int k = 0; k < n; ++k)
                        angles.push_back(rng.uniformReal(0.0, 2.0 * kPi));
                    std::sort(angles.begin(), angles.end());
                    const double r = rng.uniformReal(6.0, 35.0);
                    std::vector<Vec2> points;
                    for (double a : angles)
                        points.push_back(at + r * Vec2(std::cos(a), std::sin(a)));
                    return Obstacle::polygon(points);
                }
                case 3:
                {
                    const std::vector<Vec2> l{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
                    return Obstacle::polygon(placed(l, rng.uniformReal(5.0, 20.0), angle, at));
                }
                case 4:
                {
                    const std::vector<Vec2> u{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
                    return Obstacle::polygon(placed(u, rng.uniformReal(5.0, 20.0), angle, at));
                }
                default:
                {
                    // Star-shaped, usually non-convex: radii vary around evenly spaced angles.
                    const int n = rng.uniformInt(5, 10);
                    std::vector<Vec2> points;
                    for (int k = 0; k < n; ++k)
                    {
                        const double a = angle + 2.0 * kPi * k / n;
                        points.push_back(at + rng.uniformReal(4.0, 30.0) * Vec2(std::cos(a), std::sin(a)));
                    }
                    return Obstacle::polygon(points);
                }
            }
        }

        // As randomShape(), drawing again when the model refuses a polygon: its simplicity check can call a
        // turned U shape self-crossing, its two collinear top edges meeting by rounding.
        Obstacle randomObstacle(ompl::RNG &rng, double w, double h)
        {
            for (;;)
            {
                try
                {
                    return randomShape(rng, w, h);
                }
                catch (const ModelError &)
                {
                }
            }
        }

        struct World
        {
            WorldBounds bounds;
            RobotSpec robot;
            StickSpec stick;
            std::vector<Obstacle> obstacles;
        };

        World randomWorld(ompl::RNG &rng)
        {
            const double w = rng.uniformReal(250.0, 500.0), h = rng.uniformReal(200.0, 400.0);
            const double radius = rng.uniformReal(3.0, 9.0);
            const double length = rng.uniformReal(20.0, 60.0);
            World world{WorldBounds(0.0, 0.0, w, h), RobotSpec(radius, rng.uniformReal(10.0, 40.0)),
                        StickSpec(length, rng.uniformReal(1.0, 2.5 * radius), rng.uniformReal(0.2, 5.0)),
                        {}};
            const int count = rng.uniformInt(5, 30);
            for (int k = 0; k < count; ++k)
                world.obstacles.push_back(randomObstacle(rng, w, h));
            return world;
        }

        PairPlacement placementOf(const PairPose &pose)
        {
            return {pose.robotI(), pose.robotJ()};
        }

        Scenario scenarioOf(const World &world, const std::string &name, const std::vector<PairPlacement> &starts,
                            const std::vector<PairPlacement> &goals)
        {
            std::vector<PairSpec> pairs;
            for (std::size_t k = 0; k < starts.size(); ++k)
                pairs.emplace_back("p" + std::to_string(k), starts[k], goals[k]);
            return Scenario(name, world.bounds, world.robot, world.stick, 1.0, world.obstacles, std::move(pairs));
        }

        // A separation strictly inside the stick's range, so that the placements built from it pass the
        // scenario's check after rounding.
        double randomSeparation(ompl::RNG &rng, const StickSpec &stick)
        {
            const double slack = 0.99 * stick.tolerance();
            return rng.uniformReal(stick.length() - slack, stick.length() + slack);
        }

        // The end pose of one pair's motion from `from`, of a random kind.
        PairPose randomEnd(ompl::RNG &rng, const PairPose &from, const StickSpec &stick)
        {
            PairPose to = from;
            const auto translate = [&] {
                const double length = std::exp(rng.uniformReal(0.0, std::log(150.0)));
                const double a = rng.uniformReal(-kPi, kPi);
                to.center += length * Vec2(std::cos(a), std::sin(a));
            };
            switch (rng.uniformInt(0, 6))
            {
                case 0:
                    translate();
                    break;
                case 1:
                    // Pure rotation by up to half a turn either way.
                    to.heading = wrap(from.heading + rng.uniformReal(-kPi, kPi));
                    break;
                case 2:
                    // Pure rotation to a heading near the +-pi seam: about half of these cross it.
                    to.heading = wrap(kPi + rng.uniformReal(-0.6, 0.6));
                    break;
                case 3:
                    // Pure rotation by almost half a turn, where the shorter arc is nearly ambiguous.
                    to.heading = wrap(from.heading + (rng.uniformBool() ? 1.0 : -1.0) *
                                                          (kPi - std::pow(10.0, rng.uniformReal(-12.0, -1.0))));
                    break;
                case 4:
                    to.separation = randomSeparation(rng, stick);
                    break;
                case 5:
                    translate();
                    to.heading = wrap(from.heading + rng.uniformReal(-kPi, kPi));
                    to.separation = randomSeparation(rng, stick);
                    break;
                default:
                    // A short wiggle of everything.
                    to.center += Vec2(rng.uniformReal(-3.0, 3.0), rng.uniformReal(-3.0, 3.0));
                    to.heading = wrap(from.heading + rng.uniformReal(-0.2, 0.2));
                    to.separation = randomSeparation(rng, stick);
                    break;
            }
            return to;
        }

        bool isContact(const Violation &v)
        {
            return v.what.find(" overlaps ") != std::string::npos ||
                   v.what.find(" comes within ") != std::string::npos ||
                   v.what.find("world bounds") != std::string::npos;
        }

        struct Counts
        {
            int trials{0};
            int halfTurns{0};
            int grazing{0};
            int tangent{0};
            int accepted{0};
            int rejected{0};
            int flagged{0};
            int rejectedFlagged{0};
            int rejectedClean{0};
            int rejectedValidEnds{0};
            int denseCollisions{0};
            int denseTooClose{0};
            int denseClear{0};
            double minAcceptedClearance{1e300};
        };

        // The exact clearance of the state a fraction u of the way from a to b along OMPL's interpolation,
        // capped at `cap`.
        double clearanceAt(const ScenarioSetup &setup, const PairValidityChecker &checker, const ompl::base::State *a,
                           const ompl::base::State *b, double u, ompl::base::State *scratch, double cap)
        {
            PairStateView::Poses poses;
            setup.spaceInformation()->getStateSpace()->interpolate(a, b, u, scratch);
            setup.view().read(scratch, poses);
            return checker.clearance(poses, cap);
        }

        // The smallest exact clearance on kDenseSamples + 1 evenly spaced states of OMPL's interpolation from
        // a to b, capped at `cap`; `firstHit` receives the first sample index with clearance 0 (or -1).
        double denseMinimum(const ScenarioSetup &setup, const PairValidityChecker &checker, const ompl::base::State *a,
                            const ompl::base::State *b, double cap, int &firstHit)
        {
            ompl::base::ScopedState<> m(setup.spaceInformation());
            double lowest = cap;
            firstHit = -1;
            for (int k = 0; k <= kDenseSamples; ++k)
            {
                const double c = clearanceAt(setup, checker, a, b, static_cast<double>(k) / kDenseSamples, m.get(),
                                             std::max(lowest, 1e-300));
                lowest = std::min(lowest, c);
                if (c <= 0.0 && firstHit < 0)
                    firstHit = k;
            }
            return lowest;
        }

        class Trials
        {
        public:
            Trials(const World &world, std::size_t pairCount, Counts &counts)
              : world_(world), pairCount_(pairCount), counts_(counts), setup_(baseScenario())
              , checker_(std::dynamic_pointer_cast<const PairValidityChecker>(
                    setup_.spaceInformation()->getStateValidityChecker()))
            {
                BOOST_TEST_REQUIRE(checker_);
            }

            const ScenarioSetup &setup() const { return setup_; }
            const PairValidityChecker &checker() const { return *checker_; }

            // Checks the motion a -> b with both validators and the dense oracle; returns the first sample
            // index where dense sampling finds a collision, or -1.
            int run(const ompl::base::State *a, const ompl::base::State *b)
            {
                const auto &si = setup_.spaceInformation();
                PairStateView::Poses from, to;
                setup_.view().read(a, from);
                setup_.view().read(b, to);
                std::vector<PairPlacement> starts, goals;
                for (std::size_t k = 0; k < pairCount_; ++k)
                {
                    starts.push_back(placementOf(from[k]));
                    goals.push_back(placementOf(to[k]));
                }
                const Scenario scenario = scenarioOf(world_, "trial", starts, goals);
                const PlanValidator validator(scenario);

                ompl::geometric::PathGeometric path(si, a, b);
                Plan plan;
                plan.scenario = scenario.name();
                plan.planner = "cross_check";
                plan.status = PlanStatus::Approximate;
                plan.pairs = setup_.toPlanPairs(path);
                setup_.addMetrics(plan);

                const bool accepted = si->checkMotion(a, b);
                const std::vector<Violation> violations = validator.validate(plan);
                const bool flagged = std::any_of(violations.begin(), violations.end(), isContact);
                ++counts_.trials;
                counts_.flagged += flagged ? 1 : 0;
                int firstHit = -1;
                if (accepted)
                {
                    ++counts_.accepted;
                    // Property A: the independent validator finds nothing wrong with an accepted motion.
                    BOOST_TEST(violations.empty(), "accepted motion flagged by PlanValidator: "
                                                       << (violations.empty() ? "" : violations.front().what));
                    BOOST_TEST(si->isValid(b), "accepted motion ends in an invalid state");
                    // The dense oracle: at least half the margin clear at every sample.
                    const double lowest = denseMinimum(setup_, *checker_, a, b, 1.0, firstHit);
                    counts_.minAcceptedClearance = std::min(counts_.minAcceptedClearance, lowest);
                    BOOST_TEST(lowest >= 0.5 * kMargin - 1e-9, "accepted motion comes within " << lowest << " px");
                }
                else
                {
                    ++counts_.rejected;
                    counts_.rejectedFlagged += flagged ? 1 : 0;
                    counts_.rejectedClean += violations.empty() ? 1 : 0;
                    const double lowest = denseMinimum(setup_, *checker_, a, b, 1.0, firstHit);
                    if (si->isValid(b))
                    {
                        ++counts_.rejectedValidEnds;
                        if (lowest <= 0.0)
                            ++counts_.denseCollisions;
                        else if (lowest <= kMargin)
                            ++counts_.denseTooClose;
                        else
                            ++counts_.denseClear;
                    }
                }
                // The independent validator must see a collision that dense sampling found.
                BOOST_TEST(!(firstHit >= 0 && !flagged), "dense sampling found a collision that PlanValidator missed");
                // Property B: every motion the independent validator flags is rejected.
                BOOST_TEST(!(flagged && accepted), "PlanValidator flags a motion the certified validator accepts");
                return firstHit;
            }

        private:
            Scenario baseScenario() const
            {
                std::vector<PairPlacement> placements;
                for (std::size_t k = 0; k < pairCount_; ++k)
                {
                    const double y = 10.0 + 60.0 * static_cast<double>(k);
                    placements.push_back({Vec2(10.0, y), Vec2(10.0 + world_.stick.length(), y)});
                }
                return scenarioOf(world_, "base", placements, placements);
            }

            const World &world_;
            std::size_t pairCount_;
            Counts &counts_;
            ScenarioSetup setup_;
            std::shared_ptr<const PairValidityChecker> checker_;
        };

        // A motion that stops just short of the first contact of a -> b (dense sample firstHit), at a
        // clearance of about `target` px, written into `end`.
        void grazingEnd(const Trials &trials, const ompl::base::State *a, const ompl::base::State *b, int firstHit,
                        double target, ompl::base::State *end)
        {
            // Bisect on the fraction for the clearance target, on the sample interval before the contact,
            // where the clearance falls from positive to 0.
            double lo = static_cast<double>(firstHit - 1) / kDenseSamples;
            double hi = static_cast<double>(firstHit) / kDenseSamples;
            for (int k = 0; k < 60; ++k)
            {
                const double mid = 0.5 * (lo + hi);
                if (clearanceAt(trials.setup(), trials.checker(), a, b, mid, end, 1.0) > target)
                    lo = mid;
                else
                    hi = mid;
            }
            trials.setup().spaceInformation()->getStateSpace()->interpolate(a, b, lo, end);
        }

        // The state `state` with every pair's centre moved by `offset`, into `out`.
        void shifted(const ScenarioSetup &setup, const ompl::base::State *state, const Vec2 &offset,
                     ompl::base::State *out)
        {
            PairStateView::Poses poses;
            setup.view().read(state, poses);
            for (std::size_t k = 0; k < setup.view().pairCount(); ++k)
                poses[k].center += offset;
            setup.view().write(poses, out);
        }

        // The least clearance on a coarse sampling of the motion a -> b moved by lambda * direction.
        double shiftedMinimum(const Trials &trials, const ompl::base::State *a, const ompl::base::State *b,
                              const Vec2 &direction, double lambda, ompl::base::State *a2, ompl::base::State *b2)
        {
            constexpr int kCoarse = 400;
            shifted(trials.setup(), a, lambda * direction, a2);
            shifted(trials.setup(), b, lambda * direction, b2);
            ompl::base::ScopedState<> m(trials.setup().spaceInformation());
            double lowest = 1.0;
            for (int k = 0; k <= kCoarse && lowest > 0.0; ++k)
                lowest = std::min(lowest, clearanceAt(trials.setup(), trials.checker(), a2, b2,
                                                      static_cast<double>(k) / kCoarse, m.get(), lowest));
            return lowest;
        }

        // Moves the colliding motion a -> b sideways until it only just passes the obstacle (tangent to it, by
        // bisection on the offset), then a little further, to `extra` px: into a2 -> b2. False if no offset
        // up to 64 px clears it.
        bool tangentMotion(const Trials &trials, ompl::RNG &rng, const ompl::base::State *a, const ompl::base::State *b,
                           double extra, ompl::base::State *a2, ompl::base::State *b2)
        {
            const double angle = rng.uniformReal(-kPi, kPi);
            const Vec2 direction(std::cos(angle), std::sin(angle));
            double lo = 0.0, hi = 0.5;
            while (shiftedMinimum(trials, a, b, direction, hi, a2, b2) <= 0.0)
            {
                lo = hi;
                hi *= 2.0;
                if (hi > 64.0)
                    return false;
            }
            while (hi - lo > 1e-9)
            {
                const double mid = 0.5 * (lo + hi);
                if (shiftedMinimum(trials, a, b, direction, mid, a2, b2) > 0.0)
                    hi = mid;
                else
                    lo = mid;
            }
            shifted(trials.setup(), a, (hi + extra) * direction, a2);
            shifted(trials.setup(), b, (hi + extra) * direction, b2);
            return true;
        }

        void runWorld(ompl::RNG &rng, const World &world, std::size_t pairCount, int count, Counts &counts)
        {
            Trials trials(world, pairCount, counts);
            const ScenarioSetup &setup = trials.setup();
            const auto &si = setup.spaceInformation();
            auto sampler = si->allocStateSampler();
            ompl::base::ScopedState<> a(si), b(si), end(si), a2(si), b2(si);
            PairStateView::Poses from, to;
            for (int trial = 0; trial < count; ++trial)
            {
                bool found = false;
                for (int attempt = 0; attempt < 1000 && !found; ++attempt)
                {
                    sampler->sampleUniform(a.get());
                    // Separations strictly inside the stick's range, so that the scenario built from the
                    // robot placements passes its own check after rounding.
                    setup.view().read(a.get(), from);
                    const double slack = 0.99 * world.stick.tolerance();
                    for (std::size_t k = 0; k < pairCount; ++k)
                        from[k].separation = std::clamp(from[k].separation, world.stick.length() - slack,
                                                        world.stick.length() + slack);
                    setup.view().write(from, a.get());
                    found = si->isValid(a.get());
                }
                if (!found)
                    continue;
                setup.view().read(a.get(), from);
                to = from;
                // A quarter of the multi-pair motions move one pair only.
                const int last = static_cast<int>(pairCount) - 1;
                const std::size_t moving =
                    rng.uniformInt(0, 3) == 0 ? static_cast<std::size_t>(rng.uniformInt(0, last)) : pairCount;
                bool halfTurn = false;
                for (std::size_t k = 0; k < pairCount; ++k)
                    if (moving == pairCount || moving == k)
                    {
                        if (rng.uniformInt(0, 7) == 0)
                        {
                            // Exactly half a turn, as when a pair swaps its robots, in place or while it
                            // moves: the shorter arc is decided by rounding.
                            to[k].heading = wrap(from[k].heading + kPi);
                            if (rng.uniformBool())
                                to[k].center += Vec2(rng.uniformReal(-60.0, 60.0), rng.uniformReal(-60.0, 60.0));
                            halfTurn = true;
                        }
                        else
                            to[k] = randomEnd(rng, from[k], world.stick);
                    }
                setup.view().write(to, b.get());
                si->enforceBounds(b.get());
                counts.halfTurns += halfTurn ? 1 : 0;
                const int firstHit = trials.run(a.get(), b.get());
                if (firstHit > 0)
                {
                    // Grazing motions: stop just short of the contact, at clearances around the margin.
                    ++counts.grazing;
                    grazingEnd(trials, a.get(), b.get(), firstHit, kMargin * std::pow(10.0, rng.uniformReal(-2.0, 1.5)),
                               end.get());
                    trials.run(a.get(), end.get());
                }
                if (firstHit >= 0 && rng.uniformBool() &&
                    tangentMotion(trials, rng, a.get(), b.get(), kMargin * std::pow(10.0, rng.uniformReal(-2.0, 1.5)),
                                  a2.get(), b2.get()) &&
                    si->isValid(a2.get()))
                {
                    // Tangent motions: passing an obstacle at clearances around the margin.
                    ++counts.tangent;
                    trials.run(a2.get(), b2.get());
                }
            }
        }
    }  // namespace

    BOOST_GLOBAL_FIXTURE(Seeded);

    BOOST_AUTO_TEST_CASE(refuses_motion_ending_within_the_margin)
    {
        // Straight at the bottom edge (y = 100) of a square, ending 0.7 margin short of it: every instant is
        // more than half the margin clear, but the end state is invalid, and OMPL's planners add the end of an
        // accepted motion to their trees without checking it themselves.
        const World world{WorldBounds(0, 0, 200, 200), RobotSpec(5), StickSpec(20, 10),
                          {Obstacle::rectangle(Vec2(100, 120), Vec2(40, 40), 0.0)}};
        const PairPlacement start{Vec2(90, 60), Vec2(110, 60)};
        const Scenario scenario = scenarioOf(world, "margin", {start}, {start});
        const ScenarioSetup setup(scenario);
        const auto &si = setup.spaceInformation();
        ompl::base::ScopedState<> a(si), b(si);
        PairStateView::Poses poses;
        poses[0] = {Vec2(100, 60), 0.0, 20.0};
        setup.view().write(poses, a.get());
        poses[0].center = Vec2(100, 95.0 - 0.7 * kMargin);
        setup.view().write(poses, b.get());
        BOOST_TEST_REQUIRE(si->isValid(a.get()));
        BOOST_TEST_REQUIRE(!si->isValid(b.get()));
        BOOST_TEST(!si->checkMotion(a.get(), b.get()));
        std::pair<ompl::base::State *, double> last(nullptr, 0.0);
        BOOST_TEST(!si->checkMotion(a.get(), b.get(), last));
        BOOST_TEST(last.second < 1.0);
        // Ending 1.5 margins short is fine.
        poses[0].center = Vec2(100, 95.0 - 1.5 * kMargin);
        setup.view().write(poses, b.get());
        BOOST_TEST(si->checkMotion(a.get(), b.get()));
    }

    BOOST_AUTO_TEST_CASE(plan_turns_half_turns_the_certified_way)
    {
        // A pair swapping its robots while it moves ahead turns by exactly pi, and which way round is decided
        // by rounding. Written as robot placements, whose headings are recomputed, the plan must keep the way
        // round the motion was certified on. A small obstacle where the other way round puts robot i a
        // quarter of the way along is missed by the certified motion, and must be missed by the plan.
        const World open{WorldBounds(0, 0, 400, 300), RobotSpec(3), StickSpec(60, 2), {}};
        int ambiguous = 0;
        for (int k = 0; k < 200; ++k)
        {
            const double h = 0.0314 * k - kPi;
            const Vec2 c(150, 150), axis(std::cos(h), std::sin(h));
            const PairPlacement start{c - 30.0 * axis, c + 30.0 * axis};
            const PairPlacement goal{c + 130.0 * axis, c + 70.0 * axis};
            const ScenarioSetup probe(scenarioOf(open, "swap", {start}, {goal}));
            const ompl::base::ScopedState<> a = probe.startState(), b = probe.goalState();
            PairStateView::Poses from, to;
            probe.view().read(a.get(), from);
            probe.view().read(b.get(), to);
            const double certified = PairTrajectory::headingDelta(from[0].heading, to[0].heading);
            BOOST_TEST_REQUIRE(std::abs(std::abs(certified) - kPi) < 1e-12);
            PairPose other = PairTrajectory::interpolate(from[0], to[0], 0.25);
            other.heading = wrap(from[0].heading - 0.25 * certified);

            World world = open;
            world.obstacles.push_back(Obstacle::circle(other.robotI(), 1.0));
            const Scenario scenario = scenarioOf(world, "swap", {start}, {goal});
            const ScenarioSetup setup(scenario);
            const auto &si = setup.spaceInformation();
            const ompl::base::ScopedState<> s1 = setup.startState(), s2 = setup.goalState();
            BOOST_TEST_REQUIRE(si->checkMotion(s1.get(), s2.get()));
            ompl::geometric::PathGeometric path(si, s1.get(), s2.get());
            Plan plan;
            plan.scenario = scenario.name();
            plan.status = PlanStatus::Approximate;
            plan.pairs = setup.toPlanPairs(path);
            const PairTrajectory written(plan.pairs.front().waypoints);
            const PairPose planned = written.poseAt(0.25 * written.endTime());
            const PairPose expected = PairTrajectory::interpolate(from[0], to[0], 0.25);
            const bool same = (planned.robotI() - expected.robotI()).norm() < 1e-6;
            ambiguous += same ? 0 : 1;
            BOOST_TEST(same, "heading " << h << ": the plan turns the other way round");
            const std::vector<Violation> violations = PlanValidator(scenario).validate(plan);
            BOOST_TEST(violations.empty(),
                       "heading " << h << ": " << (violations.empty() ? "" : violations.front().what));
        }
        BOOST_TEST_MESSAGE(ambiguous << " of 200 half turns written the other way round");
    }

    namespace
    {
        // Six random worlds with `pairCount` pairs each, motionsPerWorld() random motions in each, from its own seed; prints
        // and checks the counts (each kind of outcome must occur often enough for the comparison to mean
        // something).
        // Random motions per world: 200, scaled by TWINMCS_TEST_SCALE (tests/TestScale.h; the sanitizer suite runs a
        // quarter), at least 100 (fewer make the rarer outcomes too few for the counts checked below).
        int motionsPerWorld()
        {
            return static_cast<int>(twinmcs_test::scaledTrials(200, 100));
        }

        void validatorsAgreeOnRandomMotions(std::size_t pairCount, std::uint_fast32_t seed)
        {
            ompl::RNG rng(seed);
            Counts counts;
            for (int w = 0; w < 6; ++w)
            {
                const World world = randomWorld(rng);
                runWorld(rng, world, pairCount, motionsPerWorld(), counts);
            }
            std::cout << "cross-check, " << pairCount << " pair(s) per world: " << counts.trials << " motions ("
                      << counts.halfTurns << " with an exact half turn, " << counts.grazing << " grazing, "
                      << counts.tangent << " tangent), " << counts.accepted << " accepted, " << counts.rejected
                      << " rejected (" << counts.rejectedFlagged << " of them flagged as contacts by PlanValidator, "
                      << counts.rejectedClean << " clean); of " << counts.rejectedValidEnds
                      << " rejections with valid ends, dense sampling finds " << counts.denseCollisions
                      << " collisions, " << counts.denseTooClose << " within the margin, " << counts.denseClear
                      << " clear; least dense clearance of an accepted motion " << counts.minAcceptedClearance
                      << " px" << std::endl;
            BOOST_TEST(counts.accepted > 25);
            BOOST_TEST(counts.rejected > 25);
            BOOST_TEST(counts.rejectedFlagged > 25);
            BOOST_TEST(counts.rejectedClean > 10);
            BOOST_TEST(counts.denseCollisions > 10);
            BOOST_TEST(counts.halfTurns > 25);
            BOOST_TEST(counts.denseTooClose + counts.denseClear > 3);
        }
    }  // namespace

    // Two test cases, which CTest runs side by side (tests/validity/CMakeLists.txt).
    BOOST_AUTO_TEST_CASE(certified_and_plan_validators_agree_on_random_motions_of_one_pair)
    {
        validatorsAgreeOnRandomMotions(1, 20240611);
    }

    BOOST_AUTO_TEST_CASE(certified_and_plan_validators_agree_on_random_motions_of_two_pairs)
    {
        validatorsAgreeOnRandomMotions(2, 20240612);
    }
}  // namespace twinmcs
