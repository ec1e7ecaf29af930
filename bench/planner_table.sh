#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# For every registered planner on every paper scenario: success (exact plans that `twinmcs validate`
# accepts) over seeds 1..N and the median planning_time of the successful runs.
#   bash bench/planner_table.sh [SEEDS=10] [TIME_LIMIT_S=10]   (from the repository root, after building;
#   TWINMCS_CLI overrides the tool's path)
set -euo pipefail
seeds="${1:-10}"
limit="${2:-10}"
cli="${TWINMCS_CLI:-build/src/cli/twinmcs}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
planners=$("$cli" planners | awk '/^[a-z]/ {print $1}')
printf '| planner | scenario | success | median planning_time (s) |\n|---|---|---|---|\n'
for planner in $planners; do
  for scenario in scenarios/paper-static-*.yaml; do
    ok=0
    : > "$work/times"
    for seed in $(seq 1 "$seeds"); do
      plan="$work/plan.json"
      if "$cli" plan "$scenario" --planner "$planner" --seed "$seed" --time-limit "$limit" --out "$plan" \
           >/dev/null 2>&1 && "$cli" validate "$scenario" "$plan" >/dev/null 2>&1; then
        ok=$((ok + 1))
        grep -o '"planning_time": *[0-9.eE+-]*' "$plan" | awk -F: '{print $2 + 0}' >> "$work/times"
      fi
    done
    median=$(sort -g "$work/times" | awk '{v[NR] = $1} END {if (NR == 0) print "-"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2}')
    printf '| %s | %s | %d/%d | %s |\n' "$planner" "$(basename "$scenario" .yaml)" "$ok" "$seeds" "$median"
  done
done
