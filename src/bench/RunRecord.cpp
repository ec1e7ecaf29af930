// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/RunRecord.h>

#include <twinmcs/model/Scenario.h>

#include <ompl/util/Exception.h>

#include <cmath>

namespace twinmcs
{
    namespace
    {
        void requireNonNegative(double value, const std::string &what)
        {
            if (!std::isfinite(value) || value < 0.0)
                throw ompl::Exception("RunRecord", what + " must be finite and >= 0, got " + std::to_string(value));
        }

        void requireFinite(double value, const std::string &what)
        {
            if (!std::isfinite(value))
                throw ompl::Exception("RunRecord", what + " must be finite, got " + std::to_string(value));
        }
    }  // namespace

    const char *toString(RunStatus status)
    {
        switch (status)
        {
            case RunStatus::Exact:
                return "exact";
            case RunStatus::Approximate:
                return "approximate";
            case RunStatus::Timeout:
                return "timeout";
            case RunStatus::InvalidStart:
                return "invalid_start";
            case RunStatus::InvalidGoal:
                return "invalid_goal";
            case RunStatus::Error:
                return "error";
            case RunStatus::Crash:
                break;
        }
        return "crash";
    }

    RunStatus runStatusOf(PlanStatus status)
    {
        switch (status)
        {
            case PlanStatus::Exact:
                return RunStatus::Exact;
            case PlanStatus::Approximate:
                return RunStatus::Approximate;
            case PlanStatus::Timeout:
                return RunStatus::Timeout;
            case PlanStatus::InvalidStart:
                return RunStatus::InvalidStart;
            case PlanStatus::InvalidGoal:
                return RunStatus::InvalidGoal;
            case PlanStatus::Error:
                break;
        }
        return RunStatus::Error;
    }

    std::string runId(const RunSpec &spec)
    {
        return spec.scenario + "__" + spec.planner + "__seed" + std::to_string(spec.seed);
    }

    RunRecord::RunRecord(RunSpec spec, RunOutcome outcome) : spec_(std::move(spec)), outcome_(std::move(outcome))
    {
        if (!isValidName(spec_.scenario))
            throw ompl::Exception("RunRecord", "scenario name '" + spec_.scenario + "' is not a valid name");
        if (spec_.planner.empty())
            throw ompl::Exception("RunRecord", "the planner name is empty");
        if (spec_.seed == 0)
            throw ompl::Exception("RunRecord", "seeds start at 1, got 0");
        if (!std::isfinite(spec_.timeLimit) || spec_.timeLimit <= 0.0)
            throw ompl::Exception("RunRecord",
                                  "the time limit must be finite and > 0, got " + std::to_string(spec_.timeLimit));
        requireNonNegative(outcome_.planningTime, "planning_time");
        requireNonNegative(outcome_.wallTime, "wall_time");
        if (outcome_.memoryMb)
            requireNonNegative(*outcome_.memoryMb, "memory");
        if (outcome_.firstExactTime)
            requireNonNegative(*outcome_.firstExactTime, "first_exact_time");
        if (outcome_.finalTime)
            requireNonNegative(*outcome_.finalTime, "final_time");
        for (const PairRunMetrics &pair : outcome_.pairs)
        {
            requireNonNegative(pair.pathLength, pair.name + " path_length");
            requireFinite(pair.deviation, pair.name + " deviation");
            requireFinite(pair.performance, pair.name + " performance");
        }
        const bool hasPlan = outcome_.status == RunStatus::Exact || outcome_.status == RunStatus::Approximate;
        if (outcome_.validated && !hasPlan)
            throw ompl::Exception("RunRecord", std::string("a ") + toString(outcome_.status) +
                                                   " run has no plan to validate");
        if ((outcome_.firstExactTime || outcome_.finalTime) && outcome_.status != RunStatus::Exact)
            throw ompl::Exception("RunRecord", std::string("a ") + toString(outcome_.status) +
                                                   " run has no exact path to time");
    }

    bool RunRecord::succeeded() const
    {
        return outcome_.status == RunStatus::Exact && outcome_.validated.value_or(true);
    }

    std::string RunRecord::id() const
    {
        return runId(spec_);
    }
}  // namespace twinmcs
