// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/RunClassifier.h>

#include <twinmcs/metrics/PathMetrics.h>
#include <twinmcs/model/PairPose.h>
#include <twinmcs/model/PairTrajectory.h>
#include <twinmcs/validity/PlanValidator.h>

#include "TextFormat.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <vector>

namespace twinmcs
{
    namespace
    {
        int expectedExit(PlanStatus status)
        {
            switch (status)
            {
                case PlanStatus::Exact:
                    return 0;
                case PlanStatus::Approximate:
                case PlanStatus::Timeout:
                    return 3;
                case PlanStatus::InvalidStart:
                case PlanStatus::InvalidGoal:
                    return 4;
                case PlanStatus::Error:
                    break;
            }
            return 1;
        }

        // The pairs' figures in the scenario's pair order: the plan file's metrics, computed from the waypoints
        // for any figure the file lacks.
        std::vector<PairRunMetrics> pairMetrics(const Scenario &scenario, const Plan &plan)
        {
            std::vector<PairRunMetrics> pairs;
            for (const PairSpec &spec : scenario.pairs())
            {
                const auto planned = std::find_if(plan.pairs.begin(), plan.pairs.end(),
                                                  [&](const PlanPair &p) { return p.name == spec.name(); });
                const auto metrics = plan.metrics.find(spec.name());
                if (planned == plan.pairs.end() || metrics == plan.metrics.end())
                    continue;
                std::optional<PairMetrics> computed;
                const auto value = [&](const char *key, auto fallback) {
                    const auto it = metrics->second.find(key);
                    if (it != metrics->second.end())
                        return it->second;
                    if (!computed)
                        computed = computePairMetrics(PairTrajectory(planned->waypoints),
                                                      PairPose::fromPlacement(spec.goal()).center);
                    return static_cast<double>(fallback(*computed));
                };
                PairRunMetrics m;
                m.name = spec.name();
                m.pathLength = value("path_length", [](const PairMetrics &c) { return c.pathLength; });
                m.steps = static_cast<std::size_t>(value("steps", [](const PairMetrics &c) { return c.steps; }));
                m.turns = static_cast<std::size_t>(value("turns", [](const PairMetrics &c) { return c.turns; }));
                m.deviation = value("deviation", [](const PairMetrics &c) { return c.deviation; });
                m.performance = value("performance", [](const PairMetrics &c) { return c.performance; });
                pairs.push_back(m);
            }
            return pairs;
        }

        void appendMessage(std::string &message, const std::string &more)
        {
            message += (message.empty() ? "" : "; ") + more;
        }
    }  // namespace

    RunClassifier::RunClassifier(const PlanValidator &validator) : validator_(validator)
    {
    }

    RunOutcome RunClassifier::classify(const RunSpec &spec, const ChildExit &child) const
    {
        RunOutcome out;
        out.wallTime = child.wallTime;
        out.killed = child.killed;
        out.memoryMb = child.memoryMb;
        out.logFile = child.logFile;
        out.exitCode = child.exitCode;
        out.signal = child.signal;
        out.planningTime = out.wallTime;
        out.planFile = child.planFile;
        const std::optional<Plan> &plan = child.plan;
        const std::string seeLog = child.lastLogLine.empty() ? "" : ": " + child.lastLogLine;
        if (child.killed)
        {
            out.status = RunStatus::Timeout;
            out.message = "killed after " + formatFixed(out.wallTime, 1) + " s (time limit " +
                          formatShortest(spec.timeLimit) + " s)";
        }
        else if (out.signal)
        {
            out.status = RunStatus::Crash;
            out.message = "ended by signal " + std::to_string(*out.signal) + " (" + strsignal(*out.signal) + ")" + seeLog;
        }
        else if (!plan)
        {
            const int code = out.exitCode.value_or(1);
            out.status = code == 2 ? RunStatus::Error : RunStatus::Crash;
            out.message = "exit status " + std::to_string(code) +
                          (child.planError.empty() ? ", no plan file" : ", unreadable plan file: " + child.planError) +
                          seeLog;
        }
        else if (plan->scenario != spec.scenario || plan->planner != spec.planner || plan->seed != spec.seed)
        {
            out.status = RunStatus::Crash;
            out.message = "the plan file is for scenario '" + plan->scenario + "', planner '" + plan->planner +
                          "', seed " + std::to_string(plan->seed);
        }
        else if (out.exitCode.value_or(1) != expectedExit(plan->status))
        {
            out.status = RunStatus::Crash;
            out.message = std::string("exit status ") + std::to_string(out.exitCode.value_or(1)) +
                          " does not match plan status " + toString(plan->status) + seeLog;
        }
        else
        {
            out.status = runStatusOf(plan->status);
            out.planningTime = plan->planningTime;
            out.message = plan->message;
            if (out.status == RunStatus::Exact || out.status == RunStatus::Approximate)
            {
                out.pairs = pairMetrics(validator_.scenario(), *plan);
                // The planner's evaluation count, written by planScenario into every pair's metrics. For exact
                // plans, the times of the first exact and of the final path, written the same way (the plan
                // reader only checks that metrics are finite; a negative time is not taken).
                for (const auto &[pair, figures] : plan->metrics)
                {
                    if (const auto it = figures.find("fitness_evaluations"); it != figures.end())
                        out.fitnessEvaluations = static_cast<std::uint64_t>(it->second);
                    if (out.status != RunStatus::Exact)
                        continue;
                    if (const auto it = figures.find("first_exact_time"); it != figures.end() && it->second >= 0.0)
                        out.firstExactTime = it->second;
                    if (const auto it = figures.find("final_time"); it != figures.end() && it->second >= 0.0)
                        out.finalTime = it->second;
                }
                try
                {
                    const std::vector<Violation> violations = validator_.validate(*plan);
                    out.validated = violations.empty();
                    if (!violations.empty())
                        appendMessage(out.message, "invalid plan: " + violations.front().what);
                }
                catch (const std::exception &e)
                {
                    out.validated = false;
                    appendMessage(out.message, std::string("cannot validate: ") + e.what());
                }
            }
        }
        return out;
    }
}  // namespace twinmcs
