#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Reproduces the paper's experiment and goes past it: every registered planner on the four static paper
# scenarios, and every planner that supports moving obstacles on the four dynamic ones, seeds 1..SEEDS, with
# `twinmcs bench`. The reports, run tables, OMPL benchmark logs and figures go to docs/results/static and
# docs/results/dynamic (the per-run plans and logs stay in build/reproduce/). docs/results.md is written
# from them by hand. The step-wise planners run in the paper's reading (goal_term=straight habitat=goal
# recovery=none); scripts/bench-guided.sh measures them guided.
#   bash scripts/reproduce-paper.sh [SEEDS=20] [TIME_LIMIT_S=5] [JOBS=nproc]   (after scripts/build.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seeds="${1:-20}"
limit="${2:-5}"
jobs="${3:-$(nproc)}"
cli="${TWINMCS_CLI:-$root/build/src/cli/twinmcs}"
cd "$root"
all=$("$cli" planners | awk '/^[a-z]/ {print $1}' | paste -sd, -)
dynamic=$("$cli" planners | awk '/^[a-z]/ && /\[moving obstacles\]/ {print $1}' | paste -sd, -)
work="$root/build/reproduce"
rm -rf "$work"
mkdir -p "$work" docs/results
started=$(date +%s)
# The step-wise planners in the paper's reading (reading=paper: straight-line goal term and habitat, no recovery,
# no anytime improvement, the optimisers' own budgets): the
# defaults guide them (docs/algorithms.md), which is beyond the paper.
paper=()
for planner in twin-mcs cs icfa abco sda; do
  paper+=(--param "$planner:reading=paper")
done
run() {  # run NAME PLANNERS SCENARIO...
  local name="$1" planners="$2"
  shift 2
  local t0
  t0=$(date +%s)
  "$cli" bench --scenarios "$@" --planners "$planners" --seeds "$seeds" --time-limit "$limit" --jobs "$jobs" \
    "${paper[@]}" --out "$work/$name"
  echo "$name: $(( $(date +%s) - t0 )) s" >> "$work/durations.txt"
  rm -rf "docs/results/$name"
  mkdir -p "docs/results/$name"
  cp -r "$work/$name"/report.md "$work/$name"/runs.csv "$work/$name"/benchmark.log "$work/$name"/experiments \
    "$work/$name"/*.png "docs/results/$name/"
}
run static "$all" scenarios/paper-static-8.yaml scenarios/paper-static-10.yaml scenarios/paper-static-12.yaml \
  scenarios/paper-static-15.yaml
run dynamic "$dynamic" scenarios/paper-dynamic-8.yaml scenarios/paper-dynamic-10.yaml \
  scenarios/paper-dynamic-12.yaml scenarios/paper-dynamic-15.yaml
{
  echo "seeds: $seeds, time limit: $limit s, jobs: $jobs"
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/ {print $2}') GiB"
  cat "$work/durations.txt"
  echo "total: $(( $(date +%s) - started )) s"
} > docs/results/run-info.txt
cat docs/results/run-info.txt
