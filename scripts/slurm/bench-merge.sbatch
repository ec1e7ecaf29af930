#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The merge job of a twinmcs bench sweep, run after every shard of the array job succeeded:
#   twinmcs bench-merge SWEEP/shard-1 ... SWEEP/shard-N --out SWEEP/merged --force
# (--force: a rerun replaces the bench files of an earlier merge, nothing else). Submitted by
# scripts/bench-sweep-slurm.sh with TWINMCS, TWINMCS_SWEEP and TWINMCS_SHARDS set. docs/cluster.md.
#SBATCH --job-name=twinmcs-merge
set -euo pipefail
: "${TWINMCS_SWEEP:?set by scripts/bench-sweep-slurm.sh}"
: "${TWINMCS_SHARDS:?set by scripts/bench-sweep-slurm.sh}"
shards=()
for k in $(seq 1 "$TWINMCS_SHARDS"); do
  shards+=("$TWINMCS_SWEEP/shard-$k")
done
echo "twinmcs merge of $TWINMCS_SHARDS shard(s) on $(hostname), job ${SLURM_JOB_ID:-?}, $(date -u '+%F %T') UTC"
exec "${TWINMCS:-twinmcs}" bench-merge "${shards[@]}" --out "$TWINMCS_SWEEP/merged" --force
