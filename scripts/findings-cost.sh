#!/usr/bin/env bash
# The fixed cost of a default campaign's findings: wall_seconds (campaign.json, which includes
# selecting, formatting and writing the findings) of the default 1M-case campaign minus that of the
# same campaign with --findings 2, for two isect binaries interleaved, seeds 1..REPS.
#   flock -x -w 3600 /tmp/isect-cpu.lock scripts/findings-cost.sh A B PRIMITIVE [REPS]
# Prints each run (binary, findings cap, wall_seconds), then per binary the medians and their
# difference (the fixed cost).
set -euo pipefail
a=$1; b=$2; p=$3; n=${4:-3}
work=$(mktemp -d "${TMPDIR:-/tmp}/isect-fcost-XXXXXX")
trap 'rm -rf "$work"' EXIT
for s in $(seq 1 "$n"); do
  for x in "$a" "$b"; do
    for f in 1000 2; do
      "$x" fuzz "$p" --out "$work/o" --cases 1000000 --seed "$s" -q --findings "$f"
      echo "$x $f $(sed -n 's/.*"wall_seconds": \([0-9.e+-]*\).*/\1/p' "$work/o/campaign.json" | head -1)"
      rm -rf "$work/o"
    done
  done
done | tee "$work/runs"
python3 - "$work/runs" "$p" <<'P'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    x, f, w = line.split()
    runs.setdefault(x, {}).setdefault(f, []).append(float(w))
for x, r in runs.items():
    d, s = statistics.median(r["1000"]), statistics.median(r["2"])
    print(f"{sys.argv[2]} {x}: default {d:.4f} s, --findings 2 {s:.4f} s, fixed cost {d - s:.4f} s")
P
