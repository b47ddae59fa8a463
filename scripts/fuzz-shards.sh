#!/usr/bin/env bash
# Runs one campaign as N shards with GNU parallel (Debian package `parallel`), then merges them.
#
#   scripts/fuzz-shards.sh PRIMITIVE N OUT [isect fuzz options...]
#
# Shard K of N writes OUT/shard-K (isect fuzz ... --shard K/N); the merge writes OUT/merged, whose
# summary.csv is the unsharded campaign's byte for byte (fuzz/README.md, "Shards"). Environment:
#   ISECT      the isect program (default: isect on PATH)
#   JOBS       shards run at once (default: the number of cores; each shard uses --threads from the
#              options, 1 when none is given)
#   SSHLOGIN   passed to parallel --sshlogin (e.g. "2/host1,2/host2,:"): shards run on those hosts;
#              OUT must then be on a file system every host sees (the same path), and ISECT a path
#              that exists on every host (the same build: fuzz/README.md, "Known limits").
# Exit status: 0 when every shard and the merge succeeded; parallel's (the number of failed shards)
# or the merge's otherwise. A failed or interrupted shard keeps its directory; run it again with
# `isect fuzz ... --resume` and merge.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 PRIMITIVE N OUT [isect fuzz options...]" >&2
  exit 2
fi
prim=$1 n=$2 out=$3
shift 3
isect=${ISECT:-isect}
jobs=${JOBS:-$(nproc)}
threads=()
case " $* " in *" --threads "*|*" -j "*) ;; *) threads=(--threads 1) ;; esac
mkdir -p "$out"
remote=()
if [ -n "${SSHLOGIN:-}" ]; then remote=(--sshlogin "$SSHLOGIN" --workdir "$PWD"); fi
# --halt never: every shard runs even when one fails; the exit status counts the failures.
parallel --will-cite --halt never -j "$jobs" "${remote[@]}" \
  "$isect" fuzz "$prim" --out "$out/shard-{}" --shard "{}/$n" -q "${threads[@]}" "$@" ::: $(seq 1 "$n")
shards=()
for k in $(seq 1 "$n"); do shards+=("$out/shard-$k"); done
"$isect" fuzz merge --out "$out/merged" "${shards[@]}"
