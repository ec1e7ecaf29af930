// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/io/PlanError.h>
#include <twinmcs/model/Plan.h>

#include <cstddef>
#include <istream>
#include <string>

namespace twinmcs
{
    /** The largest plan text or file the readers accept, bytes (64 MiB). */
    constexpr std::size_t kMaxPlanBytes = std::size_t{64} << 20;

    /**
     * The plan as JSON text, in the layout of FORMATS.md section 2: keys in the order format, twinmcs_version
     * (Plan::version, only when non-empty), scenario, planner, seed, status, planning_time, message (only when
     * non-empty), pairs, metrics. Every number is
     * written with enough digits to read back bit-exactly; a metric that holds an integral value (steps,
     * turns) is written as an integer. The text ends with a newline.
     *
     * The writer refuses what the reader would refuse, so that it never writes a file that cannot be read.
     * @throws PlanError (file "<plan>") if format is not "twinmcs-plan/1", a number is not finite,
     *         planning_time is negative, a pair has no waypoints, a pair has no metrics entry with
     *         path_length (>= 0), steps and turns (non-negative integers), or an exact or approximate plan
     *         has no pairs.
     */
    std::string writePlanJson(const Plan &plan);

    /**
     * Writes writePlanJson(plan) to `path`: first to a new temporary file in the same directory, which is then
     * renamed over `path`, so that `path` never holds a partial plan (the temporary file is removed on
     * failure).
     * @throws PlanError as writePlanJson; ompl::Exception "<path>: <reason>" if the file cannot be written or
     *         renamed.
     */
    void writePlanFile(const Plan &plan, const std::string &path);

    /**
     * Reads a plan from JSON text. Checked: the text is at most kMaxPlanBytes and is one JSON object;
     * `format` is "twinmcs-plan/1"; `twinmcs_version`, if present, a string (Plan::version; empty when
     * absent); `scenario`, `planner` and `status` are strings, `status` one of the six
     * spellings; `seed` is a non-negative integer that fits 64 bits; `planning_time` a finite number >= 0;
     * `message`, if present, a string; `pairs` an array of objects with a string `name` and a non-empty
     * `waypoints` array whose entries are exactly 5 finite numbers; exact and approximate plans have at
     * least one pair; `metrics` is an object of objects of finite numbers, and every listed pair has an entry
     * with `path_length`, `steps` and `turns` (steps and turns non-negative integers).
     *
     * Unknown keys (at the top level, in a pair, or extra metrics) are accepted, as the format may be
     * extended with optional keys; unknown top-level and pair keys are dropped, extra metrics kept. What
     * the reader does not check is left to PlanValidator: the order of times, starts and goals, pair names
     * against a scenario (including duplicates), and the motion itself.
     *
     * @param sourceName the name used in error messages (usually the file name).
     * @throws PlanError naming sourceName, the key path and the reason.
     */
    Plan readPlanJson(const std::string &text, const std::string &sourceName);

    /**
     * Reads plan text from `in` to its end (at most kMaxPlanBytes) with readPlanJson: for standard input, a
     * pipe or any other stream.
     * @param in the input, read without seeking; @param sourceName the name messages give the input, e.g.
     *        "<stdin>".
     * @throws PlanError naming sourceName for an input error, an input larger than kMaxPlanBytes, or anything
     *         readPlanJson refuses.
     */
    Plan readPlan(std::istream &in, const std::string &sourceName);

    /**
     * Reads the plan file at `path` (at most kMaxPlanBytes) with readPlan: a regular file, or a FIFO or
     * /dev/fd/N (a shell's `<(...)`), which are read to their end without seeking.
     * @throws PlanError naming `path` if it is a directory or cannot be opened or read, is too large, or
     *         readPlanJson refuses it.
     */
    Plan readPlanFile(const std::string &path);
}  // namespace twinmcs
