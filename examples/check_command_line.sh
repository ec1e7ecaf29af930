#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# usage: check_command_line.sh EXAMPLE help
#        check_command_line.sh EXAMPLE refuses TEXT ARG...
# "help": EXAMPLE --help exits 0 and prints its usage on standard output, nothing on standard error.
# "refuses": EXAMPLE ARG... exits 2 with nothing on standard output and one line on standard error, which
# contains TEXT.
set -uo pipefail
example="$1"; mode="$2"; shift 2
name="$(basename "$example")"
out="$(mktemp)"; err="$(mktemp)"
trap 'rm -f "$out" "$err"' EXIT
fail() { echo "$name: $*"; echo "--- stdout:"; cat "$out"; echo "--- stderr:"; cat "$err"; exit 1; }
if [[ "$mode" == help ]]; then
  "$example" --help >"$out" 2>"$err"; status=$?
  [[ $status -eq 0 ]] || fail "--help exited $status, not 0"
  [[ "$(head -n 1 "$out")" == "usage: $name "* ]] || fail "--help does not begin with 'usage: $name'"
  grep -q -- '--help' "$out" || fail "--help does not list its options"
  [[ ! -s "$err" ]] || fail "--help wrote to standard error"
else
  text="$1"; shift
  "$example" "$@" >"$out" 2>"$err"; status=$?
  [[ $status -eq 2 ]] || fail "'$*' exited $status, not 2"
  [[ ! -s "$out" ]] || fail "'$*' wrote to standard output"
  [[ "$(wc -l <"$err")" -eq 1 ]] || fail "'$*' did not write exactly one line to standard error"
  grep -qF -- "$text" "$err" || fail "'$*': the message does not contain '$text'"
fi
echo "$name $mode: ok"
