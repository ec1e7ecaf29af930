// SPDX-License-Identifier: BSD-3-Clause
#include "FuzzHarness.h"

#include <twinmcs/collision/ConvexDecomposition.h>
#include <twinmcs/io/PlanJson.h>
#include <twinmcs/io/ScenarioLoader.h>
#include <twinmcs/model/ModelError.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <optional>
#include <vector>

namespace twinmcs
{
    namespace
    {
        constexpr const char *kScenarioSource = "fuzz.yaml";
        constexpr const char *kPlanSource = "fuzz.json";

        // The validators' work budget, interval splits: a plan that grazes something for long is stopped (and
        // reported) after this many, so that one input takes at most about 0.1 s, or 1 s with sanitizers. The
        // plans of the seed corpus need a few thousand.
        constexpr std::size_t kFuzzWorkBudget = 20000;

        // A refusal must name the source and give a reason: "<source>: [<key path>: ]<reason>".
        FuzzOutcome refusal(const InputError &e, const std::string &source)
        {
            const std::string message = e.what();
            if (e.file() != source || e.reason().empty() || message.rfind(source + ": ", 0) != 0 ||
                message.find(e.reason()) == std::string::npos)
                throw FuzzContractViolation("refusal without a proper message: file '" + e.file() + "', key path '" +
                                            e.keyPath() + "', reason '" + e.reason() + "', what() '" + message +
                                            "'");
            return {false, message};
        }

        bool sameBits(double a, double b)
        {
            return std::memcmp(&a, &b, sizeof a) == 0;
        }

        // The first difference between two plans (bit-exact on numbers), or an empty string.
        std::string difference(const Plan &a, const Plan &b)
        {
            if (a.format != b.format || a.version != b.version || a.scenario != b.scenario || a.planner != b.planner ||
                a.seed != b.seed || a.status != b.status || a.message != b.message)
                return "a header field";
            if (!sameBits(a.planningTime, b.planningTime))
                return "planning_time";
            if (a.pairs.size() != b.pairs.size())
                return "the number of pairs";
            for (std::size_t p = 0; p < a.pairs.size(); ++p)
            {
                if (a.pairs[p].name != b.pairs[p].name || a.pairs[p].waypoints.size() != b.pairs[p].waypoints.size())
                    return "pairs[" + std::to_string(p) + "]";
                for (std::size_t k = 0; k < a.pairs[p].waypoints.size(); ++k)
                    for (std::size_t c = 0; c < 5; ++c)
                        if (!sameBits(a.pairs[p].waypoints[k][c], b.pairs[p].waypoints[k][c]))
                            return "pairs[" + std::to_string(p) + "].waypoints[" + std::to_string(k) + "]";
            }
            if (a.metrics.size() != b.metrics.size())
                return "the number of metrics entries";
            for (auto i = a.metrics.begin(), j = b.metrics.begin(); i != a.metrics.end(); ++i, ++j)
            {
                if (i->first != j->first || i->second.size() != j->second.size())
                    return "metrics." + i->first;
                for (auto u = i->second.begin(), v = j->second.begin(); u != i->second.end(); ++u, ++v)
                    if (u->first != v->first || !sameBits(u->second, v->second))
                        return "metrics." + i->first + "." + u->first;
            }
            return "";
        }
    }  // namespace

    FuzzOutcome fuzzScenarioInput(const std::string &bytes)
    {
        std::optional<Scenario> scenario;
        try
        {
            scenario.emplace(parseScenario(bytes, kScenarioSource));
        }
        catch (const ScenarioError &e)
        {
            return refusal(e, kScenarioSource);
        }
        for (std::size_t k = 0; k < scenario->obstacles().size(); ++k)
        {
            const Obstacle &obstacle = scenario->obstacles()[k];
            if (obstacle.shape() != Obstacle::Shape::Polygon)
                continue;
            try
            {
                decomposeSimplePolygon(obstacle.outline());
            }
            catch (const ModelError &e)
            {
                throw FuzzContractViolation("obstacles[" + std::to_string(k) +
                                            "] was accepted but cannot be decomposed: " + e.what());
            }
        }
        return {true, ""};
    }

    PlanFuzzContext::PlanFuzzContext(const std::string &root)
      : staticValidator_(std::make_unique<const PlanValidator>(loadScenario(root + "/scenarios/paper-static-8.yaml"),
                                                               kFuzzWorkBudget))
      , dynamicValidator_(std::make_unique<const PlanValidator>(
            loadScenario(root + "/scenarios/paper-dynamic-8.yaml"), kFuzzWorkBudget))
    {
    }

    PlanFuzzContext::~PlanFuzzContext() = default;

    const PlanValidator &PlanFuzzContext::validatorFor(const std::string &scenarioName) const
    {
        return scenarioName == dynamicValidator_->scenario().name() ? *dynamicValidator_ : *staticValidator_;
    }

    FuzzOutcome fuzzPlanInput(const std::string &bytes, const PlanFuzzContext &context)
    {
        Plan plan;
        try
        {
            plan = readPlanJson(bytes, kPlanSource);
        }
        catch (const PlanError &e)
        {
            return refusal(e, kPlanSource);
        }

        std::string written;
        try
        {
            written = writePlanJson(plan);
        }
        catch (const PlanError &e)
        {
            throw FuzzContractViolation(std::string("a plan that was read cannot be written: ") + e.what());
        }
        Plan again;
        try
        {
            again = readPlanJson(written, kPlanSource);
        }
        catch (const PlanError &e)
        {
            throw FuzzContractViolation(std::string("a written plan cannot be read back: ") + e.what());
        }
        if (const std::string changed = difference(plan, again); !changed.empty())
            throw FuzzContractViolation("a plan read, written and read again differs in " + changed);

        const std::vector<Violation> violations = context.validatorFor(plan.scenario).validate(plan);
        for (std::size_t k = 0; k < violations.size(); ++k)
        {
            if (violations[k].what.empty() || std::isnan(violations[k].time))
                throw FuzzContractViolation("PlanValidator reported violation " + std::to_string(k) +
                                            " without a text or with a NaN time");
            if (k > 0 && violations[k].time < violations[k - 1].time)
                throw FuzzContractViolation("PlanValidator's violations are not sorted by time");
        }
        return {true, ""};
    }
}  // namespace twinmcs
