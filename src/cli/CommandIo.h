// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>

#include <string>
#include <utility>
#include <vector>

namespace twinmcs
{
    /** The word that names standard input (as an input file) or standard output (as --out). */
    constexpr const char *kStandardStream = "-";
    /** How messages name standard input. */
    constexpr const char *kStdinName = "<stdin>";
    /** How messages name standard output. */
    constexpr const char *kStdoutName = "<stdout>";

    /** How messages name the input `path`: "<stdin>" for "-", else `path` as given. */
    std::string inputName(const std::string &path);

    /**
     * Refuses a command line that reads standard input twice: `inputs` pairs each input's name on the command
     * line (SCENARIO, --plan) with its path.
     * @throws boost::program_options::error "standard input can be read only once: A and B are both '-'".
     */
    void checkOneStandardInput(const std::vector<std::pair<std::string, std::string>> &inputs);

    /**
     * Checks, before any work, that a file can be written at `path` (given as --`option`): its directory
     * exists, is a directory and can be written in, and `path` itself is not a directory. The file is then
     * written atomically (writeFileAtomically), so the check does not create anything.
     * @throws boost::program_options::error naming the option, the path and what is wrong.
     */
    void checkOutputPath(const std::string &option, const std::string &path);

    /**
     * The scenario at `path`, or on standard input for "-" (named "<stdin>" in messages).
     * @throws ScenarioError as loadScenario() and readScenario().
     */
    Scenario readScenarioInput(const std::string &path);

    /**
     * The plan at `path` (a file, a FIFO or /dev/fd/N), or on standard input for "-" (named "<stdin>").
     * @throws PlanError as readPlanFile() and readPlan().
     */
    Plan readPlanInput(const std::string &path);

    /**
     * Writes `bytes` to standard output and flushes it.
     * @return false if standard output reports an error (a closed pipe, a full disk).
     */
    bool writeStandardOutput(const std::string &bytes);
}  // namespace twinmcs
