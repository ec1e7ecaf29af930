#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Configures and builds twinmcs (tests, examples and benchmarks included) in ./build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)"
