#!/usr/bin/env bash
# The triangle benchmark pinned to each CPU in turn (taskset), K times each (default 3): per run
# the CPU, scalar and batched moller_trumbore ns, batched watertight / moller_trumbore, and on the
# one-ray set (random_1x64) watertight_1ray / moller_trumbore and / moller_trumbore_1ray, and the
# accurate rung (issue 15): watertight_accurate_1ray / moller_trumbore on random_1x64 and the 8-ray
# watertight_accurate / moller_trumbore on random. On the
# development VM the two vCPUs differ (one at times shares its core with a neighbour), and this
# shows what that does to the ratios. Needs a release build. ~3 s per run.
#   scripts/vcpu-ratios.sh [K]
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/release/bin/isect
k=${1:-3}
[[ "$k" =~ ^[0-9]+$ && "$k" -ge 1 ]] || { echo "usage: $0 [K >= 1]" >&2; exit 2; }
[ -x "$B" ] || { echo "$B not found: build the release preset first" >&2; exit 2; }
command -v taskset > /dev/null || { echo "taskset (util-linux) not found" >&2; exit 2; }
cpus=$(seq 0 $(($(nproc) - 1)))
printf '%-4s %-4s %12s %12s %12s %10s %10s %10s %10s %10s\n' run cpu "scalar MT ns" "batch8 MT ns" "batch8 WT ns" "WT/MT" "WT1/MT" "WT1/MT1" "WTA1/MT" "WTA/MT"
for i in $(seq 1 "$k"); do
  for c in $cpus; do
    taskset -c "$c" "$B" bench triangle --family random,random_1x64 --no-peers -q |
      awk -F, -v run="$i" -v cpu="$c" '
        $1 == "triangle" && $3 == "f32" { v[$2 "," $4 "," $5] = $7 }
        END { printf "%-4s %-4s %12.3f %12.3f %12.3f %10.3f %10.3f %10.3f %10.3f %10.3f\n", run, cpu, v["moller_trumbore,scalar,random"],
                     v["moller_trumbore,batch8,random"], v["watertight,batch8,random"],
                     v["watertight,batch8,random"] / v["moller_trumbore,batch8,random"],
                     v["watertight_1ray,batch8,random_1x64"] / v["moller_trumbore,batch8,random_1x64"],
                     v["watertight_1ray,batch8,random_1x64"] / v["moller_trumbore_1ray,batch8,random_1x64"],
                     v["watertight_accurate_1ray,batch8,random_1x64"] / v["moller_trumbore,batch8,random_1x64"],
                     v["watertight_accurate,batch8,random"] / v["moller_trumbore,batch8,random"] }'
  done
done
