// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/PairTrajectory.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace twinmcs
{
    /** The outcome of a plan (FORMATS.md section 2, `status`). */
    enum class PlanStatus
    {
        Exact,
        Approximate,
        InvalidStart,
        InvalidGoal,
        Timeout,
        Error
    };

    /** The file spelling of a status: "exact", "approximate", "invalid_start", ... */
    const char *toString(PlanStatus status);
    /** The status spelled `text`, or nothing if it is not one. */
    std::optional<PlanStatus> planStatusFromString(const std::string &text);

    /** One pair's part of a plan: its name and timed waypoints. */
    struct PlanPair
    {
        /** The pair's name in the scenario. */
        std::string name;
        /** [t, x_i, y_i, x_j, y_j] (s, px); the first is the pair's start. */
        std::vector<Waypoint> waypoints;
    };

    /**
     * A plan file's content (FORMATS.md section 2): a plain record, validated by the reader and by
     * PlanValidator, not by itself.
     */
    struct Plan
    {
        /** The format's name and version; the readers accept "twinmcs-plan/1" only. */
        std::string format{"twinmcs-plan/1"};
        /**
         * The version of twinmcs that made the plan, "MAJOR.MINOR.PATCH" (the optional top-level key
         * `twinmcs_version`); empty when unknown, e.g. for a file written before the key existed.
         */
        std::string version;
        /** The scenario's name. */
        std::string scenario;
        /** The planner's name. */
        std::string planner;
        /** The random seed the plan was made with. */
        std::uint64_t seed{0};
        /** How the planning ended. */
        PlanStatus status{PlanStatus::Error};
        /** The time the planning call took, s. */
        double planningTime{0.0};
        /** Why, for invalid_*, timeout and error (empty otherwise). */
        std::string message;
        /** Every pair's waypoints (may be empty for invalid_*, timeout and error). */
        std::vector<PlanPair> pairs;
        /** Per pair name: metric name -> value (path_length, steps, turns, ...). */
        std::map<std::string, std::map<std::string, double>> metrics;
    };
}  // namespace twinmcs
