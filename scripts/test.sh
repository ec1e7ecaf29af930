#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The README's second command (and CI's): installs what is needed, builds everything and the API reference
# (which any Doxygen warning fails), and runs the whole test suite; then the mutation checks (build-mutation: each
# mutant must make its named test fail), the threaded tests built with ThreadSanitizer (build-tsan), the suite
# again built with AddressSanitizer and UndefinedBehaviorSanitizer (build-asan), and a short fuzzing pass
# (build-fuzz; TWINMCS_FUZZ_RUNS executions per target, default 20000).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
cmake --build "$root/build" --target docs
cd "$root/build"
# The Twin-MCS share of the guided-worlds sweep ("sanitizer") is for the sanitizer suite: the sweep itself runs here.
ctest --output-on-failure -j"$(nproc)" -LE sanitizer
bash "$root/scripts/mutation.sh"
bash "$root/scripts/test-tsan.sh"
bash "$root/scripts/test-asan.sh"
bash "$root/scripts/fuzz.sh" "${TWINMCS_FUZZ_RUNS:-20000}"
