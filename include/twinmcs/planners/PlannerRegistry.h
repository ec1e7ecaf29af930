// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <string>
#include <vector>

namespace twinmcs
{
    /** One planner the tools can run by name. */
    struct PlannerInfo
    {
        /** Command-line name, e.g. "rrtconnect". */
        std::string name;
        /** One line for `twinmcs planners`. */
        std::string description;
        /** True for asymptotically optimal (anytime) planners: they use all the time they are given. */
        bool optimizing{false};
        /**
         * True if planScenario may shorten the planner's path (non-optimising planners only). False for the
         * step-wise planners: simplification would destroy the step structure the paper measures.
         */
        bool simplify{true};
        /** Makes a fresh planner for a space. */
        std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)> make;
        /**
         * True if the planner works on the space-time space of a scenario with moving obstacles
         * (SpaceTimePairStateSpace: directed, time-monotonic motions, a goal region over time); planScenario
         * refuses the others there. docs/dynamic.md says which OMPL planners qualify and why.
         */
        bool dynamic{false};
    };

    /** The planners known by name: OMPL's geometric planners, and ours as they are added. */
    class PlannerRegistry
    {
    public:
        /** An empty registry. */
        PlannerRegistry() = default;

        /** The registry of every built-in planner (OMPL's, and twinmcs's own). */
        static const PlannerRegistry &builtIn();

        /**
         * @throws ompl::Exception if the name is empty or already taken (names compare as find() does), or make
         * is empty.
         */
        void add(PlannerInfo info);

        /**
         * The planner registered under `name`, compared without surrounding blanks and in either case ("RRTConnect",
         * " rrtconnect" find "rrtconnect"); its PlannerInfo::name is the registered spelling.
         * @throws ompl::Exception naming the unknown planner and the known ones.
         */
        const PlannerInfo &find(const std::string &name) const;

        /** True if a planner is registered under `name`, compared as find() does. */
        bool contains(const std::string &name) const;

        /** All registered planners, in registration order. */
        const std::vector<PlannerInfo> &planners() const { return planners_; }

    private:
        std::vector<PlannerInfo> planners_;
    };
}  // namespace twinmcs
