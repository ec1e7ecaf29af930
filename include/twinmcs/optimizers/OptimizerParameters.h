// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/GenericParam.h>
#include <ompl/util/Exception.h>

#include <cstddef>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    /**
     * The table through which an optimiser declares its parameters in the ParamSet of the planner that owns it
     * (StepOptimizer::declareParameters): one row a parameter, naming it, its range hint (OMPL's "low:step:high"
     * or "a,b,c") and the optimiser's own validating setter and getter. So ParamSet::setParam, OMPL's Benchmark
     * and the CLI's --param reach every optimiser parameter by name, and a parameter is written once.
     *
     * A value the optimiser refuses is thrown again as ompl::Exception from the owner (the planner's name) with
     * "name = value refused: " before the optimiser's own message.
     */
    class OptimizerParameters
    {
    public:
        /** @param params the planner's parameters; @param owner the planner's name, for messages. */
        OptimizerParameters(ompl::base::ParamSet &params, std::string owner)
          : params_(params), owner_(std::move(owner))
        {
        }

        /**
         * Declares `name` of type T (unsigned int, double, bool or std::string) with `range`, set through `set`
         * (which validates and throws ompl::Exception) and read through `get`.
         */
        template <typename T>
        void add(const std::string &name, const std::string &range, std::function<void(T)> set,
                 std::function<T()> get)
        {
            params_.declareParam<T>(
                name,
                [owner = owner_, name, set = std::move(set)](T value) {
                    try
                    {
                        set(value);
                    }
                    catch (const ompl::Exception &e)
                    {
                        std::ostringstream text;
                        text << name << " = " << value << " refused: " << e.what();
                        throw ompl::Exception(owner, text.str());
                    }
                },
                std::move(get));
            params_[name].setRangeSuggestion(range);
        }

        /**
         * Declares `name` as a choice among named values of an enumeration E: `choices` pairs each name with its
         * value (the range hint lists the names); anything else is refused naming the parameter and the value.
         */
        template <typename E>
        void addChoice(const std::string &name, std::vector<std::pair<std::string, E>> choices,
                       std::function<void(E)> set, std::function<E()> get)
        {
            std::string range, alternatives;
            for (std::size_t i = 0; i < choices.size(); ++i)
            {
                range += (i > 0 ? "," : "") + choices[i].first;
                alternatives += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
            }
            params_.declareParam<std::string>(
                name,
                [owner = owner_, name, choices, alternatives, set = std::move(set)](const std::string &value) {
                    for (const auto &[text, choice] : choices)
                        if (text == value)
                            return set(choice);
                    throw ompl::Exception(owner, name + " must be " + alternatives + ", got '" + value + "'");
                },
                [choices, get = std::move(get)] {
                    const E now = get();
                    for (const auto &[text, choice] : choices)
                        if (choice == now)
                            return text;
                    return std::string("?");
                });
            params_[name].setRangeSuggestion(range);
        }

    private:
        ompl::base::ParamSet &params_;
        std::string owner_;
    };
}  // namespace twinmcs
