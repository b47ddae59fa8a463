#!/usr/bin/env bash
# What the epsilon lab's artifact check costs a render with --maps off: `isect render` as built by
# the release preset against the same sources built with ISECT_ARTIFACT_CHECK=OFF (the check and
# its counters compiled out), on the built-in scenes at their own sizes, the two binaries
# interleaved RUNS times (default 5); the median trace times and their ratio per scene.
# Writes docs/figures/check-overhead.md (or the file given as $2). Timing: run it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
out=${2:-docs/figures/check-overhead.md}
cmake --preset release >/dev/null
cmake --build --preset release --target isect >/dev/null
cmake -S . -B build/nocheck -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DISECT_ARTIFACT_CHECK=OFF -DISECT_BUILD_TESTS=OFF -DISECT_BUILD_BENCH=OFF -DISECT_LIBFUZZER=OFF >/dev/null
cmake --build build/nocheck --target isect >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trace() {  # binary scene -> trace seconds
  "$1" render "builtin:$2" --width 480 --quiet --threads 2 --out "$tmp/x.exr" | awk '/^time/ {print $9}'
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
{
  echo "# What the artifact check costs with --maps off"
  echo
  echo "\`scripts/check-overhead.sh $runs\`: \`isect render builtin:SCENE --width 480 --threads 2\` (maps off), the release preset"
  echo "(\`-O2 -DNDEBUG -ffp-contract=off -fno-tree-slp-vectorize\`) as built against the same sources with"
  echo "\`ISECT_ARTIFACT_CHECK=OFF\` (check and counters compiled out), interleaved $runs times; median trace seconds."
  echo "Machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores; commit $(git rev-parse --short HEAD)."
  echo
  echo "| scene | with the check (s) | without (s) | ratio |"
  echo "|---|--:|--:|--:|"
  for scene in balls cornell contact thin grazing terrain; do
    : >"$tmp/a"; : >"$tmp/b"
    for _ in $(seq "$runs"); do
      trace build/release/bin/isect "$scene" >>"$tmp/a"
      trace build/nocheck/bin/isect "$scene" >>"$tmp/b"
    done
    a=$(median <"$tmp/a"); b=$(median <"$tmp/b")
    echo "| $scene | $a | $b | $(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.3f", a / b}') |"
  done
} >"$out"
cat "$out"
