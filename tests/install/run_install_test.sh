#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# usage: run_install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR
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
echo "install test: consumer built and ran against $work/prefix"
