// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/planners/PlannerRegistry.h>

#include <string>
#include <vector>

namespace twinmcs
{
    /** One parameter a planner declares (ompl::base::ParamSet): its name, default value and range hint. */
    struct PlannerParameter
    {
        /** The name `--param NAME=VALUE` takes. */
        std::string name;
        /** The default, as ParamSet spells it (e.g. "0.05", "1", "twin"). */
        std::string value;
        /** OMPL's range suggestion ("0.:1.:1000.", "0,1", "paper,guided"); empty if the planner gives none. */
        std::string range;
    };

    /**
     * The parameters `info`'s planner declares, in name order, with their defaults: read from a planner made
     * for a small stick-pair space (100 x 100 px, every state valid), as `twinmcs planners` lists them.
     * Defaults that a planner derives from its problem in setup() (e.g. a range of 0, "choose one") show as
     * declared.
     */
    std::vector<PlannerParameter> declaredParameters(const PlannerInfo &info);
}  // namespace twinmcs
