#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# configure-sanitized.sh BUILD_DIR "SANITIZER FLAGS": configures a sanitizer build of twinmcs in BUILD_DIR for
# scripts/test-asan.sh and scripts/test-tsan.sh. clang++ at -O1 -g1 compiles this code base in about 40 % of the
# time GCC takes at -O2 (measured on single files: 7.8 s against 20.6 s for an optimiser test), and -O1 is what
# the sanitizers' authors recommend; examples, benchmarks and the Python package are left out. A build directory
# configured with another compiler is started afresh (CMake cannot switch compilers in place).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$1"
sanitizers="$2"
if [ -f "$build/CMakeCache.txt" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' "$build/CMakeCache.txt"; then
  rm -rf "$build"
fi
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS="$sanitizers" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" \
  -DTWINMCS_BUILD_EXAMPLES=OFF -DTWINMCS_BUILD_BENCHMARKS=OFF -DTWINMCS_BUILD_PYTHON=OFF >/dev/null
