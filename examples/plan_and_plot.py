#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Plans a paper scenario with Twin-MCS and RRT-Connect in two threads, validates both plans with the independent
checker, and plots them side by side with matplotlib.

    PYTHONPATH=build/python python3 examples/plan_and_plot.py scenarios/paper-static-10.yaml --out plans.png
"""
import argparse
import sys
import threading

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

import twinmcs  # noqa: E402


def draw_world(ax, scenario):
    xmin, ymin, xmax, ymax = scenario.bounds
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    for obstacle in scenario.obstacles:
        if obstacle.shape == "circle":
            ax.add_patch(patches.Circle(obstacle.center, obstacle.radius, color="0.35"))
        else:
            ax.add_patch(patches.Polygon(obstacle.outline, closed=True, color="0.35"))


def draw_plan(ax, scenario, plan, title):
    draw_world(ax, scenario)
    for pair, colour in zip(plan.pairs, ["tab:blue", "tab:orange", "tab:green", "tab:red"]):
        w = pair.waypoints  # columns t, xi, yi, xj, yj
        ax.plot((w[:, 1] + w[:, 3]) / 2, (w[:, 2] + w[:, 4]) / 2, color=colour, label=f"{pair.name} stick centre")
        ax.plot(w[:, 1], w[:, 2], color=colour, linewidth=0.5, alpha=0.6)
        ax.plot(w[:, 3], w[:, 4], color=colour, linewidth=0.5, alpha=0.6)
        for k in (0, len(w) - 1):
            ax.plot([w[k, 1], w[k, 3]], [w[k, 2], w[k, 4]], color=colour, linewidth=3)
    length = sum(m["path_length"] for m in plan.metrics.values())
    ax.set_title(f"{title}: {plan.status}, {length:.0f} px, {plan.planning_time:.2f} s")
    ax.legend(loc="upper right", fontsize="small")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="scenarios/paper-static-10.yaml")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--time-limit", type=float, default=10.0)
    parser.add_argument("--out", default="plans.png", help="the figure to write (PNG)")
    args = parser.parse_args()
    try:
        scenario = twinmcs.load_scenario(args.scenario)
    except ValueError as e:
        print(f"plan_and_plot: {e}", file=sys.stderr)
        return 2

    planners = ["twin-mcs", "rrtconnect"]
    plans = {}

    def plan_with(name):
        plans[name] = twinmcs.plan(scenario, planner=name, seed=args.seed, time_limit=args.time_limit)

    threads = [threading.Thread(target=plan_with, args=(name,)) for name in planners]
    for t in threads:
        t.start()
    for t in threads:
        t.join()

    figure, axes = plt.subplots(1, len(planners), figsize=(6 * len(planners), 5))
    invalid = 0
    for ax, name in zip(axes, planners):
        plan = plans[name]
        check = twinmcs.validate(scenario, plan)
        print(f"{name}: {plan.status}, {plan.planning_time:.3f} s, "
              f"{'valid' if check.valid else f'{len(check.violations)} violation(s)'}")
        for v in check.violations:
            print(f"  {v.what}")
        invalid += not check.valid
        draw_plan(ax, scenario, plan, name)
    figure.tight_layout()
    figure.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")
    return 1 if invalid else 0


if __name__ == "__main__":
    sys.exit(main())
