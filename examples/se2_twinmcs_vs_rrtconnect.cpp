// SPDX-License-Identifier: BSD-3-Clause
// A plain OMPL problem, nothing twinmcs-specific but the planner: a point robot with a heading (SE(2)) in a
// 100 x 100 square with two discs in the way, solved by TwinMCS and by RRT-Connect through SimpleSetup.
//   example_se2_twinmcs_vs_rrtconnect [--time-limit S]   (or the time limit alone; --help for the options)
#include "ExampleCommandLine.h"

#include <twinmcs/planners/TwinMCS.h>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    // Clearance from two discs of radius 12 at (35, 40) and (65, 60), with exact distances.
    class DiscsChecker : public ob::StateValidityChecker
    {
    public:
        explicit DiscsChecker(const ob::SpaceInformationPtr &si) : ob::StateValidityChecker(si)
        {
            specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
        }
        bool isValid(const ob::State *state) const override
        {
            return si_->satisfiesBounds(state) && clearance(state) > 0.0;
        }
        double clearance(const ob::State *state) const override
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            const double a = std::hypot(s->getX() - 35.0, s->getY() - 40.0) - 12.0;
            const double b = std::hypot(s->getX() - 65.0, s->getY() - 60.0) - 12.0;
            return std::min(a, b);
        }
    };

    bool solveWith(og::SimpleSetup &ss, const ob::PlannerPtr &planner, double timeLimit)
    {
        ss.clear();
        ss.setPlanner(planner);
        const ob::PlannerStatus status = ss.solve(timeLimit);
        std::cout << planner->getName() << ": " << status.asString();
        if (ss.haveSolutionPath())
            std::cout << ", " << ss.getSolutionPath().getStateCount() << " states, length "
                      << ss.getSolutionPath().length();
        std::cout << "\n";
        return status == ob::PlannerStatus::EXACT_SOLUTION;
    }
}  // namespace

int main(int argc, char **argv)
{
    namespace ex = twinmcs::examples;
    const std::string name = "example_se2_twinmcs_vs_rrtconnect";
    double timeLimit = 5.0;
    ex::po::options_description options("options");
    options.add_options()("time-limit", ex::po::value(&timeLimit)->default_value(timeLimit)->value_name("S"),
                          "time limit of each planner, s (> 0)");
    ex::po::positional_options_description positional;
    positional.add("time-limit", 1);
    ex::po::variables_map vm;
    if (const auto status = ex::parseExampleCommandLine(
            argc, argv, name,
            "Solves an SE(2) problem (two discs in a 100 x 100 square) with TwinMCS and with RRT-Connect.", options,
            positional, vm))
        return *status;
    if (!(std::isfinite(timeLimit) && timeLimit > 0.0))
        return ex::refuse(name, "time-limit", "must be positive, got " + ex::text(timeLimit));
    ompl::RNG::setSeed(3);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(100.0);
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(std::make_shared<DiscsChecker>(ss.getSpaceInformation()));
    ss.getSpaceInformation()->setStateValidityCheckingResolution(0.005);

    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(5.0, 5.0);
    start->setYaw(0.0);
    goal->setXY(95.0, 95.0);
    goal->setYaw(1.0);
    ss.setStartAndGoalStates(start, goal, 1.0);

    auto twin = std::make_shared<twinmcs::TwinMCS>(ss.getSpaceInformation());
    twin->setStepSize(5.0);
    twin->setClearanceThreshold(3.0);
    const bool twinSolved = solveWith(ss, twin, timeLimit);
    const bool rrtSolved = solveWith(ss, std::make_shared<og::RRTConnect>(ss.getSpaceInformation()), timeLimit);
    return twinSolved && rrtSolved ? ex::kExitOk : ex::kExitFailure;
}
