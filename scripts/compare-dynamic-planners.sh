#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# ST-RRT* (--iterations 10000) against RRT-Connect and Twin-MCS on the dynamic paper scenarios, seeds 1..20,
# 5 s limit per plan; every plan is checked with `twinmcs validate`. Prints CSV (scenario, planner, seed,
# status, planning time s, arrival time s, summed path length px, valid) on standard output; docs/dynamic.md
# has the summary. Run from the repository root after a Release build: scripts/compare-dynamic-planners.sh [SEEDS]
set -euo pipefail
B=build/src/cli/twinmcs
SEEDS=${1:-20}
PLAN=$(mktemp --suffix=.json)
trap 'rm -f "$PLAN"' EXIT
echo "scenario,planner,seed,status,time_s,arrival_s,path_length,valid"
for sc in paper-dynamic-8 paper-dynamic-10 paper-dynamic-12 paper-dynamic-15; do
  for seed in $(seq 1 "$SEEDS"); do
    for p in strrtstar rrtconnect twin-mcs; do
      extra=()
      [ "$p" = strrtstar ] && extra=(--iterations 10000)
      "$B" plan "scenarios/$sc.yaml" --planner "$p" --seed "$seed" --time-limit 5 "${extra[@]}" --out "$PLAN" \
        > /dev/null 2>&1 || true
      verdict=$("$B" validate "scenarios/$sc.yaml" "$PLAN" 2>&1 | tail -1 || true)
      /usr/bin/python3 - "$PLAN" "$sc" "$p" "$seed" "$verdict" <<'PY'
import json, sys
plan, sc, p, seed, verdict = sys.argv[1:]
d = json.load(open(plan))
exact = d["status"] == "exact"
arrival = max([q["waypoints"][-1][0] for q in d["pairs"]] or [float("nan")]) if exact else float("nan")
length = sum(m.get("path_length", 0.0) for m in d["metrics"].values()) if exact else float("nan")
valid = verdict.endswith(": valid")
print("%s,%s,%s,%s,%.3f,%.2f,%.1f,%s" % (sc, p, seed, d["status"], d["planning_time"], arrival, length,
                                         "valid" if valid else "no"))
PY
    done
  done
done
