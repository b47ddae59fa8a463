#!/usr/bin/env bash
# ctest: the shard recipes on this machine. 4 shards through GNU parallel (scripts/fuzz-shards.sh)
# and the same 4 as a Slurm job array would run them (scripts/fuzz-shards.slurm with
# SLURM_ARRAY_TASK_ID set, no scheduler), each merged: both merged summaries must be the unsharded
# campaign's byte for byte, and so must the representatives.
set -euo pipefail
isect=$1 src=$2
command -v parallel >/dev/null || { echo "GNU parallel is not installed (scripts/deps.sh installs it)" >&2; exit 1; }
work=$(mktemp -d "${TMPDIR:-/tmp}/isect-shards-XXXXXX")
trap 'rm -rf "$work"' EXIT
opts=(--cases 20000 --seed 11 --findings 40)
"$isect" fuzz box --out "$work/whole" --threads 2 -q "${opts[@]}"
ISECT=$isect JOBS=2 "$src/scripts/fuzz-shards.sh" box 4 "$work/par" "${opts[@]}" 2>"$work/par.log" || { cat "$work/par.log" >&2; exit 1; }
for k in 1 2 3 4; do
  ISECT=$isect SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=4 SLURM_CPUS_PER_TASK=1 \
    bash "$src/scripts/fuzz-shards.slurm" box "$work/slurm" "${opts[@]}"
done
"$isect" fuzz merge --out "$work/slurm/merged" "$work"/slurm/shard-{1,2,3,4} 2>/dev/null
for m in par slurm; do
  cmp "$work/whole/summary.csv" "$work/$m/merged/summary.csv"
  for f in "$work"/whole/findings/*.csv; do cmp "$f" "$work/$m/merged/findings/$(basename "$f")"; done
  grep -q '"complete": true' "$work/$m/merged/campaign.json"
done
echo "4 shards through parallel and as a job array: merged summaries and findings equal the unsharded run"
