#!/usr/bin/env bash
# Regenerates every figure the README quotes, into docs/figures/, with the machine it ran on.
# Needs a release build (cmake --preset release && cmake --build --preset release) and taskset.
# Tens of minutes (the full benchmark, 20 more benchmark runs, the sweep, the report).
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/release/bin/isect
out=docs/figures
tmp=$(mktemp -d)
mkdir -p "$out"
{
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "commit: $(git rev-parse --short HEAD)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
  echo "compiler: $(c++ --version | head -1)"
  echo "build: cmake --preset release (-O2 -DNDEBUG -ffp-contract=off -fno-tree-slp-vectorize)"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/machine.txt"
$B report suites > "$out/report.md"
$B bench oracle --format csv > "$out/oracle-bench.csv"
for p in triangle box sphere patch; do
  # The default campaign (1M cases, every family and method, both precisions, all cores), as issue 4 states its rate.
  $B fuzz "$p" --out "$tmp/camp-$p" --seed 1 -q || true
  cp "$tmp/camp-$p/campaign.json" "$out/campaign-$p.json"
  cp "$tmp/camp-$p/summary.md" "$out/accuracy-$p.md"
  # The findings (~0.6 GB per campaign) are not quoted. Removed now, so that the next campaign's
  # rate is its own: on the development VM, page cache grown by earlier campaigns' kept outputs
  # (~3 GB) made later campaigns up to 2x slower (see README, "Fuzz campaigns").
  rm -rf "$tmp/camp-$p/findings"
done
$B bench render > "$out/render-bench.md"
# The full benchmark pinned to the vCPU that is quiet now: on the development VM one vCPU at times
# shares its core with a neighbour, which slows everything ~1.5x and moves the ratios (README,
# "the two vCPUs"). A short probe per vCPU (scripts/quiet-cpu.sh) picks the faster one;
# vcpu-ratios.sh below records both.
best=$(scripts/quiet-cpu.sh 2>> "$out/machine.txt")
echo "full benchmark pinned to cpu $best" >> "$out/machine.txt"
taskset -c "$best" $B bench --format csv -o "$out/bench.csv" -q
# The same ratios over 20 more runs of the triangle benchmark: how much one run's ratios move.
scripts/bench-ratios.sh 20 > "$out/bench-ratios.txt" 2>/dev/null
# The same benchmark pinned to each vCPU in turn, and back-to-back campaigns with kept/deleted outputs.
scripts/vcpu-ratios.sh 3 > "$out/vcpu-ratios.txt"
scripts/campaign-cache.sh 6 > "$out/campaign-cache.txt"
$B table cost --from "$tmp" --bench "$out/bench.csv" -o "$out/cost" > "$out/cost.md"
# The epsilon lab's default sweep: which offset strategy is clean where, and what each costs.
$B sweep --out "$tmp/sweep" --quiet
cp "$tmp/sweep/summary.md" "$out/sweep-summary.md"
cp "$tmp/sweep/sweep.csv" "$out/sweep.csv"
mkdir -p "$out/sweep"
cp "$tmp"/sweep/sheet-*.png "$out/sweep/"
cp "$tmp"/sweep/plots/scale-*.png "$tmp"/sweep/plots/distance-*.png "$out/sweep/"
# What the artifact check's counters cost a render with --maps off.
scripts/check-overhead.sh 5 "$out/check-overhead.md" > /dev/null
# The main job's report and a screenshot of it for the README (headless Chromium, no network).
$B report --out "$tmp/report" > /dev/null
chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
  --disable-component-update --disable-sync --user-data-dir="$tmp/chromium" --window-size=1280,1500 \
  --screenshot="$out/report.png" "file://$tmp/report/index.html" 2>/dev/null
# The README's generated tables.
scripts/headlines.py
scripts/readme-figures.sh
rm -rf "$tmp"
echo "figures written to $out"
