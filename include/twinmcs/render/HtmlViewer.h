// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <twinmcs/model/Plan.h>
#include <twinmcs/model/Scenario.h>

#include <string>

namespace twinmcs
{
    /**
     * One self-contained HTML page (no network access: its script, style and data are inline) that plays
     * `plan` in `scenario`: the world, its obstacles where they are at the time shown (moving ones with their
     * tracks), each pair's path, start, goal and its robots and stick at that time (the interpolation of
     * FORMATS.md section 2), a time slider, play/pause and a speed choice, and a table of each pair's metrics
     * (the plan's `metrics`) with the plan's planner, seed, status and planning time.
     *
     * The page also takes its state from its address (for scripts and tests): `?t=T` shows time T, `&play=1`
     * starts playing, `&speed=X` sets the speed, `&stop=S` pauses playback at time S. After every frame it
     * drew, the element `#state` holds JSON {"t": time, "frames": frames drawn, "playing": bool, "pairs":
     * [{"name", "i": [x, y], "j": [x, y]}], "obstacles": [[dx, dy], ...]}: the robot centres and obstacle
     * displacements it drew, px.
     *
     * @throws ModelError as PairTrajectory if a pair's waypoints are empty, not finite or unordered.
     */
    std::string writeHtmlViewer(const Scenario &scenario, const Plan &plan);
}  // namespace twinmcs
