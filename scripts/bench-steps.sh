#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The curve of a step's search cost against the path's quality: twin-mcs (defaults otherwise) on the static paper
# scenarios and the generated worlds, seeds 1..SEEDS, TIME_LIMIT_S each, one bench run per setting of step_patience
# (0 is the optimiser's own budget of 50 iterations), of evaluations_per_step, and without the smoothness term or
# the anytime improvement. Per setting: the successes, the median fitness evaluations per run, the medians of the
# times to the first exact and to the final plan, and of the path length per pair over the best known (the
# shortest of that pair in these runs and in REFERENCE_CSV..., e.g. docs/results/anytime/*/runs.csv) and of the
# turns per pair. Needs python3. Run tables go to docs/results/steps/, the table to docs/results/steps/summary.md.
#   bash scripts/bench-steps.sh [SEEDS=4] [TIME_LIMIT_S=5] [JOBS=nproc] [REFERENCE_CSV...]   (after scripts/build.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seeds="${1:-4}"
limit="${2:-5}"
jobs="${3:-$(nproc)}"
shift $(( $# < 3 ? $# : 3 ))
cli="${TWINMCS_CLI:-$root/build/src/cli/twinmcs}"
cd "$root"
work="$root/build/bench-steps"
out="docs/results/steps"
rm -rf "$work"
mkdir -p "$work" "$out"
settings=(
  "c0 step_patience=0" "c400 step_patience=400" "c200 step_patience=200" "c100" "c50 step_patience=50"
  "c25 step_patience=25" "b1000 evaluations_per_step=1000" "b100 evaluations_per_step=100"
  "c100s0 smooth_weight=0" "c100a0 anytime=0" "c100a0s0 anytime=0 smooth_weight=0"
)
names=()
for setting in "${settings[@]}"; do
  read -r name params <<< "$setting"
  args=()
  for p in $params; do args+=(--param "$p"); done
  "$cli" bench --scenarios scenarios/paper-static-*.yaml scenarios/worlds/*.yaml --planners twin-mcs --seeds "$seeds" \
    --time-limit "$limit" --jobs "$jobs" "${args[@]}" --out "$work/$name"
  rm -rf "${out:?}/$name"
  mkdir -p "$out/$name"
  cp "$work/$name/runs.csv" "$out/$name/"
  names+=("$name")
done
python3 - "$out" "${names[@]}" -- "$@" > "$out/summary.md" <<'PY'
import csv, statistics, sys
args = sys.argv[2:]
cut = args.index("--")
names, references = args[:cut], args[cut + 1:]
rows = lambda path: list(csv.DictReader(open(path)))
ok = lambda r: r["status"] == "exact" and r["validated"] == "yes"
runs = {n: rows(f"{sys.argv[1]}/{n}/runs.csv") for n in names}
best = {}
for table in list(runs.values()) + [rows(p) for p in references]:
    for r in table:
        if ok(r):
            for k in (1, 2):
                v = r.get(f"pair{k}_path_length")
                if v:
                    best[(r["scenario"], k)] = min(best.get((r["scenario"], k), float("inf")), float(v))
print("| setting | success | evaluations per run | first exact plan (s) | final plan (s) | path / best | turns per pair |")
print("|---|---|---|---|---|---|---|")
for n in names:
    good = [r for r in runs[n] if ok(r)]
    ratio, turns = [], []
    for r in good:
        for k in (1, 2):
            v = r.get(f"pair{k}_path_length")
            if v:
                ratio.append(float(v) / best[(r["scenario"], k)])
                turns.append(float(r[f"pair{k}_turns"]))
    med = lambda xs, f="{:.3f}": f.format(statistics.median(xs)) if xs else "-"
    ev = [float(r["fitness_evaluations"]) for r in good if r["fitness_evaluations"]]
    first = [float(r["first_exact_time"]) for r in good if r["first_exact_time"]]
    final = [float(r["final_time"]) for r in good if r["final_time"]]
    print(f"| {n} | {len(good)}/{len(runs[n])} | {med(ev, '{:.0f}')} | {med(first)} | {med(final)} | "
          f"{med(ratio, '{:.4f}')} (mean {statistics.mean(ratio):.4f}) | {med(turns, '{:g}')} (mean {statistics.mean(turns):.1f}) |")
PY
echo "bench-steps: table in $out/summary.md"
