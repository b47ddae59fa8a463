#!/usr/bin/env bash
# Back-to-back default patch campaigns (1M cases, seed 1), K of them (default 6), twice: first
# keeping every campaign's output, then deleting each before the next. Prints each run's rate
# (cases_per_second from campaign.json). On the development VM kept outputs (~0.6 GB each) slow
# later campaigns down through the page cache; deleted ones do not. Needs a release build and
# K x 0.6 GB of free disk in the scratch directory (default: a new one under /tmp, removed at the end).
#   scripts/campaign-cache.sh [K] [SCRATCH_PARENT]
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/release/bin/isect
k=${1:-6}
[[ "$k" =~ ^[0-9]+$ && "$k" -ge 1 ]] || { echo "usage: $0 [K >= 1] [scratch parent dir]" >&2; exit 2; }
[ -x "$B" ] || { echo "$B not found: build the release preset first" >&2; exit 2; }
tmp=$(mktemp -d "${2:-/tmp}/isect-cache.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
rate() { sed -n 's/.*"cases_per_second": *\([0-9.e+]*\).*/\1/p' "$1/campaign.json" | awk '{printf "%.3f", $1 / 1e6}'; }
for mode in kept deleted; do
  printf '%-8s' "$mode:"
  for i in $(seq 1 "$k"); do
    d="$tmp/$mode-$i"
    "$B" fuzz patch --out "$d" --seed 1 -q
    printf ' %s' "$(rate "$d")"
    [ "$mode" = deleted ] && rm -rf "$d"
  done
  echo "  (M cases/s, run 1..$k)"
  rm -rf "$tmp"/kept-*
  sync
done
