#!/usr/bin/env bash
# The height field against its 2n^2 triangles: `isect bench heightfield` (builtin mount:L rendered
# in full as a height field and tessellated into the BVH, n = 2^L cells a side) for n = 64 ... 2048:
# build time, memory, trace time and the two images' difference. Writes docs/figures/heightfield.md
# (or the file given as $2); LEVELS (default 6,7,8,9,10,11) as $1. Minutes (n = 2048 builds 8.4 M
# triangles three times); a timing: run it on a quiet machine (the lab takes the CPU lock).
set -euo pipefail
cd "$(dirname "$0")/.."
levels=${1:-6,7,8,9,10,11}
out=${2:-docs/figures/heightfield.md}
B=build/release/bin/isect
cmd="isect bench heightfield --levels $levels --width 512 --height 512 --threads 2 --reps 3"
table=$($B bench heightfield --levels "$levels" --width 512 --height 512 --threads 2 --reps 3)
{
  echo "\`scripts/heightfield-figure.sh\` runs \`$cmd\`: \`builtin:mount:L\` (n = 2^L cells a side)"
  echo "rendered in full at 512×512 as \`isect render builtin:mount:L\` runs it, once as a true height field (2D DDA"
  echo "over bilinear cells) and once tessellated into its 2n² triangles in the BVH (\`--heightfield triangles\`);"
  echo "medians of 3 runs each. Build: scene conversion and BVH build; memory: the geometry's bytes (heights, or"
  echo "triangles and BVH nodes); image difference: linear RGB between the two renders."
  echo "Release preset (\`-O2 -DNDEBUG -ffp-contract=off -fno-tree-slp-vectorize\`, tracer with AVX2)."
  echo "Commit $(git rev-parse --short HEAD)."
  echo
  echo "$table"
} >"$out"
cat "$out"
