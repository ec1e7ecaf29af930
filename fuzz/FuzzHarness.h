// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/validity/PlanValidator.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace twinmcs
{
    /**
     * An input made a reader break its contract in a way that is not an exception of its own: a refusal
     * without a proper message, an accepted scenario that the collision code cannot use, a plan that does
     * not survive a write and a read, or a malformed validator report. The fuzz targets abort on it (as on
     * any exception other than the reader's InputError kind); tests/io/test_fuzz_regressions.cpp fails on it.
     */
    class FuzzContractViolation : public std::logic_error
    {
    public:
        using std::logic_error::logic_error;
    };

    /** What a reader did with one input that kept its contract. */
    struct FuzzOutcome
    {
        /** True if the input was read; false if it was refused with the reader's InputError kind. */
        bool accepted{false};
        /** The refusal's message (what()), empty when accepted. */
        std::string message;
    };

    /**
     * Runs parseScenario() on `bytes` (named "fuzz.yaml" in messages) and checks its contract: it returns a
     * Scenario or throws ScenarioError whose message is "fuzz.yaml: [<key path>: ]<reason>" with a non-empty
     * reason. An accepted scenario must also be usable by the collision code: every polygon obstacle must
     * decompose into convex pieces (decomposeSimplePolygon()).
     * @throws FuzzContractViolation if the contract is broken; any other exception than ScenarioError that
     *         parseScenario() or the decomposition throws is passed on unchanged (also a finding).
     */
    FuzzOutcome fuzzScenarioInput(const std::string &bytes);

    /**
     * The scenarios that fuzzed plans are validated against, loaded once: scenarios/paper-static-8.yaml and
     * scenarios/paper-dynamic-8.yaml (same pairs and world; three obstacles of the second one move), read
     * relative to `root`, the repository root. Their work budget is 20,000 interval splits per plan.
     */
    class PlanFuzzContext
    {
    public:
        /** @throws ScenarioError if a scenario cannot be loaded. */
        explicit PlanFuzzContext(const std::string &root);
        ~PlanFuzzContext();
        PlanFuzzContext(const PlanFuzzContext &) = delete;
        PlanFuzzContext &operator=(const PlanFuzzContext &) = delete;

        /** The validator of paper-dynamic-8 for a plan that names that scenario, else that of paper-static-8. */
        const PlanValidator &validatorFor(const std::string &scenarioName) const;

    private:
        std::unique_ptr<const PlanValidator> staticValidator_;
        std::unique_ptr<const PlanValidator> dynamicValidator_;
    };

    /**
     * Runs readPlanJson() on `bytes` (named "fuzz.json" in messages) and checks its contract: it returns a
     * Plan or throws PlanError with a message as for scenarios. An accepted plan must be written again by
     * writePlanJson() and read back bit for bit the same, and is then validated by PlanValidator
     * (context.validatorFor(plan.scenario), with a work budget of 20,000 interval splits), which must return
     * violations with a text, sorted by time.
     * @throws FuzzContractViolation if the contract is broken; any other exception than PlanError is
     *         passed on unchanged (also a finding).
     */
    FuzzOutcome fuzzPlanInput(const std::string &bytes, const PlanFuzzContext &context);
}  // namespace twinmcs
