// SPDX-License-Identifier: BSD-3-Clause
// The step encoding of generic real-coordinate spaces (RealVectorEncoding), constructed directly on a 2-D
// RealVectorStateSpace and an SE(2) problem: the dimension, full steps of exactly step_size in state-space
// distance, shorter steps into a goal nearer than one, no step longer than step_size across the SO(2) wrap, and
// the goal's proximity and progress as the space and the goal measure them.
#define BOOST_TEST_MODULE test_planners_real_vector_encoding
#include <boost/test/unit_test.hpp>

#include <twinmcs/planners/RealVectorEncoding.h>
#include <twinmcs/planners/StepFitness.h>
#include <twinmcs/planners/StepSettings.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

using namespace twinmcs;
namespace ob = ompl::base;

namespace
{
    struct Quiet
    {
        Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    ob::SpaceInformationPtr alwaysValid(const ob::StateSpacePtr &space)
    {
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    ob::SpaceInformationPtr plane()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 100.0);
        return alwaysValid(space);
    }

    ob::SpaceInformationPtr se2()
    {
        auto space = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(100.0);
        space->setBounds(bounds);
        return alwaysValid(space);
    }

    ob::ScopedState<> at(const ob::SpaceInformationPtr &si, const std::vector<double> &reals)
    {
        ob::ScopedState<> state(si);
        si->getStateSpace()->copyFromReals(state.get(), reals);
        si->enforceBounds(state.get());
        return state;
    }

    std::shared_ptr<ob::GoalState> goalAt(const ob::SpaceInformationPtr &si, const std::vector<double> &reals)
    {
        auto goal = std::make_shared<ob::GoalState>(si);
        goal->setState(at(si, reals));
        goal->setThreshold(1.0);
        return goal;
    }

    // A disc of radius 3 about a centre of the plane: its goal distance is not the distance to the centre.
    class DiscGoal : public ob::GoalRegion
    {
    public:
        DiscGoal(const ob::SpaceInformationPtr &si, double x, double y) : ob::GoalRegion(si), x_(x), y_(y)
        {
            setThreshold(0.0);
        }
        double distanceGoal(const ob::State *state) const override
        {
            const auto *s = state->as<ob::RealVectorStateSpace::StateType>();
            return std::max(0.0, std::hypot(s->values[0] - x_, s->values[1] - y_) - 3.0);
        }

    private:
        double x_, y_;
    };

    std::vector<double> inBox(const StepProblem &box, ompl::RNG &rng)
    {
        std::vector<double> x(box.lower.size());
        for (std::size_t v = 0; v < x.size(); ++v)
            x[v] = rng.uniformReal(box.lower[v], box.upper[v]);
        return x;
    }
}  // namespace

BOOST_GLOBAL_FIXTURE(Quiet);

BOOST_AUTO_TEST_CASE(the_dimension_is_the_number_of_real_coordinates)
{
    const StepSettings settings;
    const StepFitness fitness;
    {
        const auto si = plane();
        const auto start = at(si, {10.0, 10.0});
        const auto goal = goalAt(si, {90.0, 90.0});
        const RealVectorEncoding encoding(si, goal, goal->getState(), start.get(), settings, fitness);
        BOOST_TEST(encoding.dimension() == 2u);
    }
    {
        const auto si = se2();
        const auto start = at(si, {10.0, 10.0, 0.5});
        const auto goal = goalAt(si, {90.0, 90.0, -0.5});
        const RealVectorEncoding encoding(si, goal, goal->getState(), start.get(), settings, fitness);
        BOOST_TEST(encoding.dimension() == 3u);
    }
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(5);
        space->setBounds(-1.0, 1.0);
        const auto si = alwaysValid(space);
        const auto start = at(si, {0.0, 0.0, 0.0, 0.0, 0.0});
        const auto goal = goalAt(si, {0.5, 0.5, 0.5, 0.5, 0.5});
        const RealVectorEncoding encoding(si, goal, goal->getState(), start.get(), settings, fitness);
        BOOST_TEST(encoding.dimension() == 5u);
    }
}

BOOST_AUTO_TEST_CASE(the_box_spans_one_step_around_the_current_coordinates)
{
    StepSettings settings;
    settings.stepSize = 5.0;
    const StepFitness fitness;
    const auto si = plane();
    const auto start = at(si, {30.0, 40.0});
    const auto goal = goalAt(si, {80.0, 41.0});
    RealVectorEncoding encoding(si, goal, goal->getState(), start.get(), settings, fitness);
    StepProblem box;
    encoding.makeBox(start.get(), nullptr, box);
    BOOST_TEST_REQUIRE(box.lower.size() == 2u);
    BOOST_TEST_REQUIRE(box.upper.size() == 2u);
    BOOST_TEST_REQUIRE(box.initial.size() == 2u);
    const double c[2] = {30.0, 40.0};
    for (std::size_t v = 0; v < 2; ++v)
    {
        BOOST_TEST(box.lower[v] == c[v] - 5.0);
        BOOST_TEST(box.upper[v] == c[v] + 5.0);
        BOOST_TEST(box.initial[v] >= box.lower[v]);
        BOOST_TEST(box.initial[v] <= box.upper[v]);
    }
    // The habitat heads for the goal: the goal's coordinates clamped into the box.
    BOOST_TEST(box.initial[0] == 35.0);
    BOOST_TEST(box.initial[1] == 41.0);
}

BOOST_AUTO_TEST_CASE(a_far_proposal_moves_exactly_one_step_toward_it)
{
    ompl::RNG rng(7);
    StepSettings settings;
    const StepFitness fitness;
    const auto si = plane();
    const auto current = at(si, {30.0, 40.0});
    const auto goal = goalAt(si, {80.0, 70.0});
    RealVectorEncoding encoding(si, goal, goal->getState(), current.get(), settings, fitness);
    ob::ScopedState<> out(si);
    for (const double step : {5.0, 1.5, 12.0})
    {
        settings.stepSize = step;
        StepProblem box;
        encoding.makeBox(current.get(), nullptr, box);
        std::vector<std::vector<double>> proposals{{95.0, 5.0}, {31.0, 40.5}, box.initial};
        for (int trial = 0; trial < 200; ++trial)
            proposals.push_back(inBox(box, rng));
        for (const std::vector<double> &x : proposals)
        {
            BOOST_TEST_REQUIRE(encoding.decode(x, current.get(), out.get()));
            BOOST_TEST(std::abs(si->distance(current.get(), out.get()) - step) <= 1e-9 * step,
                       "step " << step << " to (" << x[0] << ", " << x[1] << ")");
            // Along the proposal's direction.
            const double *o = out->as<ob::RealVectorStateSpace::StateType>()->values;
            const double mx = o[0] - 30.0, my = o[1] - 40.0, px = x[0] - 30.0, py = x[1] - 40.0;
            BOOST_TEST(std::abs(mx * py - my * px) <= 1e-9 * std::hypot(px, py) * step);
            BOOST_TEST(mx * px + my * py > 0.0);
        }
        // At full step a proposal that does not move is refused.
        BOOST_TEST(!encoding.decode({30.0, 40.0}, current.get(), out.get()));
    }

    // The same on SE(2) away from the angle wrap: the distance weighs the heading as the space does.
    settings.stepSize = 1.0;
    const auto sse = se2();
    const auto now = at(sse, {50.0, 50.0, 0.2});
    const auto target = goalAt(sse, {90.0, 80.0, 0.5});
    RealVectorEncoding turning(sse, target, target->getState(), now.get(), settings, fitness);
    StepProblem box;
    turning.makeBox(now.get(), nullptr, box);
    ob::ScopedState<> moved(sse);
    for (int trial = 0; trial < 200; ++trial)
    {
        BOOST_TEST_REQUIRE(turning.decode(inBox(box, rng), now.get(), moved.get()));
        BOOST_TEST(std::abs(sse->distance(now.get(), moved.get()) - 1.0) <= 1e-6, "trial " << trial);
    }
}

BOOST_AUTO_TEST_CASE(near_the_goal_a_proposal_at_the_goal_is_taken_at_less_than_a_full_step)
{
    StepSettings settings;
    settings.stepSize = 5.0;
    const StepFitness fitness;
    const auto si = plane();
    const auto goal = goalAt(si, {80.0, 70.0});
    const auto near = at(si, {78.0, 68.5});
    BOOST_TEST_REQUIRE(si->distance(near.get(), goal->getState()) < settings.stepSize);
    RealVectorEncoding encoding(si, goal, goal->getState(), near.get(), settings, fitness);
    StepProblem box;
    encoding.makeBox(near.get(), nullptr, box);
    BOOST_TEST(box.initial[0] == 80.0);
    BOOST_TEST(box.initial[1] == 70.0);

    ob::ScopedState<> out(si);
    BOOST_TEST_REQUIRE(encoding.decode({80.0, 70.0}, near.get(), out.get()));
    BOOST_TEST(si->distance(out.get(), goal->getState()) <= 1e-9);
    BOOST_TEST(si->distance(near.get(), out.get()) < settings.stepSize);
    // Any point up to a step away is taken as it is; farther ones are shortened to a step.
    BOOST_TEST_REQUIRE(encoding.decode({79.0, 69.0}, near.get(), out.get()));
    BOOST_TEST(si->distance(out.get(), at(si, {79.0, 69.0}).get()) <= 1e-9);
    BOOST_TEST_REQUIRE(encoding.decode({82.0, 72.5}, near.get(), out.get()));
    BOOST_TEST(std::abs(si->distance(near.get(), out.get()) - settings.stepSize) <= 1e-9);

    // From farther than a step, the same proposal is stretched to a full step.
    const auto far = at(si, {72.0, 62.0});
    BOOST_TEST_REQUIRE(si->distance(far.get(), goal->getState()) > settings.stepSize);
    encoding.makeBox(far.get(), nullptr, box);
    BOOST_TEST_REQUIRE(encoding.decode({73.0, 63.0}, far.get(), out.get()));
    BOOST_TEST(std::abs(si->distance(far.get(), out.get()) - settings.stepSize) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(se2_steps_across_the_angle_wrap_never_exceed_the_step_size)
{
    ompl::RNG rng(19);
    const StepFitness fitness;
    const auto si = se2();
    for (const double heading : {3.0, -3.0, M_PI - 1e-3})
        for (const double step : {0.5, 2.0, 5.0, 9.0})
        {
            StepSettings settings;
            settings.stepSize = step;
            const auto current = at(si, {50.0, 50.0, heading});
            const auto goal = goalAt(si, {10.0, 90.0, -heading});
            RealVectorEncoding encoding(si, goal, goal->getState(), current.get(), settings, fitness);
            StepProblem box;
            encoding.makeBox(current.get(), nullptr, box);
            ob::ScopedState<> out(si);
            int across = 0;
            for (int trial = 0; trial < 300; ++trial)
            {
                const std::vector<double> x = inBox(box, rng);
                if (std::abs(x[2]) > M_PI)
                    ++across;
                BOOST_TEST_REQUIRE(encoding.decode(x, current.get(), out.get()));
                const double moved = si->distance(current.get(), out.get());
                BOOST_TEST(moved <= step * (1.0 + 1e-6),
                           "heading " << heading << " step " << step << " trial " << trial << ": moved " << moved);
                BOOST_TEST(moved > 0.0, "heading " << heading << " step " << step << " trial " << trial);
            }
            // The proposals do cross the wrap.
            BOOST_TEST_REQUIRE(across > 30, "heading " << heading << " step " << step);
        }
}

BOOST_AUTO_TEST_CASE(goal_within_step_and_progress_agree_with_the_space_and_the_goal)
{
    ompl::RNG rng(23);
    const StepFitness fitness;
    StepSettings settings;
    settings.stepSize = 4.0;
    // The plane with a goal state, SE(2) with a goal state, the plane with a disc whose distance is not the
    // distance to its centre.
    const auto flat = plane();
    const auto turning = se2();
    struct Case
    {
        ob::SpaceInformationPtr si;
        ob::GoalPtr goal;
        ob::ScopedState<> goalState;
        std::vector<double> start;
    };
    std::vector<Case> cases;
    cases.push_back({flat, goalAt(flat, {60.0, 40.0}), at(flat, {60.0, 40.0}), {20.0, 20.0}});
    cases.push_back({turning, goalAt(turning, {60.0, 40.0, 3.0}), at(turning, {60.0, 40.0, 3.0}), {20.0, 20.0, 0.0}});
    cases.push_back({flat, std::make_shared<DiscGoal>(flat, 60.0, 40.0), at(flat, {60.0, 40.0}), {20.0, 20.0}});
    for (std::size_t c = 0; c < cases.size(); ++c)
    {
        const Case &k = cases[c];
        const auto start = at(k.si, k.start);
        const RealVectorEncoding encoding(k.si, k.goal, k.goalState.get(), start.get(), settings, fitness);
        BOOST_TEST(!encoding.goalWithinStep(start.get()), c);
        BOOST_TEST(encoding.goalWithinStep(k.goalState.get()), c);
        int within = 0, beyond = 0;
        for (int trial = 0; trial < 400; ++trial)
        {
            std::vector<double> reals{60.0 + rng.uniformReal(-8.0, 8.0), 40.0 + rng.uniformReal(-8.0, 8.0)};
            if (k.start.size() == 3)
                reals.push_back(rng.uniformReal(-M_PI, M_PI));
            const auto state = at(k.si, reals);
            const bool expected = k.si->distance(state.get(), k.goalState.get()) <= settings.stepSize;
            (expected ? within : beyond) += 1;
            BOOST_TEST(encoding.goalWithinStep(state.get()) == expected, "case " << c << " trial " << trial);
            double d = -1.0;
            k.goal->isSatisfied(state.get(), &d);
            BOOST_TEST(encoding.progress(state.get()) == d, "case " << c << " trial " << trial);
        }
        BOOST_TEST_REQUIRE(within > 10, c);
        BOOST_TEST_REQUIRE(beyond > 10, c);
        double atGoal = -1.0;
        k.goal->isSatisfied(k.goalState.get(), &atGoal);
        BOOST_TEST(encoding.progress(k.goalState.get()) == atGoal, c);
        BOOST_TEST(encoding.progress(k.goalState.get()) <= 1e-12, c);
        BOOST_TEST(encoding.progress(start.get()) > encoding.progress(k.goalState.get()), c);
    }
    // The disc's measure of progress is its own, not the distance to its centre.
    const auto off = at(flat, {70.0, 40.0});
    const RealVectorEncoding disc(flat, cases[2].goal, cases[2].goalState.get(), off.get(), settings, fitness);
    BOOST_TEST(std::abs(disc.progress(off.get()) - 7.0) <= 1e-12);
}
