// SPDX-License-Identifier: BSD-3-Clause
#define BOOST_TEST_MODULE test_run_classifier
#include <boost/test/unit_test.hpp>

#include <twinmcs/bench/RunClassifier.h>
#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/validity/PlanValidator.h>

#include <csignal>
#include <string>

using namespace twinmcs;

// The run outcome rules of the bench, decided from what a child left, without starting any process.
namespace
{
    struct Fixture
    {
        Scenario scenario = loadScenario("scenarios/open.yaml");
        PlanValidator validator{scenario};
        RunClassifier classifier{validator};

        RunSpec spec(const std::string &planner = "rrtconnect", std::uint64_t seed = 1) const
        {
            RunSpec s;
            s.scenario = "open";
            s.scenarioFile = "scenarios/open.yaml";
            s.planner = planner;
            s.seed = seed;
            s.timeLimit = 5.0;
            return s;
        }

        // A plan of `planner` and `seed` with `status`, whose pair goes from its start to `end` ([t, i, j]), with
        // the required metrics (path_length 516, steps 1, turns 0) and `more`.
        static Plan plan(const std::string &status, const std::string &end, const std::string &more,
                         const std::string &planner = "rrtconnect", int seed = 1)
        {
            const std::string text =
                R"({"format":"twinmcs-plan/1","scenario":"open","planner":")" + planner + R"(","seed":)" +
                std::to_string(seed) + R"(,"status":")" + status +
                R"(","planning_time":0.5,"message":"m","pairs":[{"name":"pair1","waypoints":[[0,40,60,60,60],)" + end +
                R"(]}],"metrics":{"pair1":{"path_length":516,"steps":1,"turns":0)" + (more.empty() ? "" : "," + more) +
                "}}}";
            return readPlanJson(text, "test plan");
        }

        static ChildExit exited(int code, std::optional<Plan> plan = std::nullopt)
        {
            ChildExit child;
            child.wallTime = 0.75;
            child.exitCode = code;
            child.memoryMb = 12.0;
            child.logFile = "logs/open__rrtconnect__seed1.log";
            child.lastLogLine = "last words";
            if (plan)
                child.planFile = "plans/open__rrtconnect__seed1.json";
            child.plan = std::move(plan);
            return child;
        }
    };

    const std::string kToGoal = "[30,480,330,500,330]";
}  // namespace

BOOST_FIXTURE_TEST_CASE(an_exact_valid_plan_is_exact_with_its_figures, Fixture)
{
    const RunOutcome out = classifier.classify(
        spec(), exited(0, plan("exact", kToGoal,
                               R"("first_exact_time":0.125,"final_time":0.25,"fitness_evaluations":42)")));
    BOOST_TEST(toString(out.status) == "exact");
    BOOST_TEST(out.validated.value_or(false));
    BOOST_TEST(out.planningTime == 0.5);
    BOOST_TEST(out.wallTime == 0.75);
    BOOST_TEST(out.message == "m");
    BOOST_TEST(out.firstExactTime.value_or(-1.0) == 0.125);
    BOOST_TEST(out.finalTime.value_or(-1.0) == 0.25);
    BOOST_TEST(out.fitnessEvaluations.value_or(0) == 42u);
    BOOST_TEST_REQUIRE(out.pairs.size() == 1u);
    BOOST_TEST(out.pairs[0].pathLength == 516.0);
    BOOST_TEST(out.pairs[0].steps == 1u);
    // Figures the plan lacks are computed from its waypoints: deviation of a straight path is about 0.
    BOOST_TEST(std::abs(out.pairs[0].deviation) < 1e-6);
    BOOST_TEST(out.planFile == "plans/open__rrtconnect__seed1.json");
    BOOST_TEST(RunRecord(spec(), out).succeeded());
}

BOOST_FIXTURE_TEST_CASE(an_exact_plan_the_validator_refuses_is_not_a_success, Fixture)
{
    // It stops one pixel from the start: not at the goal.
    const RunOutcome out = classifier.classify(spec(), exited(0, plan("exact", "[1,41,60,61,60]", "")));
    BOOST_TEST(toString(out.status) == "exact");
    BOOST_TEST_REQUIRE(out.validated.has_value());
    BOOST_TEST(!*out.validated);
    BOOST_TEST(out.message.rfind("m; invalid plan: ", 0) == 0, out.message);
    BOOST_TEST(!RunRecord(spec(), out).succeeded());
}

BOOST_FIXTURE_TEST_CASE(an_approximate_plan_has_no_exact_times, Fixture)
{
    const RunOutcome out = classifier.classify(
        spec(), exited(3, plan("approximate", kToGoal, R"("first_exact_time":0.125,"final_time":0.25)")));
    BOOST_TEST(toString(out.status) == "approximate");
    BOOST_TEST(!out.firstExactTime.has_value());
    BOOST_TEST(!out.finalTime.has_value());
    BOOST_TEST(out.validated.has_value());
}

BOOST_FIXTURE_TEST_CASE(a_killed_child_is_a_timeout_with_its_wall_time, Fixture)
{
    ChildExit child = exited(0);
    child.exitCode.reset();
    child.signal = SIGKILL;
    child.killed = true;
    child.wallTime = 40.25;
    const RunOutcome out = classifier.classify(spec(), child);
    BOOST_TEST(toString(out.status) == "timeout");
    BOOST_TEST(out.planningTime == 40.25);
    BOOST_TEST(out.message == "killed after 40.2 s (time limit 5 s)");
}

BOOST_FIXTURE_TEST_CASE(a_signal_or_a_missing_plan_is_a_crash_and_exit_2_an_error, Fixture)
{
    ChildExit child = exited(0);
    child.exitCode.reset();
    child.signal = SIGSEGV;
    RunOutcome out = classifier.classify(spec(), child);
    BOOST_TEST(toString(out.status) == "crash");
    BOOST_TEST(out.message.find("ended by signal 11") == 0, out.message);
    BOOST_TEST(out.message.find(": last words") != std::string::npos, out.message);

    out = classifier.classify(spec(), exited(1));
    BOOST_TEST(toString(out.status) == "crash");
    BOOST_TEST(out.message == "exit status 1, no plan file: last words");

    out = classifier.classify(spec(), exited(2));
    BOOST_TEST(toString(out.status) == "error");

    ChildExit unreadable = exited(0);
    unreadable.planFile = "plans/open__rrtconnect__seed1.json";
    unreadable.planError = "not JSON";
    out = classifier.classify(spec(), unreadable);
    BOOST_TEST(toString(out.status) == "crash");
    BOOST_TEST(out.message == "exit status 0, unreadable plan file: not JSON: last words");
}

BOOST_FIXTURE_TEST_CASE(a_plan_of_another_run_or_a_wrong_exit_status_is_a_crash, Fixture)
{
    RunOutcome out = classifier.classify(spec(), exited(3, plan("timeout", kToGoal, "", "rrtconnect", 99)));
    BOOST_TEST(toString(out.status) == "crash");
    BOOST_TEST(out.message == "the plan file is for scenario 'open', planner 'rrtconnect', seed 99");
    out = classifier.classify(spec("rrt"), exited(3, plan("timeout", kToGoal, "")));
    BOOST_TEST(toString(out.status) == "crash");

    out = classifier.classify(spec(), exited(0, plan("timeout", kToGoal, "")));
    BOOST_TEST(toString(out.status) == "crash");
    BOOST_TEST(out.message == "exit status 0 does not match plan status timeout: last words");
    out = classifier.classify(spec(), exited(3, plan("timeout", kToGoal, "")));
    BOOST_TEST(toString(out.status) == "timeout");
    BOOST_TEST(!out.validated.has_value());
}
