#!/usr/bin/env bash
# The accurate rungs' figures (docs/cost.md, "The accurate rungs"), into docs/figures/accurate/:
# the default campaign of every primitive (1M cases, seed 1, every method and family; summary.md
# kept as accuracy-<primitive>.md), the full benchmark pinned to the quieter vCPU (bench.csv), the
# cost table of the two (cost.md, cost/), and the triangle ratios over N more runs
# (bench-ratios.txt) and on each vCPU (vcpu-ratios.txt). Needs a release build and taskset. Every
# figure is a timing: run it alone, under the exclusive CPU lock, ~10 minutes:
#   flock -x -w 3600 /tmp/isect-cpu.lock scripts/accurate-figures.sh [N (default 10)]
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/release/bin/isect
n=${1:-10}
[[ "$n" =~ ^[0-9]+$ && "$n" -ge 1 ]] || { echo "usage: $0 [N >= 1]" >&2; exit 2; }
[ -x "$B" ] || { echo "$B not found: build the release preset first" >&2; exit 2; }
command -v taskset > /dev/null || { echo "taskset (util-linux) not found" >&2; exit 2; }
out=docs/figures/accurate
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
{
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "commit: $(git rev-parse --short HEAD)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
  echo "compiler: $(c++ --version | head -1)"
  echo "build: cmake --preset release (-O2 -DNDEBUG -ffp-contract=off; bench/src and batch8: -mavx2 -mfma)"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/machine.txt"
for p in triangle box sphere patch; do
  $B fuzz "$p" --out "$tmp/camp-$p" --seed 1 -q || true
  cp "$tmp/camp-$p/summary.md" "$out/accuracy-$p.md"
  rm -rf "$tmp/camp-$p/findings"
done
# The vCPU that is quiet now, as figures.sh picks it.
best=$(scripts/quiet-cpu.sh 2>> "$out/machine.txt")
echo "full benchmark pinned to cpu $best" >> "$out/machine.txt"
taskset -c "$best" $B bench --format csv -o "$out/bench.csv" -q
$B table cost --from "$tmp" --bench "$out/bench.csv" -o "$out/cost" > "$out/cost.md"
scripts/bench-ratios.sh "$n" > "$out/bench-ratios.txt" 2>/dev/null
scripts/vcpu-ratios.sh 3 > "$out/vcpu-ratios.txt"
echo "figures written to $out"
