// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace twinmcs
{
    /**
     * The step settings of a StepwisePlanner that its encodings read (the planner's setters validate them).
     * Each field is the planner parameter of the same name.
     */
    struct StepSettings
    {
        /** s_max, px (state-space distance on a generic space); > 0. */
        double stepSize{20.0};
        /** project_separation: a proposed separation is projected onto the tolerance (false: refused). */
        bool projectSeparation{true};
        /** full_step: the robot that moves most moves exactly s_max (false: at most). */
        bool fullStep{true};
        /** habitat = goal (or guide where a pair has none): the step straight toward the goal. */
        bool goalHabitat{true};
        /** habitat = guide: the pose one step along the pair's guide. */
        bool guideHabitat{true};
        /** goal_term = guide: the goal term is the cost-to-go through the carrot. */
        bool guidedGoal{true};
        /** recovery = guide (a pair within a step of its goal goes there only along a valid motion). */
        bool recover{true};
    };
}  // namespace twinmcs
