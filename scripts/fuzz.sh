#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# usage: scripts/fuzz.sh [RUNS_PER_TARGET [LIBFUZZER_OPTION...]]
#
# Builds the libFuzzer targets of fuzz/ with clang++ in their own build directory (build-fuzz; FUZZ_BUILD_DIR
# overrides), then runs fuzz_scenario_loader and fuzz_plan_reader one after the other, each in one process for
# RUNS_PER_TARGET executions (default 20000; -1: no limit, e.g. with -max_total_time=600), on a copy of the
# seed corpus in a temporary directory (FUZZ_TARGETS="fuzz_plan_reader" runs one). Further arguments go to
# libFuzzer as they are, after the defaults, so they override them: the random seed is 1 unless -seed=N is
# given (-seed=0: a new one each run), so that the short pass in scripts/test.sh is the same every time.
# Exits non-zero on any finding (crash, contract broken, sanitizer report, leak, timeout of more than 5 s on
# one input, out of memory); the input is left in fuzz-findings/<target>/ (FUZZ_FINDINGS_DIR overrides).
# Replay one from the repository root with: build-fuzz/fuzz/<target> FILE
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-20000}"
if [ $# -gt 0 ]; then shift; fi
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
findings="${FUZZ_FINDINGS_DIR:-$root/fuzz-findings}"
jobs="${TWINMCS_BUILD_JOBS:-$(nproc)}"
read -r -a targets <<<"${FUZZ_TARGETS:-fuzz_scenario_loader fuzz_plan_reader}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  # Only the components the targets link are compiled; tests, examples and benchmarks are left out.
  # RelWithDebInfo at -O1 without NDEBUG, so that assert() checks stay on.
  CXX=clang++ cmake -S "$root" -B "$build" -DTWINMCS_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DTWINMCS_BUILD_TESTS=OFF -DTWINMCS_BUILD_EXAMPLES=OFF \
    -DTWINMCS_BUILD_BENCHMARKS=OFF -DTWINMCS_BUILD_PYTHON=OFF >/dev/null
fi
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

work="$(mktemp -d "${TMPDIR:-/tmp}/twinmcs-fuzz.XXXXXX")"
trap 'rm -rf "$work"' EXIT

# Copies seed files into a fresh corpus directory, numbered so that equal names from different folders stay apart.
seed() {
  local dir="$1"; shift
  mkdir -p "$dir"
  local n=0 f
  for f in "$@"; do
    [ -f "$f" ] || continue
    cp "$f" "$dir/$n-$(basename "$f")"
    n=$((n + 1))
  done
}
seed "$work/fuzz_scenario_loader" "$root"/scenarios/*.yaml "$root"/tests/data/*.yaml "$root"/tests/data/bad/* \
  "$root"/tests/data/fuzz-regressions/fuzz_scenario_loader/*
seed "$work/fuzz_plan_reader" "$root"/fuzz/corpus/plans/* "$root"/tests/data/golden/*.json \
  "$root"/tests/data/fuzz-regressions/fuzz_plan_reader/*

declare -A maxLen=([fuzz_scenario_loader]=16384 [fuzz_plan_reader]=32768)
declare -A dict=([fuzz_scenario_loader]=scenario.dict [fuzz_plan_reader]=plan.dict)
status=0
cd "$root"  # fuzz_plan_reader reads scenarios/ from here
for target in "${targets[@]}"; do
  mkdir -p "$findings/$target"
  echo "fuzz: $target, $runs runs"
  log="$work/$target.log"
  if UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" "$build/fuzz/$target" -runs="$runs" \
      -max_len="${maxLen[$target]}" -timeout=5 -rss_limit_mb=2048 -dict="$root/fuzz/${dict[$target]}" \
      -artifact_prefix="$findings/$target/" -print_final_stats=1 -seed=1 "$@" "$work/$target" >"$log" 2>&1; then
    grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" | sed 's/^/  /' || true
  else
    tail -n 60 "$log"
    echo "fuzz: $target FOUND A PROBLEM; the input is in $findings/$target/"
    echo "      (replay it from the repository root: $build/fuzz/$target FILE)"
    status=1
  fi
done
echo "fuzz: build and $runs runs per target took $SECONDS s"
exit $status
