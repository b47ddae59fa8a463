#!/usr/bin/env bash
# The oracle's GMP fallback rate per campaign family (docs/oracle-filter.md, "Measured"): one
# campaign per primitive and family, `isect fuzz P --families F --cases N --seed 1`, and the share
# oracle_fallbacks / oracle_calls from its campaign.json. Counts only (no timing).
#   scripts/oracle-fallbacks.sh [ISECT] [CASES]      (defaults: build/release/bin/isect, 100000)
set -euo pipefail
isect=${1:-$(dirname "$0")/../build/release/bin/isect}
cases=${2:-100000}
[ -x "$isect" ] || { echo "$isect: not an executable" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -A fams=(
  [triangle]=random,edge,vertex,far,grazing,sliver,selfhit,scale,bits
  [box]=random,parallel,edge,flat,far,bits
  [sphere]=random,far,grazing,selfhit,inside,ground,bits
  [patch]=random,grazing,edge,planar,far,saddle,bits
)
echo "| primitive | family | oracle calls | GMP fallbacks | rate |"
echo "|---|---|--:|--:|--:|"
for p in triangle box sphere patch; do
  IFS=, read -ra list <<< "${fams[$p]}"
  for f in "${list[@]}"; do
    out=$work/$p-$f
    # One method: the oracle is called once per case whatever the methods.
    m=$("$isect" methods 2> /dev/null | awk -v p="$p" '$1 == p { print $2; exit }')
    "$isect" fuzz "$p" --families "$f" --cases "$cases" --seed 1 ${m:+--methods "$m"} -q -o "$out" > /dev/null
    python3 - "$out/campaign.json" "$p" "$f" << 'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
c, fb = d["oracle_calls"], d["oracle_fallbacks"]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {c} | {fb} | {fb / c if c else 0:.4f} |")
EOF
  done
done
