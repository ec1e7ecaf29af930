#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the library and the tests that run threads with ThreadSanitizer (clang++, -O1 with line tables) in
# build-tsan (TSAN_BUILD_DIR overrides), and runs those tests there: any data race reported fails its test.
# Only what these tests link is compiled (no command-line tool, examples, benchmarks or Python package).
# The tests: concurrent queries of the checkers and the collision world (thread_safety), per-thread seeding and
# plans in parallel threads (plan_seeding), the guide built by helper threads (stepwise_guidance). The collision
# world's own test replaces operator new (it counts allocations), which ThreadSanitizer's runtime defines too.
# TWINMCS_BUILD_JOBS and TWINMCS_TEST_JOBS set the parallelism (default: the number of cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TSAN_BUILD_DIR:-$root/build-tsan}"
sanitizers="-fsanitize=thread -fno-omit-frame-pointer"
tests=(test_validity_thread_safety test_planners_plan_seeding test_planners_stepwise_guidance)

start=$SECONDS
bash "$root/scripts/configure-sanitized.sh" "$build" "$sanitizers"
cmake --build "$build" -j"${TWINMCS_BUILD_JOBS:-$(nproc)}" --target "${tests[@]}"
built=$SECONDS

# Repeated random trials run a quarter of their number, as in the AddressSanitizer suite (tests/TestScale.h).
export TWINMCS_TEST_SCALE=0.25
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/cmake/tsan.supp"
cd "$build"
regex="^($(IFS='|'; echo "${tests[*]}"))\$"
ctest --output-on-failure -j"${TWINMCS_TEST_JOBS:-$(nproc)}" -R "$regex"
echo "test-tsan: build $((built - start)) s, ctest $((SECONDS - built)) s"
