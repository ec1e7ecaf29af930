#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The README's second command (and CI's): installs what is needed, builds, and runs the whole test suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j"$(nproc)"
