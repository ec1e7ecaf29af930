#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Twin-MCS next to rrtconnect, rrtstar and sda on the static paper scenarios and the generated worlds
# (scenarios/worlds/), with the defaults (guided, anytime), seeds 1..SEEDS, TIME_LIMIT_S each: per scenario and
# planner the successes, and medians of the turns per pair, the path length per pair over the best known, and the
# times to the first exact plan and to the final plan. The best known path of a pair is the shortest in any
# successful run of this bench or of a second one, RRT* with BEST_S s and seeds 1..BEST_SEEDS (BEST_S=0: the
# committed docs/results/anytime/best/runs.csv is kept and used again; RRT* does not change). Needs python3.
# Reports, run tables and the summary go to docs/results/anytime/.
#   bash scripts/bench-anytime.sh [SEEDS=20] [TIME_LIMIT_S=5] [BEST_SEEDS=3] [BEST_S=20] [JOBS=nproc]   (after scripts/build.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seeds="${1:-20}"
limit="${2:-5}"
best_seeds="${3:-3}"
best_limit="${4:-20}"
jobs="${5:-$(nproc)}"
cli="${TWINMCS_CLI:-$root/build/src/cli/twinmcs}"
cd "$root"
work="$root/build/bench-anytime"
out="docs/results/anytime"
rm -rf "$work"
mkdir -p "$work" "$out"
if [ "$best_limit" = 0 ] && [ ! -f "$out/best/runs.csv" ]; then
  echo "bench-anytime.sh: BEST_S=0 needs $out/best/runs.csv from an earlier run" >&2
  exit 2
fi
scenarios=(scenarios/paper-static-*.yaml scenarios/worlds/*.yaml)
started=$(date +%s)
"$cli" bench --scenarios "${scenarios[@]}" --planners twin-mcs,sda,rrtconnect,rrtstar --seeds "$seeds" \
  --time-limit "$limit" --jobs "$jobs" --out "$work/bench"
runs=(bench)
if [ "$best_limit" != 0 ]; then
  "$cli" bench --scenarios "${scenarios[@]}" --planners rrtstar --seeds "$best_seeds" --time-limit "$best_limit" \
    --jobs "$jobs" --out "$work/best"
  runs+=(best)
fi
for run in "${runs[@]}"; do
  rm -rf "${out:?}/$run"
  mkdir -p "$out/$run"
  cp "$work/$run/report.md" "$work/$run/runs.csv" "$out/$run/"
done
python3 - "$out/bench/runs.csv" "$out/best/runs.csv" > "$out/summary.md" <<'PY'
import csv, statistics, sys
def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))
ok = lambda r: r["status"] == "exact" and r["validated"] == "yes"
bench, best_runs = rows(sys.argv[1]), rows(sys.argv[2])
best = {}
for r in bench + best_runs:
    if ok(r):
        for k in (1, 2):
            v = r.get(f"pair{k}_path_length")
            if v:
                best[(r["scenario"], k)] = min(best.get((r["scenario"], k), float("inf")), float(v))
median = lambda xs: f"{statistics.median(xs):.3f}" if xs else "-"
print("| scenario | planner | success | turns per pair | path / best | first exact plan (s) | final plan (s) |")
print("|---|---|---|---|---|---|---|")
keys = []
for r in bench:
    if (r["scenario"], r["planner"]) not in keys:
        keys.append((r["scenario"], r["planner"]))
for scenario, planner in keys:
    runs = [r for r in bench if r["scenario"] == scenario and r["planner"] == planner]
    good = [r for r in runs if ok(r)]
    turns, ratio = [], []
    for r in good:
        for k in (1, 2):
            v = r.get(f"pair{k}_path_length")
            if v:
                turns.append(float(r[f"pair{k}_turns"]))
                ratio.append(float(v) / best[(scenario, k)])
    first = [float(r["first_exact_time"]) for r in good if r["first_exact_time"]]
    final = [float(r["final_time"]) for r in good if r["final_time"]]
    t = f"{statistics.median(turns):g}" if turns else "-"
    print(f"| {scenario} | {planner} | {len(good)}/{len(runs)} | {t} | {median(ratio)} | {median(first)} | {median(final)} |")
PY
echo "bench-anytime: $(( $(date +%s) - started )) s; summary in $out/summary.md"
