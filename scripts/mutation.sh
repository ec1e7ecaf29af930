#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Mutation checks of the claims the project rests on. Each mutant breaks one claim in a scratch copy of the
# source tree (build-mutation/src; MUTATION_DIR overrides build-mutation), which is built in one scratch build
# directory (build-mutation/build: only the tests named below and what they link, so that after the first
# build a mutant recompiles the file it changes and relinks), and the named test case must then fail. The
# unmutated copy is built and the named test cases run on it first: they must pass there, so that a failure
# under a mutant is the mutant's doing. Prints which test killed which mutant; exits non-zero if a mutant
# survives (or a test fails without a mutant, or a mutant no longer applies to its file).
# TWINMCS_BUILD_JOBS sets the build parallelism (default: the number of cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="${MUTATION_DIR:-$root/build-mutation}"
src="$work/src"
build="$work/build"
jobs="${TWINMCS_BUILD_JOBS:-$(nproc)}"
python=/usr/bin/python3
start=$SECONDS

# Each mutant: name | file | text to replace | replacement | test executable | its test cases (--run_test).
# A text must occur exactly once in its file. Several replacements in one file are separated by ' ;; ' in
# both columns; a '|' in a text is written '\|'.
mutants=(
  "certified motion validator accepts every motion|src/validity/CertifiedMotionValidator.cpp|const bool ok = certifiedFraction(s1, s2) >= 1.0; ;; const double u = certifiedFraction(s1, s2);|const bool ok = true; ;; const double u = 1.0;|test_validity_certified_motion_validator|random_accepted_motions_are_clear_by_an_independent_oracle"
  "plan validator reports nothing|src/validity/PlanValidator.cpp|return found.sortedByTime();|return {};|test_validity_plan_validator|*"
  "outputs written in place|src/files/AtomicFile.cpp|temp = dir + \".\" + base + \".tmp.\" + std::to_string(::getpid()) + \".\" + std::to_string(counter++); ;; O_WRONLY \| O_CREAT \| O_EXCL \| O_CLOEXEC|temp = path; ;; O_WRONLY \| O_CREAT \| O_TRUNC \| O_CLOEXEC|test_files_atomic_file|a_write_killed_before_the_rename_leaves_the_old_file"
  "loader accepts a self-crossing polygon|src/model/Obstacle.cpp|else if (segmentsTouch(a, b, c, d))|else if (false && segmentsTouch(a, b, c, d))|test_io_scenario_loader|bad_fixtures_refused"
  "step-wise planner ignores its termination condition|src/planners/StepwisePlanner.cpp|while (!exact_ && !ptc && steps_ < maxSteps_)|while (!exact_ && steps_ < maxSteps_)|test_planners_stepwise_planner|concave_trap_with_small_budget_stops_short_in_the_papers_reading"
  "step-wise framework skips the motion check of a step|src/planners/StepwiseStep.cpp|if (!found \|\| si_->checkMotion(current, next))|if (!found \|\| true)|test_planners_stepwise_planner|a_step_whose_motion_crosses_a_thin_wall_is_not_taken"
)

field() { # field LINE N: the N-th '|'-separated field (1-based) of LINE, '\|' unescaped
  "$python" - "$1" "$2" <<'EOF'
import re, sys
fields = re.split(r'(?<!\\)\|', sys.argv[1])
print(fields[int(sys.argv[2]) - 1].replace('\\|', '|'))
EOF
}

# The scratch copy: the tracked and untracked (not ignored) files of the tree, each copied only if it differs,
# so that a second run rebuilds only what changed.
mkdir -p "$src" "$build"
(cd "$root" && git ls-files -co --exclude-standard -z) | "$python" -c '
import filecmp, os, shutil, sys
root, src = sys.argv[1], sys.argv[2]
for name in sys.stdin.buffer.read().decode().split("\0"):
    if not name or not os.path.isfile(os.path.join(root, name)):
        continue
    a, b = os.path.join(root, name), os.path.join(src, name)
    if os.path.isfile(b) and filecmp.cmp(a, b, shallow=False):
        continue
    os.makedirs(os.path.dirname(b), exist_ok=True)
    shutil.copy(a, b)
' "$root" "$src"

# clang++ at -O1 compiles in about 40 % of the time GCC takes at -O2 (scripts/test-asan.sh); no examples,
# benchmarks or Python package.
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" -DTWINMCS_BUILD_EXAMPLES=OFF -DTWINMCS_BUILD_BENCHMARKS=OFF \
    -DTWINMCS_BUILD_PYTHON=OFF >/dev/null
fi
targets=()
for m in "${mutants[@]}"; do
  t="$(field "$m" 5)"
  [[ " ${targets[*]} " == *" $t "* ]] || targets+=("$t")
done
cmake --build "$build" -j"$jobs" --target "${targets[@]}" >"$work/build.log" 2>&1 || {
  tail -n 40 "$work/build.log"; echo "mutation: the unmutated copy does not build"; exit 1; }
built=$SECONDS

# Runs one test executable's cases from the scratch tree's root (where the tests find scenarios/ and tests/data/).
runTest() { # runTest EXECUTABLE CASES LOG
  local exe
  exe="$(find "$build/tests" -name "$1" -type f | head -n 1)"
  (cd "$src" && timeout 600 "$exe" --run_test="$2" >"$3" 2>&1)
}

status=0
for m in "${mutants[@]}"; do
  exe="$(field "$m" 5)"; cases="$(field "$m" 6)"
  if ! runTest "$exe" "$cases" "$work/baseline.log"; then
    tail -n 30 "$work/baseline.log"
    echo "mutation: $exe --run_test=$cases fails WITHOUT a mutant"
    status=1
  fi
done
[ $status -eq 0 ] || exit 1
baseline=$SECONDS

killed=0
for m in "${mutants[@]}"; do
  name="$(field "$m" 1)"; file="$(field "$m" 2)"; from="$(field "$m" 3)"; to="$(field "$m" 4)"
  exe="$(field "$m" 5)"; cases="$(field "$m" 6)"
  mutantStart=$SECONDS
  cp "$src/$file" "$work/original"
  if ! "$python" - "$src/$file" "$from" "$to" <<'EOF'
import sys
path, old, new = sys.argv[1], sys.argv[2].split(' ;; '), sys.argv[3].split(' ;; ')
text = open(path).read()
for a, b in zip(old, new):
    if text.count(a) != 1:
        sys.exit(f"'{a}' occurs {text.count(a)} times in {path}, not once: update the mutant")
    text = text.replace(a, b)
open(path, 'w').write(text)
EOF
  then
    echo "mutation: $name: NOT APPLIED"
    status=1
    cp "$work/original" "$src/$file"
    continue
  fi
  if ! cmake --build "$build" -j"$jobs" --target "$exe" >"$work/build.log" 2>&1; then
    tail -n 30 "$work/build.log"
    echo "mutation: $name: does not build"
    status=1
  elif runTest "$exe" "$cases" "$work/mutant.log"; then
    echo "mutation: $name: SURVIVED $exe --run_test=$cases"
    status=1
  else
    echo "mutation: $name: killed by $exe --run_test=$cases ($((SECONDS - mutantStart)) s)"
    killed=$((killed + 1))
  fi
  # Restored as a new file (a new time stamp), so that the next build recompiles it.
  cp "$work/original" "$src/$file"
done
echo "mutation: ${killed} of ${#mutants[@]} mutants killed; build $((built - start)) s, unmutated tests" \
  "$((baseline - built)) s, mutants $((SECONDS - baseline)) s"
exit $status
