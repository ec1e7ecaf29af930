#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Compares two bench folders (e.g. a merged sweep and the unsharded bench of the same matrix).

Usage: compare-bench.py DIR_A DIR_B

Every file the bench writes must be the same bytes in both, apart from what depends on timing or on where the
folder is: in runs.csv the planning_time, wall_time, memory_mb, first_exact_time and final_time cells (and the
folder in the log paths); in the benchmark logs the runs' time, wall time, memory, time to first exact and final
time, the start time, the time total and lscpu's MHz lines; in report.md the start time, the planning time and
first exact plan columns and the time-limit overrun section; the folder's own path anywhere. The figures and the
plans (plans/*.json without planning_time and first_exact_time/final_time metrics) are compared byte for byte
apart from those. Prints which runs match and the summed wall times of both; exits 0 if everything matches.
"""
import csv
import io
import json
import os
import re
import sys

TIMING_COLUMNS = {"planning_time", "wall_time", "memory_mb", "first_exact_time", "final_time"}
TIMING_PROPERTIES = {"time REAL", "wall time REAL", "memory REAL", "time to first exact REAL", "final time REAL"}


def read(path):
    with open(path, "rb") as f:
        return f.read().decode("utf-8")


def runs_of(folder):
    rows = list(csv.DictReader(io.StringIO(read(os.path.join(folder, "runs.csv")), newline="")))
    return {"%s__%s__seed%s" % (r["scenario"], r["planner"], r["seed"]): r for r in rows}, rows


def without_folder(text, folder):
    """`text` with the folder's path, as a whole word, replaced by DIR."""
    return re.sub(r"(?<![\w/.-])" + re.escape(folder) + r"(?![\w.-])", "DIR", text)


def masked_csv(folder):
    text = read(os.path.join(folder, "runs.csv"))
    rows = list(csv.reader(io.StringIO(text, newline="")))
    header = rows[0]
    out = []
    for row in rows:
        cells = []
        for name, cell in zip(header, row):
            if row is not rows[0] and name in TIMING_COLUMNS:
                cell = "T"
            elif row is not rows[0] and name == "log":
                cell = os.path.basename(cell)
            cells.append(cell)
        out.append(",".join(cells))
    return "\n".join(out)


def masked_log(text, folder):
    lines = without_folder(text, folder).split("\n")
    out = []
    properties = None
    runs_left = 0
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("Starting at ") or line.endswith(" seconds spent to collect the data") or "MHz" in line:
            line = re.sub(r"[0-9.:-]+", "T", line)
        m = re.match(r"^(\d+) properties for each run$", line)
        if m:
            properties = lines[i + 1:i + 1 + int(m.group(1))]
        m = re.match(r"^(\d+) runs$", line)
        if m and properties is not None:
            out.append(line)
            for k in range(int(m.group(1))):
                i += 1
                values = lines[i].split("; ")
                values = ["T" if n < len(properties) and properties[n] in TIMING_PROPERTIES else v
                          for n, v in enumerate(values)]
                out.append("; ".join(values))
            properties = None
            i += 1
            continue
        out.append(line)
        i += 1
    return "\n".join(out)


def masked_report(text, folder):
    out = []
    overruns = False
    for line in without_folder(text, folder).split("\n"):
        if line.startswith("## "):
            overruns = line.startswith("## Time-limit overruns")
        if overruns and line.startswith("|") and not line.startswith("|---") and not line.startswith("| planner"):
            line = "| (timing) |"
        elif line.startswith("Started "):
            line = re.sub(r"^Started [0-9: -]+ on", "Started T on", line)
        elif line.startswith("|") and not line.startswith("|---") and not line.startswith("| planner"):
            cells = line.split("|")
            if len(cells) > 6:
                cells[4] = " T "
                cells[5] = " T "
            line = "|".join(cells)
        out.append(line)
    return "\n".join(out)


def masked_plan(text):
    plan = json.loads(text)
    plan.pop("planning_time", None)
    for metrics in plan.get("metrics", {}).values():
        for key in ("first_exact_time", "final_time"):
            metrics.pop(key, None)
    return json.dumps(plan, sort_keys=True)


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    a, b = (p.rstrip("/") or "/" for p in sys.argv[1:])
    problems = []
    runs_a, rows_a = runs_of(a)
    runs_b, rows_b = runs_of(b)
    matched = 0
    for run, row in runs_a.items():
        other = runs_b.get(run)
        if other is None:
            problems.append("run %s is only in %s" % (run, a))
            continue
        differs = [k for k in row if k not in TIMING_COLUMNS | {"log"} and row[k] != other.get(k)]
        if differs:
            problems.append("run %s differs in %s" % (run, ", ".join(differs)))
        else:
            matched += 1
    problems += ["run %s is only in %s" % (run, b) for run in runs_b if run not in runs_a]
    if masked_csv(a) != masked_csv(b):
        problems.append("runs.csv differs (beyond timing), e.g. in the order of the runs")
    logs = ["benchmark.log"] + sorted("experiments/" + f for f in os.listdir(os.path.join(a, "experiments")))
    for name in logs:
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        if not os.path.exists(pb):
            problems.append("%s is only in %s" % (name, a))
        elif masked_log(read(pa), a) != masked_log(read(pb), b):
            problems.append("%s differs beyond timing" % name)
    if masked_report(read(os.path.join(a, "report.md")), a) != masked_report(read(os.path.join(b, "report.md")), b):
        problems.append("report.md differs beyond timing")
    figures_a = sorted(f for f in os.listdir(a) if f.endswith(".png"))
    figures_b = sorted(f for f in os.listdir(b) if f.endswith(".png"))
    if figures_a != figures_b:
        problems.append("the figures differ: %s and %s" % (figures_a, figures_b))
    for f in figures_a:
        if f in figures_b and open(os.path.join(a, f), "rb").read() != open(os.path.join(b, f), "rb").read():
            problems.append("figure %s differs" % f)
    plans_a, plans_b = (sorted(os.listdir(os.path.join(d, "plans"))) for d in (a, b))
    if plans_a != plans_b:
        problems.append("plans/ differ in their files")
    for f in plans_a:
        if f in plans_b and masked_plan(read(os.path.join(a, "plans", f))) != masked_plan(read(os.path.join(b, "plans", f))):
            problems.append("plan %s differs beyond timing" % f)
    wall = [sum(float(r["wall_time"]) for r in rows) for rows in (rows_a, rows_b)]
    print("compare-bench: %d of %d runs match (%d in %s); runs' wall time summed: %.1f s in %s, %.1f s in %s"
          % (matched, len(runs_a), len(runs_b), b, wall[0], a, wall[1], b))
    for p in problems:
        print("compare-bench: " + p)
    print("compare-bench: %s" % ("identical apart from timings" if not problems else "%d difference(s)" % len(problems)))
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main())
