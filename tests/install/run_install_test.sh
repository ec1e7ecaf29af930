#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# usage: run_install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR [PYTHON_DIR PYTHON]
set -euo pipefail
build="$1"; consumer="$2"; work="$3"
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
# The installed command-line tool runs from its prefix too.
listing="$("$work/prefix/bin/twinmcs" planners)"
grep -q '^rrtconnect ' <<<"$listing"
# So does the Python package, from the prefix's site directory (PYTHON_DIR, relative to the prefix).
if [ -n "${4:-}" ]; then
  PYTHONPATH="$work/prefix/$4" "${5:-python3}" -c 'import twinmcs, sys
s = twinmcs.load_scenario(sys.argv[1])
p = twinmcs.plan(s, planner="rrtconnect", seed=1)
assert p.status == "exact" and twinmcs.validate(s, p).valid, p
print("installed python package", twinmcs.__version__, "planned", s.name)' "$work/prefix/share/twinmcs/scenarios/open.yaml"
fi
echo "install test: consumer built and ran against $work/prefix"
