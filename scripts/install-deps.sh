#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian 12 packages twinmcs needs to build, test and run (as root, or with sudo).
# Does nothing when they are all present already.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libompl-dev ompl-demos            # OMPL 1.5.2; ompl-demos ships ompl_benchmark_statistics
  libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev  # OMPL's CMake config links these
  libboost-program-options-dev libboost-test-dev
  libfcl-dev libccd-dev libeigen3-dev
  libyaml-cpp-dev nlohmann-json3-dev libcairo2-dev
  libbenchmark-dev
  clang libclang-rt-dev             # clang++ 14, libFuzzer, sanitizer runtimes (scripts/test-asan.sh, fuzz.sh)
  python3-dev pybind11-dev python3-numpy           # the Python package (python/)
  python3-pytest python3-matplotlib                # its tests (tests/python) and example (examples/plan_and_plot.py)
  python3-jsonschema python3-yaml                  # tests/schemas/ (test_schemas)
  doxygen                           # the API reference (the docs target)
  chromium                          # headless browser for the HTML viewer test (tests/render, test_cli_viewer)
  slurm-wlm munge                   # a single-node Slurm for test_scripts_slurm_sweep (docs/cluster.md)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
