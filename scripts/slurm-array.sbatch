#!/bin/bash
# One shard of a grid per task of a Slurm job array; N, the number of shards, is the array's size.
#   sbatch [--array=1-N] scripts/slurm-array.sbatch GRID OUT [ARCVERIFY]
# Task K runs shard K/N into OUT/shardK. Afterwards, once: arcverify merge OUT/shard* --out OUT/all
#SBATCH --job-name=arcverify
#SBATCH --array=1-16
#SBATCH --cpus-per-task=2
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch [--array=1-N] slurm-array.sbatch GRID OUT [ARCVERIFY]" >&2
  exit 2
fi
grid=$1
out=$2
exe=${3:-arcverify}
k=${SLURM_ARRAY_TASK_ID:?not in a job array: submit with sbatch --array=1-N}
n=$SLURM_ARRAY_TASK_COUNT
if [ "$SLURM_ARRAY_TASK_MIN" != 1 ] || [ "$SLURM_ARRAY_TASK_MAX" != "$n" ]; then
  echo "slurm-array: --array must be 1-N with no gaps (got $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX, $n tasks)" >&2
  exit 2
fi
exec "$exe" sweep -q --grid "$grid" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$n" \
  --out "$out/shard$k"
