#!/usr/bin/env bash
# The CPU that is quiet now, for pinning a benchmark: on the development VM one vCPU at times
# shares its core with a neighbour, which slows everything ~1.5x and moves the ratios (README,
# "the two vCPUs"). A short probe per CPU (scalar moller_trumbore, random triangles); prints one
# line "cpu K: scalar moller_trumbore NS ns" per CPU on stderr and the fastest CPU's number on
# stdout. Needs a release build and taskset.
#   best=$(scripts/quiet-cpu.sh 2>> machine.txt)
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/release/bin/isect
[ -x "$B" ] || { echo "$B not found: build the release preset first" >&2; exit 2; }
best=0 best_ns=
for c in $(seq 0 $(($(nproc) - 1))); do
  ns=$(taskset -c "$c" "$B" bench triangle --family random --no-peers -q |
    awk -F, '$1 == "triangle" && $2 == "moller_trumbore" && $3 == "f32" && $4 == "scalar" && $5 == "random" { print $7 }')
  echo "cpu $c: scalar moller_trumbore $ns ns" >&2
  if [ -z "$best_ns" ] || awk -v a="$ns" -v b="$best_ns" 'BEGIN { exit !(a < b) }'; then best=$c best_ns=$ns; fi
done
echo "$best"
