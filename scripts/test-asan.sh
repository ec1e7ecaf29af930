#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the library, the command-line tool and the tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (GCC, RelWithDebInfo; examples and benchmarks left out) in build-asan (ASAN_BUILD_DIR overrides), and runs
# the ctest suite there: any sanitizer report (memory error, leak, undefined behaviour) fails its test.
# TWINMCS_BUILD_JOBS and TWINMCS_TEST_JOBS set the parallelism (default: the number of cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ASAN_BUILD_DIR:-$root/build-asan}"
sanitizers="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"

start=$SECONDS
# -g1 (line tables, enough for the sanitizers' stack traces) compiles in two thirds of the time of -g.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$sanitizers" -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" \
  -DTWINMCS_BUILD_EXAMPLES=OFF -DTWINMCS_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"${TWINMCS_BUILD_JOBS:-$(nproc)}"
built=$SECONDS

export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Leaks inside system libraries (OMPL, cairo, fontconfig); see the file.
export LSAN_OPTIONS="suppressions=$root/cmake/lsan.supp:print_suppressions=0"
# The install test builds a small consumer against the installed (sanitized) library: it has to be linked
# with the sanitizer runtimes too.
export CXXFLAGS="$sanitizers" LDFLAGS="$sanitizers"
# Every test runs. `twinmcs bench` children cannot start under its address-space limit (ASan reserves
# terabytes of virtual memory for its shadow), so a sanitized bench gives them ASan's hard_rss_limit_mb instead.
cd "$build"
ctest --output-on-failure -j"${TWINMCS_TEST_JOBS:-$(nproc)}"
echo "test-asan: build ${TWINMCS_BUILD_JOBS:-$(nproc)} jobs $((built - start)) s, ctest $((SECONDS - built)) s"
