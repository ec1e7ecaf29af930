#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The guided step-wise planners against the paper's reading and OMPL's planners, on the generated worlds
# (scenarios/worlds/) and the static paper scenarios, with `twinmcs bench`: one run of the guided planners and
# the baselines (twin-mcs, cs, sda, rrtconnect, rrtstar), one of twin-mcs in the paper's reading
# (reading=paper), seeds 1..SEEDS. Reports, run tables and a summary
# (success, medians of planning time, path length and turns per pair) go to docs/results/guided/.
#   bash scripts/bench-guided.sh [SEEDS=20] [TIME_LIMIT_S=5] [JOBS=nproc]   (after scripts/build.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seeds="${1:-20}"
limit="${2:-5}"
jobs="${3:-$(nproc)}"
cli="${TWINMCS_CLI:-$root/build/src/cli/twinmcs}"
cd "$root"
work="$root/build/bench-guided"
out="docs/results/guided"
rm -rf "$work"
mkdir -p "$work" "$out"
scenarios=(scenarios/worlds/*.yaml scenarios/paper-static-*.yaml)
started=$(date +%s)
"$cli" bench --scenarios "${scenarios[@]}" --planners twin-mcs,cs,sda,rrtconnect,rrtstar --seeds "$seeds" \
  --time-limit "$limit" --jobs "$jobs" --out "$work/guided"
"$cli" bench --scenarios "${scenarios[@]}" --planners twin-mcs --seeds "$seeds" --time-limit "$limit" \
  --jobs "$jobs" --param reading=paper --out "$work/paper"
for run in guided paper; do
  mkdir -p "$out/$run"
  cp "$work/$run/report.md" "$work/$run/runs.csv" "$out/$run/"
done
# summary: per scenario and planner, success (exact and validated) and the medians over the successful runs of
# the planning time, and of the path length and turns per pair (all pairs of all successful runs).
summarise() {  # summarise RUNS_CSV LABEL_SUFFIX
  awk -F, -v suffix="$2" '
    function median(list,    n, v, i, j, t) {
      n = split(list, v, " ")
      if (n == 0) return "-"
      for (i = 2; i <= n; i++) { t = v[i] + 0; for (j = i - 1; j >= 1 && v[j] + 0 > t; j--) v[j + 1] = v[j]; v[j + 1] = t }
      return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
    }
    NR == 1 { for (c = 1; c <= NF; c++) col[$c] = c; next }
    {
      key = $col["scenario"] "|" $col["planner"] suffix
      if (!(key in runs)) order[++keys] = key
      runs[key]++
      if ($col["status"] == "exact" && $col["validated"] == "yes") {
        ok[key]++
        time[key] = time[key] " " $col["planning_time"]
        for (p = 1; p <= 2; p++) if ($col["pair" p "_path_length"] != "") {
          path[key] = path[key] " " $col["pair" p "_path_length"]
          turns[key] = turns[key] " " $col["pair" p "_turns"]
        }
      }
    }
    END {
      for (k = 1; k <= keys; k++) {
        key = order[k]; split(key, part, "|")
        printf "| %s | %s | %d/%d | %s | %s | %s |\n", part[1], part[2], ok[key] + 0, runs[key], median(time[key]),
          median(path[key]), median(turns[key])
      }
    }' "$1"
}
{
  echo "# Guided planning on the generated worlds and the paper scenarios"
  echo
  echo "\`bash scripts/bench-guided.sh $seeds $limit $jobs\`: seeds 1..$seeds, time limit $limit s, $jobs runs at once;"
  echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'). Success: exact plans that"
  echo "\`twinmcs validate\`'s checker accepts. Medians over the successful runs; path length and turns per pair."
  echo "twin-mcs (paper) is twin-mcs with reading=paper, in a second bench run."
  echo
  echo "| scenario | planner | success | planning time (s) | path length (px) | turns |"
  echo "|---|---|---|---|---|---|"
  { summarise "$work/guided/runs.csv" ""; summarise "$work/paper/runs.csv" " (paper)"; } | sort -t'|' -k2,2 -s
  echo
  echo "total: $(( $(date +%s) - started )) s"
} > "$out/summary.md"
cat "$out/summary.md"
