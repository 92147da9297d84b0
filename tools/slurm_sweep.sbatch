#!/bin/bash
# One shard of an ehagp sweep per Slurm array task, no Python needed
# (docs/scale-out.md). Submit N tasks, then merge when all are done:
#
#   jid=$(sbatch --parsable --array=1-8 tools/slurm_sweep.sbatch configs/sweeps/noise.toml /shared/noise)
#   sbatch --dependency=afterok:$jid --wrap "ehagp sweep-merge /shared/noise/merged /shared/noise/shard-*"
#
# Task K of N runs `ehagp sweep SPEC --shard K/N` into OUT/shard-K on the task's
# CPUs; a task that is requeued or rerun resumes its shard (finished runs are
# skipped). sweep-merge refuses a missing shard and shards of different plans.
# EHAGP: the ehagp binary (default: ehagp on PATH).
#SBATCH --job-name=ehagp-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=ehagp-sweep-%A_%a.out
set -euo pipefail

spec=${1:?usage: sbatch --array=1-N slurm_sweep.sbatch SPEC.toml OUT_DIR}
out=${2:?usage: sbatch --array=1-N slurm_sweep.sbatch SPEC.toml OUT_DIR}
ehagp=${EHAGP:-ehagp}
k=${SLURM_ARRAY_TASK_ID:?not in a Slurm array job (sbatch --array=1-N)}
n=${SLURM_ARRAY_TASK_COUNT:?not in a Slurm array job (sbatch --array=1-N)}
if [[ ${SLURM_ARRAY_TASK_MIN:-1} != 1 ]]; then
  echo "slurm_sweep.sbatch: the array must be 1-N (shards are K/N with K from 1), got min ${SLURM_ARRAY_TASK_MIN}" >&2
  exit 2
fi
exec "$ehagp" sweep "$spec" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet --out "$out/shard-$k"
