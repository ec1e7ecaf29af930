#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the library, the command-line tool and the tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (clang++, -O1 with line tables; examples and benchmarks left out) in build-asan (ASAN_BUILD_DIR overrides), and
# runs the ctest suite there: any sanitizer report (memory error, leak, undefined behaviour) fails its test.
# TWINMCS_BUILD_JOBS and TWINMCS_TEST_JOBS set the parallelism (default: the number of cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ASAN_BUILD_DIR:-$root/build-asan}"
sanitizers="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"

start=$SECONDS
bash "$root/scripts/configure-sanitized.sh" "$build" "$sanitizers"
cmake --build "$build" -j"${TWINMCS_BUILD_JOBS:-$(nproc)}"
built=$SECONDS

export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_string_checks=1"
# Tests that repeat random trials run fewer of them here (tests/TestScale.h: the thread-safety test a quarter, the
# cross-check half, its floor).
export TWINMCS_TEST_SCALE=0.25
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Leaks inside system libraries (cairo's and fontconfig's caches); see the file.
export LSAN_OPTIONS="suppressions=$root/cmake/lsan.supp:print_suppressions=0"
# The install test builds a small consumer against the installed (sanitized) library: it has to be linked
# with the same compiler and sanitizer runtimes.
export CXX=clang++ CXXFLAGS="$sanitizers" LDFLAGS="$sanitizers"
# Every test runs. `twinmcs bench` children cannot start under its address-space limit (ASan reserves
# terabytes of virtual memory for its shadow), so a sanitized bench gives them ASan's hard_rss_limit_mb instead.
cd "$build"
# The tests labelled "long" are left out: the sweep of every step-wise planner over the generated worlds (its
# Twin-MCS share, labelled "sanitizer", runs here instead) and the CLI sweep of every planner over the paper
# scenarios, whose iteration budgets take too long under the sanitizers. So is the golden comparison
# of the paper's reading ("golden"): its figures are the release build's, and the same code runs here in the
# static-plans test.
ctest --output-on-failure -j"${TWINMCS_TEST_JOBS:-$(nproc)}" -LE "long|golden"
echo "test-asan: build ${TWINMCS_BUILD_JOBS:-$(nproc)} jobs $((built - start)) s, ctest $((SECONDS - built)) s"
