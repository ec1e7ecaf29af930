#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# One shard of a twinmcs bench sweep, as a task of a Slurm array job: array task K of N runs
#   twinmcs bench BENCH-ARGS --jobs C --shard K/N --resume --out SWEEP/shard-K
# with C the task's CPUs (SLURM_CPUS_PER_TASK, else 1). --resume makes a requeued or resubmitted task continue
# where it stopped (the runs in SWEEP/shard-K/journal.csv are kept). Submitted by scripts/bench-sweep-slurm.sh,
# which sets TWINMCS (the twinmcs executable), TWINMCS_SWEEP (the sweep folder) and TWINMCS_SHARDS (N); the
# arguments are the bench's (without --jobs, --shard, --resume, --force and --out). docs/cluster.md.
#SBATCH --job-name=twinmcs-shard
#SBATCH --requeue
set -euo pipefail
: "${TWINMCS_SWEEP:?set by scripts/bench-sweep-slurm.sh}"
: "${TWINMCS_SHARDS:?set by scripts/bench-sweep-slurm.sh}"
: "${SLURM_ARRAY_TASK_ID:?this script is a Slurm array task}"
k="$SLURM_ARRAY_TASK_ID"
echo "twinmcs shard $k/$TWINMCS_SHARDS on $(hostname), job ${SLURM_JOB_ID:-?}, $(date -u '+%F %T') UTC"
exec "${TWINMCS:-twinmcs}" bench "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$TWINMCS_SHARDS" --resume \
  --out "$TWINMCS_SWEEP/shard-$k"
