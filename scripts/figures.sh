#!/usr/bin/env bash
# Regenerates every figure the README quotes, into docs/figures/, with the machine it ran on.
# Needs a release build (cmake --preset release && cmake --build --preset release) and taskset.
# Tens of minutes (the full benchmark, 20 more benchmark runs, the height-field table, the sweep, the report).
#   scripts/figures.sh           everything; the machine in docs/figures/machine.txt
#   scripts/figures.sh --readme  only what the README's blocks and screenshot need (the tracer bench,
#                                the sweep, the report); a few minutes; docs/figures/machine-readme.txt
#   scripts/figures.sh --cost    only the cost table and what it is made of (the oracle bench, the four
#                                default campaigns, the full benchmark); a few minutes;
#                                docs/figures/machine-cost.txt
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/release/bin/isect
out=docs/figures
part=full
case "${1:-}" in
  "") ;;
  --readme) part=readme ;;
  --cost) part=cost ;;
  *) echo "usage: scripts/figures.sh [--readme | --cost]" >&2; exit 2 ;;
esac
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
machine=$out/machine.txt
[ "$part" = readme ] && machine=$out/machine-readme.txt
[ "$part" = cost ] && machine=$out/machine-cost.txt
cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
flags="cmake --preset release (-O2 -DNDEBUG -ffp-contract=off -fno-tree-slp-vectorize)"
{
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "commit: $(git rev-parse --short HEAD)"
  echo "cpu: $cpu"
  echo "compiler: $(c++ --version | head -1)"
  echo "build: $flags"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$machine"
# The line under a generated table: which command made it, on which commit, machine and flags.
provenance() { printf '\n_`%s`, commit %s, %s; %s._\n' "$1" "$(git rev-parse --short HEAD)" "$cpu" "$flags"; }

readme_figures() {
  # The OBJ terrain in a fixed place, so that the rows' commands can be run again as printed.
  mkdir -p build/bench-scenes
  { $B bench render --scene-dir build/bench-scenes; provenance "isect bench render --scene-dir build/bench-scenes"; } > "$out/render-bench.md"
  # The epsilon lab's default sweep: which offset strategy is clean where, and what each costs.
  $B sweep --out "$tmp/sweep" --quiet
  { cat "$tmp/sweep/summary.md"; provenance "isect sweep"; } > "$out/sweep-summary.md"
  cp "$tmp/sweep/sweep.csv" "$out/sweep.csv"
  mkdir -p "$out/sweep"
  cp "$tmp"/sweep/sheet-*.png "$out/sweep/"
  cp "$tmp"/sweep/plots/scale-*.png "$tmp"/sweep/plots/distance-*.png "$out/sweep/"
  # The main job's report and a screenshot of it for the README (headless Chromium, no network).
  $B report --out "$tmp/report" > /dev/null
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --user-data-dir="$tmp/chromium" --window-size=1280,1500 \
    --screenshot="$out/report.png" "file://$tmp/report/index.html" 2>/dev/null
  scripts/headlines.py
  scripts/readme-figures.sh
}
cost_figures() {
  # The cost table's own record of commit and machine (the README's cost block names it).
  cost_machine=$out/machine-cost.txt
  [ "$machine" = "$cost_machine" ] || cp "$machine" "$cost_machine"
  $B bench oracle --format csv > "$out/oracle-bench.csv"
  for p in triangle box sphere patch; do
    # The default campaign (1M cases, every family and method, both precisions, all cores).
    $B fuzz "$p" --out "$tmp/camp-$p" --seed 1 -q || true
    cp "$tmp/camp-$p/campaign.json" "$out/campaign-$p.json"
    cp "$tmp/camp-$p/summary.md" "$out/accuracy-$p.md"
    # The findings are not quoted. Removed now, so that the next campaign's rate is its own and
    # not slowed by the page cache an earlier campaign's files fill (scripts/campaign-cache.sh).
    rm -rf "$tmp/camp-$p/findings"
  done
  # The full benchmark pinned to the vCPU that is quiet now: on the development VM one vCPU at times
  # shares its core with a neighbour, which slows everything ~1.5x and moves the ratios (README,
  # "the two vCPUs"). A short probe per vCPU (scripts/quiet-cpu.sh) picks the faster one;
  # vcpu-ratios.sh below records both.
  best=$(scripts/quiet-cpu.sh 2>> "$cost_machine")
  echo "full benchmark pinned to cpu $best" >> "$cost_machine"
  taskset -c "$best" $B bench --format csv -o "$out/bench.csv" -q
  $B table cost --from "$tmp" --bench "$out/bench.csv" -o "$out/cost" > "$out/cost.md"
  scripts/headlines.py
  scripts/readme-figures.sh
}
if [ "$part" = readme ]; then
  readme_figures
  echo "figures written to $out (README part)"
  exit 0
fi
if [ "$part" = cost ]; then
  cost_figures
  echo "figures written to $out (cost part)"
  exit 0
fi
$B report suites > "$out/report.md"
cost_figures
# The same ratios over 20 more runs of the triangle benchmark: how much one run's ratios move.
scripts/bench-ratios.sh 20 > "$out/bench-ratios.txt" 2>/dev/null
# The same benchmark pinned to each vCPU in turn, and back-to-back campaigns with kept/deleted outputs.
scripts/vcpu-ratios.sh 3 > "$out/vcpu-ratios.txt"
scripts/campaign-cache.sh 6 > "$out/campaign-cache.txt"
# What the artifact check's counters cost a render with --maps off.
scripts/check-overhead.sh 5 "$out/check-overhead.md" > /dev/null
# The height field against its 2n^2 triangles, n = 64 ... 2048 (minutes: n = 2048 is 8.4 M triangles).
scripts/heightfield-figure.sh 6,7,8,9,10,11 "$out/heightfield.md" > /dev/null
# The README's generated tables.
readme_figures
echo "figures written to $out"
