#!/usr/bin/env bash
# Issue 5's ratios over several runs: `isect bench triangle --family random,random_1x64` N times (default 10),
# one line per run with its target ratios, then min / median / max of each. One run of the full
# benchmark is one sample; on a shared VM the ratios move by several percent between processes,
# and this shows by how much. Needs a release build. ~15 s per run.
#   scripts/bench-ratios.sh [N] [extra isect bench options...]
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/release/bin/isect
n=${1:-10}
shift || true
[[ "$n" =~ ^[0-9]+$ && "$n" -ge 1 ]] || { echo "usage: $0 [N >= 1] [isect bench options...]" >&2; exit 2; }
[ -x "$B" ] || { echo "$B not found: build the release preset first" >&2; exit 2; }
tmp=$(mktemp)
one=$(mktemp)
trap 'rm -f "$tmp" "$one"' EXIT
for i in $(seq 1 "$n"); do
  "$B" bench triangle --family random,random_1x64 --no-slow-peers -q "$@" > "$one"
  # The "# target: WHAT = VALUE (want ...)" lines of the CSV, as "WHAT<TAB>VALUE", and the CPU the
  # run was pinned to (the VM's two vCPUs can differ a lot: see README).
  sed -n 's/^# \(target\|information\): \(.*\) = \([0-9.]*\) .*/\2\t\3/p' "$one" | sed "s/^/$i\t/" >> "$tmp"
  printf '%s\tcpu the run was pinned to\t%s\n' "$i" "$(sed -n 's/.*pinned to cpu \([0-9]*\).*/\1/p' "$one" | head -1)" >> "$tmp"
  echo "run $i/$n done" >&2
done
awk -F'\t' '
  { v[$2] = v[$2] " " $3; if (!($2 in seen)) { seen[$2] = 1; order[++k] = $2 } }
  END {
    printf "%-70s %6s %6s %6s  %s\n", "ratio (random triangles; random_1x64: the same, 64 to a ray)", "min", "median", "max", "runs"
    for (j = 1; j <= k; ++j) {
      m = split(substr(v[order[j]], 2), a, " ")
      for (x = 1; x <= m; ++x) for (y = x + 1; y <= m; ++y) if (a[y] + 0 < a[x] + 0) { t = a[x]; a[x] = a[y]; a[y] = t }
      med = (m % 2) ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2
      if (order[j] ~ /^cpu/) printf "%-70s %6s %6s %6s  %s\n", order[j], "", "", "", v[order[j]]
      else printf "%-70s %6.2f %6.2f %6.2f  %s\n", order[j], a[1], med, a[m], v[order[j]]
    }
  }' "$tmp"
