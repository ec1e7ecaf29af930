// SPDX-License-Identifier: BSD-3-Clause
// ImperialistFireflyPlanner (ICFA) and ArtificialBeeColonyPlanner (ABCO): exact plans on the paper scenarios
// that the independent validator accepts, the same path from the same seed, parameters, and the per-step
// evaluation budget.
#define BOOST_TEST_MODULE competitor_planners
#include <boost/test/unit_test.hpp>

#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/planners/ArtificialBeeColonyPlanner.h>
#include <twinmcs/planners/ImperialistFireflyPlanner.h>
#include <twinmcs/planners/ScenarioSetup.h>
#include <twinmcs/validity/PlanValidator.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/filesystem.hpp>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace twinmcs;
namespace ob = ompl::base;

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

    /** The generous upper bound of every solve (s); the planners stop on their own long before. */
    constexpr double kTimeLimit = 120.0;

    using MakePlanner = std::function<std::shared_ptr<StepwisePlanner>(const ob::SpaceInformationPtr &)>;

    /** The two planners under test, by OMPL name. */
    const std::vector<std::pair<std::string, MakePlanner>> &planners()
    {
        static const std::vector<std::pair<std::string, MakePlanner>> all{
            {"ICFA", [](const ob::SpaceInformationPtr &si) { return std::make_shared<ImperialistFireflyPlanner>(si); }},
            {"ABCO", [](const ob::SpaceInformationPtr &si) { return std::make_shared<ArtificialBeeColonyPlanner>(si); }},
        };
        return all;
    }

    bool mentions(const ompl::Exception &e, const std::string &a, const std::string &b)
    {
        const std::string what = e.what();
        return what.find(a) != std::string::npos && what.find(b) != std::string::npos;
    }

    /** Solves the setup's problem with `planner`; the solution path, or null. */
    std::shared_ptr<ompl::geometric::PathGeometric> solve(const ScenarioSetup &setup, StepwisePlanner &planner,
                                                          ob::PlannerStatus &status)
    {
        auto pdef = setup.makeProblemDefinition();
        planner.setProblemDefinition(pdef);
        if (!planner.isSetup())
            planner.setup();
        status = planner.solve(ob::timedPlannerTerminationCondition(kTimeLimit));
        if (!pdef->getSolutionPath())
            return nullptr;
        return std::static_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
    }

    /** The path's states as text, every coordinate to 17 significant digits (exact for doubles). */
    std::string describe(const ScenarioSetup &setup, const ompl::geometric::PathGeometric &path)
    {
        std::ostringstream out;
        out.precision(17);
        std::vector<double> reals;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            setup.spaceInformation()->getStateSpace()->copyToReals(reals, path.getState(i));
            for (const double r : reals)
                out << r << ' ';
            out << '\n';
        }
        return out.str();
    }

    /**
     * Runs `run` twice from the same state of OMPL's seed generator: in a child process forked here and in
     * this one. A planner's generator is seeded from OMPL's global seed when the planner is constructed, so
     * two planners of one process get different seeds; a fork repeats the construction from the same seed,
     * as a second run of the program with the same --seed would. @return the child's and this run's text.
     */
    std::pair<std::string, std::string> runTwice(const std::function<std::string()> &run)
    {
        const auto dir = boost::filesystem::temp_directory_path() / "twinmcs-competitor-tests";
        boost::filesystem::create_directories(dir);
        const std::string file = (dir / ("child-" + std::to_string(getpid()) + ".txt")).string();
        const pid_t child = fork();
        if (child == 0)
        {
            int code = 1;
            try
            {
                std::ofstream(file) << run();
                code = 0;
            }
            catch (...)
            {
            }
            _exit(code);
        }
        BOOST_TEST_REQUIRE(child > 0);
        const std::string here = run();
        int status = 0;
        BOOST_TEST_REQUIRE(waitpid(child, &status, 0) == child);
        BOOST_TEST_REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
        std::ifstream in(file);
        const std::string there((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        boost::filesystem::remove(file);
        return {there, here};
    }
}  // namespace

BOOST_AUTO_TEST_CASE(paper_scenarios_give_validated_exact_plans)
{
    for (const std::string count : {"8", "15"})
    {
        const std::string scenario = "scenarios/paper-static-" + count + ".yaml";
        const ScenarioSetup setup(loadScenario(scenario));
        const PlanValidator validator(setup.scenario());
        for (const auto &[name, make] : planners())
        {
            const std::string what = name + " on " + scenario;
            const auto planner = make(setup.spaceInformation());
            BOOST_TEST(planner->getName() == name);
            ob::PlannerStatus status;
            const auto path = solve(setup, *planner, status);
            BOOST_TEST((status == ob::PlannerStatus::EXACT_SOLUTION), what << ": " << status.asString());
            BOOST_TEST_REQUIRE(path != nullptr, what);
            BOOST_TEST(path->check(), what);
            const Plan plan = setup.makePlan(*path, name, 29, 0.0);
            BOOST_TEST((plan.status == PlanStatus::Exact), what);
            BOOST_TEST(plan.pairs.size() == 2u, what);
            for (const Violation &v : validator.validate(plan))
                BOOST_TEST(false, what << ": " << v.what);
            BOOST_TEST_MESSAGE(what << ": " << planner->getStepCount() << " steps, " << planner->getEvaluationCount()
                                    << " fitness evaluations");
        }
    }
}

BOOST_AUTO_TEST_CASE(same_seed_same_path)
{
    const ScenarioSetup setup(loadScenario("scenarios/paper-static-8.yaml"));
    for (const auto &[name, make] : planners())
    {
        const auto run = [&, make = make] {
            const auto planner = make(setup.spaceInformation());
            ob::PlannerStatus status;
            const auto path = solve(setup, *planner, status);
            // A second solve after clear() plans again from the start (its generator has moved on).
            planner->clear();
            const auto again = solve(setup, *planner, status);
            return path && again ? describe(setup, *path) + "--\n" + describe(setup, *again) : std::string();
        };
        const auto [there, here] = runTwice(run);
        BOOST_TEST(!here.empty(), name);
        BOOST_TEST(here == there, name << ": the two runs differ");
        // The comparison can fail: a planner constructed later in this process (another seed) differs.
        BOOST_TEST(run() != here, name);
    }
}

BOOST_AUTO_TEST_CASE(out_of_range_parameters_throw_naming_parameter_and_value)
{
    const ScenarioSetup setup(loadScenario("scenarios/open.yaml"));
    ImperialistFireflyPlanner icfa(setup.spaceInformation());
    const auto refused = [](StepwisePlanner &planner, const std::string &param, const std::string &value) {
        BOOST_CHECK_EXCEPTION(planner.params().setParam(param, value), ompl::Exception,
                              [&](const ompl::Exception &e) { return mentions(e, param, value); });
    };
    refused(icfa, "population", "1");
    refused(icfa, "imperialists", "0");
    refused(icfa, "max_iterations", "0");
    refused(icfa, "beta0", "1.5");
    refused(icfa, "beta_min", "-0.5");
    refused(icfa, "gamma", "-1");
    refused(icfa, "randomization", "-2");
    refused(icfa, "random_walk", "sideways");
    refused(icfa, "revolution_probability", "1.25");
    refused(icfa, "revolution_scale", "0");
    refused(icfa, "revolution_fraction", "2");
    refused(icfa, "colony_cost_weight", "3");
    refused(icfa, "power_exponent", "0");
    BOOST_TEST(icfa.params().setParam("random_walk", "fixed"));
    std::string walk;
    BOOST_TEST(icfa.params().getParam("random_walk", walk));
    BOOST_TEST(walk == "fixed");
    BOOST_TEST((icfa.optimizer().getRandomWalk() == ImperialistFireflySearch::RandomWalk::Fixed));
    BOOST_TEST(icfa.params().setParam("population", "30"));
    BOOST_TEST(icfa.optimizer().getCountryCount() == 30u);
    BOOST_TEST(icfa.params().setParam("beta_min", "0.3"));
    BOOST_TEST(icfa.optimizer().getBetaMin() == 0.3);
    BOOST_TEST(icfa.params().setParam("imperialists", "5"));
    BOOST_TEST(icfa.optimizer().getImperialistCount() == 5u);

    ArtificialBeeColonyPlanner abco(setup.spaceInformation());
    refused(abco, "food_sources", "1");
    refused(abco, "trial_limit", "0");
    refused(abco, "max_iterations", "0");
    BOOST_TEST(abco.params().setParam("trial_limit", "20"));
    BOOST_TEST(abco.optimizer().getTrialLimit() == 20u);
    BOOST_TEST(abco.params().setParam("food_sources", "40"));
    BOOST_TEST(abco.optimizer().getFoodSourceCount() == 40u);
}

BOOST_AUTO_TEST_CASE(an_evaluation_budget_per_step_is_spent)
{
    const ScenarioSetup setup(loadScenario("scenarios/paper-static-8.yaml"));
    for (const auto &[name, make] : planners())
    {
        const auto planner = make(setup.spaceInformation());
        BOOST_TEST_REQUIRE(planner->params().setParam("evaluations_per_step", "500"));
        ob::PlannerStatus status;
        solve(setup, *planner, status);
        BOOST_TEST((status == ob::PlannerStatus::EXACT_SOLUTION), name << ": " << status.asString());
        const auto &progress = planner->getPlannerProgressProperties();
        BOOST_TEST_REQUIRE(progress.count("fitness evaluations per step REAL") == 1u);
        const double perStep = std::stod(progress.at("fitness evaluations per step REAL")());
        BOOST_TEST_MESSAGE(name << ": " << perStep << " fitness evaluations per step");
        // Every step's search spends 500, a search repeated after a refused motion another 500, and the last
        // step, straight to the goal, none.
        const double steps = static_cast<double>(planner->getStepCount());
        const double evaluations = static_cast<double>(planner->getEvaluationCount());
        BOOST_TEST(perStep == evaluations / steps, boost::test_tools::tolerance(1e-6));
        BOOST_TEST(evaluations >= 500.0 * (steps - 1.0), name);
        BOOST_TEST(perStep <= 1000.0, name);
    }
}
