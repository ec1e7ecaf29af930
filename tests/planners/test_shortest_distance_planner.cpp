// SPDX-License-Identifier: BSD-3-Clause
// SDA (ShortestDistancePlanner): straight arrival in an open world, validated exact plans on every paper
// scenario (independent PlanValidator), determinism without randomness, waits and stalls in a trap,
// parameters, and refusal of non-pair problems.
#define BOOST_TEST_MODULE shortest_distance_planner
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/PlannerRegistry.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/planners/ShortestDistancePlanner.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace twinmcs;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Seeded
    {
        Seeded()
        {
            ompl::RNG::setSeed(29);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    };
    const Seeded seeded;

    bool mentions(const ompl::Exception &e, const std::string &a, const std::string &b)
    {
        const std::string what = e.what();
        return what.find(a) != std::string::npos && what.find(b) != std::string::npos;
    }

    /** Solves `scenario` with SDA; returns the status and fills the path's states as reals. */
    ob::PlannerStatus solve(const ScenarioSetup &setup, std::vector<std::vector<double>> &states,
                            const std::vector<std::string> &params = {})
    {
        auto planner = std::make_shared<ShortestDistancePlanner>(setup.spaceInformation());
        for (const std::string &param : params)
            BOOST_TEST_REQUIRE(planner->params().setParam(param.substr(0, param.find('=')),
                                                          param.substr(param.find('=') + 1)));
        const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus status = planner->solve(20.0);
        states.clear();
        if (pdef->hasSolution())
        {
            const auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
            for (const ob::State *s : path->getStates())
            {
                std::vector<double> reals;
                setup.spaceInformation()->getStateSpace()->copyToReals(reals, s);
                states.push_back(reals);
            }
        }
        return status;
    }
}  // namespace

BOOST_AUTO_TEST_CASE(is_registered_and_named)
{
    const PlannerInfo &info = PlannerRegistry::builtIn().find("sda");
    BOOST_TEST(!info.optimizing);
    BOOST_TEST(!info.simplify);
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    BOOST_TEST(info.make(setup.spaceInformation())->getName() == "SDA");
}

BOOST_AUTO_TEST_CASE(open_world_arrives_straight_in_the_fewest_steps)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    std::vector<std::vector<double>> states;
    BOOST_TEST_REQUIRE(solve(setup, states) == ob::PlannerStatus::EXACT_SOLUTION);
    // Every step moves the stick centre straight at the goal: the path is a straight line.
    const std::vector<double> &a = states.front(), &b = states.back();
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    for (const auto &s : states)
    {
        const double cross = (b[0] - a[0]) * (s[1] - a[1]) - (b[1] - a[1]) * (s[0] - a[0]);
        BOOST_TEST(std::abs(cross) / length < 1e-6);
    }
    BOOST_TEST(states.size() - 1 == static_cast<std::size_t>(std::ceil(length / 20.0)));
}

BOOST_AUTO_TEST_CASE(paper_scenarios_give_exact_plans_the_validator_accepts)
{
    for (const std::string count : {"8", "10", "12", "15"})
    {
        const Scenario scenario = loadScenario("scenarios/paper-static-" + count + ".yaml");
        const ScenarioSetup setup(scenario);
        auto planner = std::make_shared<ShortestDistancePlanner>(setup.spaceInformation());
        const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus status = planner->solve(20.0);
        BOOST_TEST((status == ob::PlannerStatus::EXACT_SOLUTION), count << ": " << status.asString());
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        const Plan plan = setup.makePlan(*pdef->getSolutionPath()->as<og::PathGeometric>(), "sda", 1, 0.0);
        const PlanValidator validator(scenario);
        const auto violations = validator.validate(plan);
        BOOST_TEST((plan.status == PlanStatus::Exact), count);
        BOOST_TEST(violations.empty(), count << ": " << (violations.empty() ? "" : violations.front().what));
        BOOST_TEST(std::stoul(planner->getPlannerProgressProperties().at("fitness evaluations INTEGER")()) > 0u);
    }
}

BOOST_AUTO_TEST_CASE(the_same_problem_gives_the_same_search_whatever_the_seed)
{
    // SDA's search has no randomness; the anytime improvement after it draws random shortcuts from the
    // planner's seeded generator, so it is left out here (two planners, two seeds).
    const ScenarioSetup setup(loadScenario("scenarios/paper-static-12.yaml"));
    std::vector<std::vector<double>> first, second;
    BOOST_TEST_REQUIRE(solve(setup, first, {"anytime=0"}) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST_REQUIRE(solve(setup, second, {"anytime=0"}) == ob::PlannerStatus::EXACT_SOLUTION);
    BOOST_TEST_REQUIRE(first.size() == second.size());
    for (std::size_t i = 0; i < first.size(); ++i)
        BOOST_TEST(first[i] == second[i], boost::test_tools::per_element());
    // Fewer headings change the path: the parameter is used.
    std::vector<std::vector<double>> coarse;
    solve(setup, coarse, {"anytime=0", "headings=8"});
    BOOST_TEST((coarse != first));
}

BOOST_AUTO_TEST_CASE(concave_trap_stops_short_after_waiting_in_the_papers_reading)
{
    const ScenarioSetup setup(loadScenario("scenarios/concave-trap.yaml"));
    auto planner = std::make_shared<ShortestDistancePlanner>(setup.spaceInformation());
    planner->setGoalTerm("straight");
    planner->setRecovery("none");
    planner->setProblemDefinition(setup.makeProblemDefinition());
    const ob::PlannerStatus status = planner->solve(20.0);
    BOOST_TEST((status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::TIMEOUT),
               status.asString());
    BOOST_TEST(planner->getStepCount() <= planner->getMaxSteps());
}

BOOST_AUTO_TEST_CASE(concave_trap_is_left_when_guided)
{
    const ScenarioSetup setup(loadScenario("scenarios/concave-trap.yaml"));
    auto planner = std::make_shared<ShortestDistancePlanner>(setup.spaceInformation());
    const ob::ProblemDefinitionPtr pdef = setup.makeProblemDefinition();
    planner->setProblemDefinition(pdef);
    BOOST_TEST_REQUIRE(planner->solve(20.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
        BOOST_TEST(setup.spaceInformation()->checkMotion(path->getState(i - 1), path->getState(i)), "segment " << i);
}

BOOST_AUTO_TEST_CASE(out_of_range_parameters_throw_naming_parameter_and_value)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    ShortestDistancePlanner sda(setup.spaceInformation());
    BOOST_CHECK_EXCEPTION(sda.setHeadingCount(3), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "headings", "3"); });
    BOOST_CHECK_EXCEPTION(sda.setRotationCount(21), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "rotations", "21"); });
    BOOST_CHECK_EXCEPTION(sda.setRotationStep(0.0), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "rotation_step", "0"); });
    BOOST_CHECK_EXCEPTION(sda.setRectangleMargin(-2.0), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "rectangle_margin", "-2"); });
    BOOST_CHECK_EXCEPTION(sda.setHeadingWeight(-1.0), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "heading_weight", "-1"); });
    BOOST_TEST(sda.params().setParam("headings", "36"));
    BOOST_TEST(sda.getHeadingCount() == 36u);
    BOOST_CHECK_EXCEPTION(sda.params().setParam("headings", "2"), ompl::Exception,
                          [](const ompl::Exception &e) { return mentions(e, "headings", "2"); });
    BOOST_TEST(sda.getHeadingCount() == 36u);
}

BOOST_AUTO_TEST_CASE(aborts_on_a_space_without_robot_pairs)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 100.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State *) { return true; });
    ob::ScopedState<> start(space), goal(space);
    start[0] = 10.0;
    start[1] = 10.0;
    goal[0] = 90.0;
    goal[1] = 90.0;
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(std::make_shared<ShortestDistancePlanner>(ss.getSpaceInformation()));
    BOOST_TEST((ss.solve(1.0) == ob::PlannerStatus::ABORT));
}
