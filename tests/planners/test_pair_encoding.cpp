// SPDX-License-Identifier: BSD-3-Clause
// The step encoding of robot pairs (PairEncoding), constructed directly on a scenario's problem: the box and the
// habitat of a step, the decoding of a decision into pair poses (full steps, the separation projected or refused,
// at-most steps, held pairs), when the goal is within a step, the fitness of undecodable and decodable decisions,
// the measure of progress, and the guides.
#define BOOST_TEST_MODULE test_planners_pair_encoding
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PairEncoding.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/StepFitness.h>
#include <twinmcs/planners/StepSettings.h>
#include <twinmcs/validity/PairValidityChecker.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

using namespace twinmcs;
namespace ob = ompl::base;

namespace
{
    struct Quiet
    {
        Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    const char *const kOpen = "scenarios/open.yaml";
    const char *const kTwoPairs = "scenarios/two-pairs-opening.yaml";

    // A scenario's problem and a PairEncoding on it, with the guided settings off (the geometric reading).
    struct Problem
    {
        explicit Problem(const std::string &file)
          : setup(loadScenario(file)), start(setup.startState()), goal(setup.goalState())
        {
            settings.guidedGoal = false;
            settings.guideHabitat = false;
            settings.recover = false;
            checker = dynamic_cast<const PairValidityChecker *>(si()->getStateValidityChecker().get());
            BOOST_TEST_REQUIRE(checker != nullptr);
            encoding = std::make_unique<PairEncoding>(si(), *checker, goal.get(), settings, fitness);
        }

        const ob::SpaceInformationPtr &si() const { return setup.spaceInformation(); }
        std::size_t pairs() const { return setup.view().pairCount(); }
        double length() const { return setup.scenario().stick().length(); }
        double tolerance() const { return setup.scenario().stick().tolerance(); }

        PairStateView::Poses poses(const ob::State *state) const
        {
            PairStateView::Poses p;
            setup.view().read(state, p);
            return p;
        }

        ScenarioSetup setup;
        ob::ScopedState<> start;
        ob::ScopedState<> goal;
        StepSettings settings;
        StepFitness fitness;
        const PairValidityChecker *checker{nullptr};
        std::unique_ptr<PairEncoding> encoding;
    };

    // A decision drawn uniformly in the box.
    std::vector<double> inBox(const StepProblem &box, ompl::RNG &rng)
    {
        std::vector<double> x(box.lower.size());
        for (std::size_t v = 0; v < x.size(); ++v)
            x[v] = rng.uniformReal(box.lower[v], box.upper[v]);
        return x;
    }

    // The decision that proposes robot centres ci and cj for pair k (the other entries as in x).
    void propose(std::vector<double> &x, std::size_t k, const Vec2 &ci, const Vec2 &cj)
    {
        x[4 * k] = ci.x();
        x[4 * k + 1] = ci.y();
        x[4 * k + 2] = cj.x();
        x[4 * k + 3] = cj.y();
    }

    // The decision that proposes every pair's robots where they are at `poses`.
    std::vector<double> decisionAt(const PairStateView::Poses &poses, std::size_t pairs)
    {
        std::vector<double> x(4 * pairs);
        for (std::size_t k = 0; k < pairs; ++k)
            propose(x, k, poses[k].robotI(), poses[k].robotJ());
        return x;
    }

    // The farther of the two robots' moves of a pair.
    double largerMove(const PairPose &from, const PairPose &to)
    {
        return std::max((to.robotI() - from.robotI()).norm(), (to.robotJ() - from.robotJ()).norm());
    }

    double robotDistance(const PairPose &a, const PairPose &b)
    {
        return std::max((a.robotI() - b.robotI()).norm(), (a.robotJ() - b.robotJ()).norm());
    }
}  // namespace

BOOST_GLOBAL_FIXTURE(Quiet);

BOOST_AUTO_TEST_CASE(the_dimension_is_four_numbers_a_pair)
{
    const Problem one(kOpen);
    BOOST_TEST(one.pairs() == 1u);
    BOOST_TEST(one.encoding->dimension() == 4u);
    const Problem two(kTwoPairs);
    BOOST_TEST(two.pairs() == 2u);
    BOOST_TEST(two.encoding->dimension() == 8u);
}

BOOST_AUTO_TEST_CASE(the_box_spans_one_step_around_each_robot_and_holds_the_habitat)
{
    for (const char *file : {kOpen, kTwoPairs})
        for (const double step : {20.0, 7.5})
        {
            Problem p(file);
            p.settings.stepSize = step;
            StepProblem box;
            p.encoding->makeBox(p.start.get(), nullptr, box);
            BOOST_TEST_REQUIRE(box.lower.size() == p.encoding->dimension());
            BOOST_TEST_REQUIRE(box.upper.size() == p.encoding->dimension());
            BOOST_TEST_REQUIRE(box.initial.size() == p.encoding->dimension());
            const auto now = p.poses(p.start.get());
            const auto goal = p.poses(p.goal.get());
            for (std::size_t k = 0; k < p.pairs(); ++k)
            {
                BOOST_TEST(!p.encoding->arrived(k), file << " pair " << k);
                const Vec2 centre[2] = {now[k].robotI(), now[k].robotJ()};
                const Vec2 target[2] = {goal[k].robotI(), goal[k].robotJ()};
                for (std::size_t r = 0; r < 2; ++r)
                {
                    const std::size_t v = 4 * k + 2 * r;
                    for (std::size_t a = 0; a < 2; ++a)
                    {
                        BOOST_TEST(std::abs(box.lower[v + a] - (centre[r][a] - step)) <= 1e-9, file << " " << v + a);
                        BOOST_TEST(std::abs(box.upper[v + a] - (centre[r][a] + step)) <= 1e-9, file << " " << v + a);
                        BOOST_TEST(box.initial[v + a] >= box.lower[v + a], file << " " << v + a);
                        BOOST_TEST(box.initial[v + a] <= box.upper[v + a], file << " " << v + a);
                    }
                    // The habitat (goal_habitat on): the robot's step straight toward its goal.
                    const Vec2 habitat(box.initial[v], box.initial[v + 1]);
                    const Vec2 expected = centre[r] + step * (target[r] - centre[r]).normalized();
                    BOOST_TEST((habitat - expected).norm() <= 1e-9, file << " pair " << k << " robot " << r);
                }
            }
        }
}

BOOST_AUTO_TEST_CASE(full_steps_move_the_farthest_robot_exactly_one_step_within_the_tolerance)
{
    ompl::RNG rng(5);
    for (const char *file : {kOpen, kTwoPairs})
        for (const double step : {20.0, 7.5})
        {
            Problem p(file);
            p.settings.stepSize = step;
            BOOST_TEST_REQUIRE(p.settings.fullStep);
            StepProblem box;
            p.encoding->makeBox(p.start.get(), nullptr, box);
            const auto from = p.poses(p.start.get());
            ob::ScopedState<> out(p.si());
            for (int trial = 0; trial < 400; ++trial)
            {
                const std::vector<double> x = inBox(box, rng);
                BOOST_TEST_REQUIRE(p.encoding->decode(x, p.start.get(), out.get()), file << " trial " << trial);
                const auto to = p.poses(out.get());
                for (std::size_t k = 0; k < p.pairs(); ++k)
                {
                    BOOST_TEST(std::abs(largerMove(from[k], to[k]) - step) <= 1e-9,
                               file << " step " << step << " trial " << trial << " pair " << k << ": moved "
                                    << largerMove(from[k], to[k]));
                    const double separation = (to[k].robotJ() - to[k].robotI()).norm();
                    BOOST_TEST(separation >= p.length() - p.tolerance() - 1e-9, file << " trial " << trial);
                    BOOST_TEST(separation <= p.length() + p.tolerance() + 1e-9, file << " trial " << trial);
                }
            }
        }
}

BOOST_AUTO_TEST_CASE(without_projection_a_separation_off_the_tolerance_is_refused)
{
    Problem p(kOpen);
    p.settings.projectSeparation = false;
    StepProblem box;
    p.encoding->makeBox(p.start.get(), nullptr, box);
    const auto from = p.poses(p.start.get());
    const Vec2 ci = from[0].robotI() + Vec2(4.0, 3.0);
    const Vec2 along(0.6, 0.8);
    std::vector<double> x(4);
    ob::ScopedState<> out(p.si());

    for (const double off : {p.length() + p.tolerance() + 1.0, p.length() - p.tolerance() - 1.0})
    {
        propose(x, 0, ci, ci + off * along);
        BOOST_TEST(!p.encoding->decode(x, p.start.get(), out.get()), "separation " << off);
        PairPose to;
        BOOST_TEST(!p.encoding->proposeMove(from[0], ci, ci + off * along, to), "separation " << off);
    }

    // A separation within the tolerance decodes and is kept.
    const double within = p.length() + 0.4 * p.tolerance();
    propose(x, 0, ci, ci + within * along);
    BOOST_TEST_REQUIRE(p.encoding->decode(x, p.start.get(), out.get()));
    const auto kept = p.poses(out.get());
    BOOST_TEST(std::abs((kept[0].robotJ() - kept[0].robotI()).norm() - within) <= 1e-9);

    // With the projection the same off proposal decodes, at the tolerance's end.
    p.settings.projectSeparation = true;
    const double off = p.length() + p.tolerance() + 1.0;
    propose(x, 0, ci, ci + off * along);
    BOOST_TEST_REQUIRE(p.encoding->decode(x, p.start.get(), out.get()));
    const auto projected = p.poses(out.get());
    BOOST_TEST(std::abs((projected[0].robotJ() - projected[0].robotI()).norm() - (p.length() + p.tolerance())) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(at_most_steps_keep_a_short_proposal_and_never_exceed_a_step)
{
    Problem p(kOpen);
    p.settings.fullStep = false;
    StepProblem box;
    p.encoding->makeBox(p.start.get(), nullptr, box);
    const auto from = p.poses(p.start.get());
    const double step = p.settings.stepSize;
    ob::ScopedState<> out(p.si());

    // A short translation of both robots is taken as proposed.
    const Vec2 shift(1.0, 0.5);
    std::vector<double> x(4);
    propose(x, 0, from[0].robotI() + shift, from[0].robotJ() + shift);
    BOOST_TEST_REQUIRE(p.encoding->decode(x, p.start.get(), out.get()));
    auto to = p.poses(out.get());
    BOOST_TEST((to[0].robotI() - (from[0].robotI() + shift)).norm() <= 1e-9);
    BOOST_TEST((to[0].robotJ() - (from[0].robotJ() + shift)).norm() <= 1e-9);
    BOOST_TEST(largerMove(from[0], to[0]) < step);

    // At full step the same proposal is stretched to a whole step.
    p.settings.fullStep = true;
    BOOST_TEST_REQUIRE(p.encoding->decode(x, p.start.get(), out.get()));
    to = p.poses(out.get());
    BOOST_TEST(std::abs(largerMove(from[0], to[0]) - step) <= 1e-9);

    // No proposal in the box moves a robot more than a step.
    p.settings.fullStep = false;
    ompl::RNG rng(9);
    for (int trial = 0; trial < 400; ++trial)
    {
        BOOST_TEST_REQUIRE(p.encoding->decode(inBox(box, rng), p.start.get(), out.get()));
        to = p.poses(out.get());
        BOOST_TEST(largerMove(from[0], to[0]) <= step + 1e-9, "trial " << trial);
    }
}

BOOST_AUTO_TEST_CASE(the_goal_is_within_a_step_exactly_when_every_robot_is)
{
    ompl::RNG rng(13);
    for (const double step : {20.0, 12.0})
    {
        Problem p(kOpen);
        p.settings.stepSize = step;
        const PairPose goal = p.poses(p.goal.get())[0];
        ob::ScopedState<> state(p.si());
        PairStateView::Poses poses{};

        BOOST_TEST(p.encoding->goalWithinStep(p.goal.get()));
        BOOST_TEST(!p.encoding->goalWithinStep(p.start.get()));

        // Robot i on its goal, robot j turned 100 degrees about it: one robot too far is enough.
        const double turn = 100.0 * M_PI / 180.0;
        poses[0].heading = goal.heading + turn;
        poses[0].separation = goal.separation;
        poses[0].center = goal.robotI() + 0.5 * goal.separation * poses[0].axis();
        BOOST_TEST_REQUIRE((poses[0].robotI() - goal.robotI()).norm() <= 1e-9);
        BOOST_TEST_REQUIRE((poses[0].robotJ() - goal.robotJ()).norm() > step);
        p.setup.view().write(poses, state.get());
        BOOST_TEST(!p.encoding->goalWithinStep(state.get()));

        // Poses about the goal: within a step exactly when both robots are.
        int within = 0, beyond = 0;
        for (int trial = 0; trial < 500; ++trial)
        {
            poses[0].center = goal.center + Vec2(rng.uniformReal(-1.5 * step, 1.5 * step),
                                                 rng.uniformReal(-1.5 * step, 1.5 * step));
            poses[0].heading = goal.heading + rng.uniformReal(-1.0, 1.0);
            poses[0].separation = p.length();
            p.setup.view().write(poses, state.get());
            const PairPose at = p.poses(state.get())[0];
            const bool expected =
                (at.robotI() - goal.robotI()).norm() <= step && (at.robotJ() - goal.robotJ()).norm() <= step;
            (expected ? within : beyond) += 1;
            BOOST_TEST(p.encoding->goalWithinStep(state.get()) == expected, "step " << step << " trial " << trial);
        }
        BOOST_TEST_REQUIRE(within > 20);
        BOOST_TEST_REQUIRE(beyond > 20);
    }

    // Two pairs: every pair must be within a step of its goal.
    Problem two(kTwoPairs);
    auto poses = two.poses(two.goal.get());
    ob::ScopedState<> state(two.si());
    two.setup.view().write(poses, state.get());
    BOOST_TEST(two.encoding->goalWithinStep(state.get()));
    poses[1] = two.poses(two.start.get())[1];
    two.setup.view().write(poses, state.get());
    BOOST_TEST(!two.encoding->goalWithinStep(state.get()));
}

BOOST_AUTO_TEST_CASE(a_fixed_pair_decodes_to_its_fixed_pose_whatever_x_says)
{
    Problem p(kTwoPairs);
    StepProblem box;
    p.encoding->makeBox(p.start.get(), nullptr, box);
    const auto from = p.poses(p.start.get());
    PairPose held;
    held.center = from[0].center + Vec2(3.0, -4.0);
    held.heading = from[0].heading + 0.3;
    held.separation = p.length() - 0.2;
    p.encoding->fixPair(0, true, held);

    ompl::RNG rng(21);
    ob::ScopedState<> out(p.si());
    std::vector<std::vector<double>> decisions;
    for (int trial = 0; trial < 100; ++trial)
        decisions.push_back(inBox(box, rng));
    // Pair 0 proposing no motion at all (refused at full step if it were free), and an absurd separation.
    std::vector<double> still = decisionAt(from, p.pairs());
    propose(still, 1, Vec2(still[4] + 2.0, still[5]), Vec2(still[6] + 2.0, still[7]));
    decisions.push_back(still);
    std::vector<double> absurd = decisions.front();
    propose(absurd, 0, Vec2(0.0, 0.0), Vec2(300.0, 300.0));
    decisions.push_back(absurd);

    for (std::size_t d = 0; d < decisions.size(); ++d)
    {
        BOOST_TEST_REQUIRE(p.encoding->decode(decisions[d], p.start.get(), out.get()), "decision " << d);
        const auto to = p.poses(out.get());
        BOOST_TEST(robotDistance(to[0], held) <= 1e-9, "decision " << d);
        // The free pair still decodes its decision: a full step.
        BOOST_TEST(std::abs(largerMove(from[1], to[1]) - p.settings.stepSize) <= 1e-9, "decision " << d);
    }

    // Freed, pair 0 decodes its own decision again.
    p.encoding->fixPair(0, false, held);
    BOOST_TEST_REQUIRE(p.encoding->decode(decisions.front(), p.start.get(), out.get()));
    const auto freed = p.poses(out.get());
    BOOST_TEST(robotDistance(freed[0], held) > 1e-3);
    BOOST_TEST(std::abs(largerMove(from[0], freed[0]) - p.settings.stepSize) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(a_pair_within_a_step_of_its_goal_is_sent_straight_to_it)
{
    Problem p(kTwoPairs);
    auto poses = p.poses(p.start.get());
    const auto goal = p.poses(p.goal.get());
    poses[0] = goal[0];
    poses[0].center += Vec2(0.3 * p.settings.stepSize, -0.2 * p.settings.stepSize);
    ob::ScopedState<> current(p.si());
    p.setup.view().write(poses, current.get());

    StepProblem box;
    p.encoding->makeBox(current.get(), nullptr, box);
    BOOST_TEST(p.encoding->arrived(0));
    BOOST_TEST(!p.encoding->arrived(1));
    const std::vector<double> atGoal = decisionAt(goal, p.pairs());
    for (std::size_t v = 0; v < 4; ++v)
    {
        BOOST_TEST(box.lower[v] == atGoal[v], v);
        BOOST_TEST(box.upper[v] == atGoal[v], v);
        BOOST_TEST(box.initial[v] == atGoal[v], v);
    }
    BOOST_TEST(box.upper[4] - box.lower[4] == 2.0 * p.settings.stepSize);

    ompl::RNG rng(3);
    ob::ScopedState<> out(p.si());
    std::vector<double> x = inBox(box, rng);
    propose(x, 0, Vec2(0.0, 0.0), Vec2(1.0, 1.0));  // ignored: the pair is held at its goal
    BOOST_TEST_REQUIRE(p.encoding->decode(x, current.get(), out.get()));
    BOOST_TEST(robotDistance(p.poses(out.get())[0], goal[0]) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(an_undecodable_decision_costs_more_than_the_collision_penalty)
{
    Problem p(kOpen);
    StepProblem box;
    p.encoding->makeBox(p.start.get(), nullptr, box);
    const auto from = p.poses(p.start.get());
    ob::ScopedState<> scratch(p.si());
    const double penalty = p.fitness.getCollisionPenalty();

    // A full step that does not move.
    bool decoded = true;
    const std::vector<double> still = decisionAt(from, 1);
    double f = p.encoding->evaluate(still, p.start.get(), scratch.get(), true, decoded);
    BOOST_TEST(!decoded);
    BOOST_TEST(f > penalty);

    // A separation off the tolerance without the projection.
    p.settings.projectSeparation = false;
    std::vector<double> x(4);
    propose(x, 0, from[0].robotI(), from[0].robotI() + Vec2(p.length() + p.tolerance() + 2.0, 0.0));
    decoded = true;
    f = p.encoding->evaluate(x, p.start.get(), scratch.get(), false, decoded);
    BOOST_TEST(!decoded);
    BOOST_TEST(f > penalty);

    // A decodable step in the open world is valid: no penalty.
    decoded = false;
    f = p.encoding->evaluate(box.initial, p.start.get(), scratch.get(), true, decoded);
    BOOST_TEST(decoded);
    BOOST_TEST(f < penalty);
    BOOST_TEST(!p.fitness.isPenalized(f));
}

BOOST_AUTO_TEST_CASE(evaluate_is_deterministic_and_decodes_like_decode)
{
    for (const char *file : {kOpen, kTwoPairs})
    {
        Problem p(file);
        StepProblem box;
        p.encoding->makeBox(p.start.get(), nullptr, box);
        ompl::RNG rng(31);
        ob::ScopedState<> a(p.si()), b(p.si()), decodedState(p.si());
        for (int trial = 0; trial < 100; ++trial)
        {
            const std::vector<double> x = inBox(box, rng);
            for (const bool motion : {false, true})
            {
                bool decodedA = false, decodedB = false;
                const double fa = p.encoding->evaluate(x, p.start.get(), a.get(), motion, decodedA);
                const double fb = p.encoding->evaluate(x, p.start.get(), b.get(), motion, decodedB);
                BOOST_TEST(fa == fb, file << " trial " << trial);
                BOOST_TEST(decodedA == decodedB, file << " trial " << trial);
                BOOST_TEST_REQUIRE(p.encoding->decode(x, p.start.get(), decodedState.get()));
                BOOST_TEST(p.si()->distance(a.get(), decodedState.get()) <= 1e-12, file << " trial " << trial);
            }
        }
    }
}

BOOST_AUTO_TEST_CASE(a_step_toward_the_goal_is_fitter_than_one_away_from_it)
{
    Problem p(kOpen);
    StepProblem box;
    p.encoding->makeBox(p.start.get(), nullptr, box);
    const auto from = p.poses(p.start.get());
    const auto goal = p.poses(p.goal.get());
    const Vec2 toward = (goal[0].center - from[0].center).normalized() * p.settings.stepSize;
    std::vector<double> ahead(4), back(4);
    propose(ahead, 0, from[0].robotI() + toward, from[0].robotJ() + toward);
    propose(back, 0, from[0].robotI() - toward, from[0].robotJ() - toward);
    ob::ScopedState<> scratch(p.si());
    bool decoded = false;
    const double fAhead = p.encoding->evaluate(ahead, p.start.get(), scratch.get(), true, decoded);
    BOOST_TEST_REQUIRE(decoded);
    const double fBack = p.encoding->evaluate(back, p.start.get(), scratch.get(), true, decoded);
    BOOST_TEST_REQUIRE(decoded);
    BOOST_TEST(fAhead < fBack);
}

BOOST_AUTO_TEST_CASE(progress_is_zero_at_the_goal_and_the_robots_goal_distances_elsewhere)
{
    for (const char *file : {kOpen, kTwoPairs})
    {
        Problem p(file);
        BOOST_TEST(p.encoding->guides().empty());
        BOOST_TEST(std::abs(p.encoding->progress(p.goal.get())) <= 1e-9, file);
        const auto from = p.poses(p.start.get());
        const auto goal = p.poses(p.goal.get());
        double sum = 0.0;
        for (std::size_t k = 0; k < p.pairs(); ++k)
            sum += (from[k].robotI() - goal[k].robotI()).norm() + (from[k].robotJ() - goal[k].robotJ()).norm();
        BOOST_TEST(p.encoding->progress(p.start.get()) > p.encoding->progress(p.goal.get()), file);
        BOOST_TEST(std::abs(p.encoding->progress(p.start.get()) - sum) <= 1e-9 * sum, file);
    }
}

BOOST_AUTO_TEST_CASE(guides_give_a_small_cost_at_the_goal_and_a_larger_finite_one_at_the_start)
{
    for (const char *file : {kOpen, kTwoPairs})
    {
        Problem p(file);
        p.settings.guidedGoal = true;
        BOOST_TEST_REQUIRE(p.encoding->buildGuides(PairGuideOptions(), 1, ob::plannerNonTerminatingCondition()),
                           file);
        BOOST_TEST_REQUIRE(p.encoding->guides().size() == p.pairs(), file);
        BOOST_TEST(p.encoding->guideBytes() > 0u, file);
        const auto from = p.poses(p.start.get());
        const auto goal = p.poses(p.goal.get());
        const double step = p.settings.stepSize;
        double sum = 0.0;
        for (std::size_t k = 0; k < p.pairs(); ++k)
        {
            BOOST_TEST(p.encoding->guides()[k] != nullptr);
            const double atGoal = p.encoding->guideCost(k, goal[k]);
            const double atStart = p.encoding->guideCost(k, from[k]);
            BOOST_TEST(atGoal >= 0.0, file << " pair " << k);
            BOOST_TEST(atGoal < step, file << " pair " << k << ": " << atGoal);
            BOOST_TEST(std::isfinite(atStart), file << " pair " << k);
            BOOST_TEST(atStart > atGoal + step, file << " pair " << k << ": " << atStart);
            sum += p.encoding->guides()[k]->costToGo(from[k]);
        }
        // The measure of progress follows the guides where they reach.
        BOOST_TEST(std::abs(p.encoding->progress(p.start.get()) - sum) <= 1e-9 * sum, file);
        BOOST_TEST(p.encoding->progress(p.goal.get()) < p.pairs() * step, file);

        // Without the guided goal term the encoding has no guided cost.
        p.settings.guidedGoal = false;
        BOOST_TEST(std::isinf(p.encoding->guideCost(0, from[0])), file);
    }
}
