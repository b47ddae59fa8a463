#!/usr/bin/env bash
# One campaign as a Slurm job array: task K of N runs shard K/N into OUT/shard-K.
#
#   sbatch --array=1-N scripts/fuzz-shards.slurm PRIMITIVE OUT [isect fuzz options...]
#   sbatch --dependency=afterok:<array job id> --wrap "isect fuzz merge --out OUT/merged OUT/shard-*"
#
# (or `afterany` and `isect fuzz merge --allow-partial` to merge what finished). OUT must be on a
# file system every node sees; every node runs the same isect build (fuzz/README.md). A task that
# was preempted or timed out keeps its directory: requeue it with --resume in the options.
#SBATCH --job-name=isect-fuzz
#SBATCH --cpus-per-task=2
#SBATCH --output=isect-fuzz-%A_%a.log
set -euo pipefail
prim=$1 out=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run with sbatch --array=1-N}" "${SLURM_ARRAY_TASK_COUNT:?run with sbatch --array=1-N}"
isect=${ISECT:-isect}
mkdir -p "$out"
exec "$isect" fuzz "$prim" --out "$out/shard-$SLURM_ARRAY_TASK_ID" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --threads "${SLURM_CPUS_PER_TASK:-1}" -q "$@"
