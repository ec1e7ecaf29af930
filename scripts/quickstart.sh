#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The README's first command: installs what is needed, builds, and plans with Twin-MCS the paper's two-pair world with
# 10 obstacles, writing out/plan.json, then checks it and draws it to out/plan.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
mkdir -p "$root/out"
cli="$root/build/src/cli/twinmcs"
scenario="$root/scenarios/paper-static-10.yaml"
"$cli" plan "$scenario" --planner twin-mcs --seed 1 --time-limit 10 --out "$root/out/plan.json"
"$cli" validate "$scenario" "$root/out/plan.json"
"$cli" render "$scenario" --plan "$root/out/plan.json" --out "$root/out/plan.png"
echo "quickstart: wrote out/plan.json and out/plan.png"
