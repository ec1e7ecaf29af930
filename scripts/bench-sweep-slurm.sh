#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Submits a twinmcs bench sweep to Slurm: an array job of N shards (scripts/slurm/bench-shard.sbatch, one
# `twinmcs bench --shard K/N` per array task) and a merge job (scripts/slurm/bench-merge.sbatch) that runs when
# all of them succeeded. The results end up in SWEEP/merged; each shard's folder is SWEEP/shard-K and Slurm's
# output of each job SWEEP/slurm/. Run it from the folder the scenario paths are relative to (the jobs start
# there). docs/cluster.md.
set -euo pipefail
usage() {
  cat <<'TEXT'
Usage: scripts/bench-sweep-slurm.sh --shards N --sweep DIR [--partition P] [--time T] [--mem M] [--cpus C]
                                    [--twinmcs PATH] [--account A] [--wait] [--dry-run] -- BENCH-ARGS...
  --shards N      array tasks, one shard of the run matrix each (1..N)
  --sweep DIR     where the shards, the merged bench and Slurm's output go (created; must not hold a sweep
                  of another matrix: the shards are started with --resume)
  --partition P   Slurm partition of both jobs (default: the cluster's default)
  --time T        time limit of each shard task, Slurm's format, e.g. 2:00:00 (default: the partition's)
  --mem M         memory of each shard task, Slurm's format, e.g. 8G (default: the partition's)
  --cpus C        CPUs of each shard task = its parallel runs (twinmcs bench --jobs C); default 1
  --twinmcs PATH  the twinmcs executable, on a file system the nodes share (default: twinmcs on PATH)
  --account A     Slurm account to charge
  --wait          wait for the merge job to end; exit with its status
  --dry-run       print the sbatch commands instead of running them
BENCH-ARGS are twinmcs bench's (--scenarios, --planners, --seeds, --seed-offset, --time-limit, --iterations,
--param, ...), without --jobs, --shard, --resume, --force and --out, which the jobs set.
TEXT
}
shards="" sweep="" cpus=1 twinmcs="" wait=0 dry=0
common=() shard_only=()
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards="$2"; shift 2 ;;
    --sweep) sweep="$2"; shift 2 ;;
    --partition) common+=("--partition=$2"); shift 2 ;;
    --account) common+=("--account=$2"); shift 2 ;;
    --time) shard_only+=("--time=$2"); shift 2 ;;
    --mem) shard_only+=("--mem=$2"); shift 2 ;;
    --cpus) cpus="$2"; shift 2 ;;
    --twinmcs) twinmcs="$2"; shift 2 ;;
    --wait) wait=1; shift ;;
    --dry-run) dry=1; shift ;;
    -h|--help) usage; exit 0 ;;
    --) shift; break ;;
    *) echo "bench-sweep-slurm: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
fail() { echo "bench-sweep-slurm: $*" >&2; exit 2; }
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "--shards needs a whole number >= 1, got '$shards'"
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || fail "--cpus needs a whole number >= 1, got '$cpus'"
[ -n "$sweep" ] || fail "--sweep needs a folder"
[ $# -gt 0 ] || fail "no bench arguments after --"
for arg in "$@"; do
  case "$arg" in
    --jobs|--jobs=*|--shard|--shard=*|--resume|--force|--out|--out=*)
      fail "the bench arguments must not have $arg: the jobs set it" ;;
  esac
done
if [ -z "$twinmcs" ]; then
  twinmcs="$(command -v twinmcs)" || fail "no twinmcs on PATH; give --twinmcs"
fi
twinmcs="$(realpath "$twinmcs")"
[ -x "$twinmcs" ] || fail "--twinmcs '$twinmcs' is not an executable"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mkdir -p "$sweep/slurm"
sweep="$(realpath "$sweep")"
export TWINMCS="$twinmcs" TWINMCS_SWEEP="$sweep" TWINMCS_SHARDS="$shards"
array=(sbatch --parsable "${common[@]}" "${shard_only[@]}" --cpus-per-task="$cpus" --array="1-$shards"
       --export=ALL --output="$sweep/slurm/shard-%a.out" "$here/slurm/bench-shard.sbatch" "$@")
merge=(sbatch --parsable "${common[@]}" --export=ALL --kill-on-invalid-dep=yes --output="$sweep/slurm/merge.out")
if [ "$dry" -eq 1 ]; then
  printf '%q ' "${array[@]}"; echo
  printf '%q ' "${merge[@]}" --dependency=afterok:ARRAY_JOB_ID "$here/slurm/bench-merge.sbatch"; echo
  exit 0
fi
array_id="$("${array[@]}")"
array_id="${array_id%%;*}"
merge+=(--dependency="afterok:$array_id")
[ "$wait" -eq 1 ] && merge+=(--wait)
echo "bench-sweep-slurm: shards: array job $array_id (1-$shards) into $sweep/shard-K; merge into $sweep/merged after them"
"${merge[@]}" "$here/slurm/bench-merge.sbatch"
