// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

namespace twinmcs
{
    /** Exit statuses of the command-line tool (FORMATS.md section 3). */
    enum ExitCode : int
    {
        kExitOk = 0,
        kExitFailure = 1,
        kExitUsage = 2,
        kExitApproximate = 3,
        kExitInvalidEndpoint = 4
    };

    /** `twinmcs plan SCENARIO --planner NAME ...`; args exclude the command word. */
    int runPlanCommand(const std::vector<std::string> &args);
    /** `twinmcs validate SCENARIO PLAN.json`. */
    int runValidateCommand(const std::vector<std::string> &args);
    /** `twinmcs planners`. */
    int runPlannersCommand(const std::vector<std::string> &args);
    /** `twinmcs render SCENARIO [--plan PLAN.json] --out FILE [--format png|svg] [options]`. */
    int runRenderCommand(const std::vector<std::string> &args);
    /** `twinmcs bench --scenarios FILE... --planners NAME,NAME... [options] --out DIR`. */
    int runBenchCommand(const std::vector<std::string> &args);
    /** `twinmcs import-map MAP.yaml --pair SX,SY,SH,GX,GY,GH [--pair ...] --out SCENARIO.yaml [options]`. */
    int runImportMapCommand(const std::vector<std::string> &args);
    /** `twinmcs generate KIND [--seed N] [options] --out SCENARIO.yaml`. */
    int runGenerateCommand(const std::vector<std::string> &args);
    /** `twinmcs bench-merge DIR... --out DIR [--force]`. */
    int runBenchMergeCommand(const std::vector<std::string> &args);
}  // namespace twinmcs
