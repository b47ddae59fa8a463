#!/usr/bin/env bash
# The default campaign of every primitive: rate (cases_per_second from campaign.json), maximum RSS
# (/usr/bin/time -v) and the output's size, for 3 seeds at 1M cases and one at 10M.
#   flock -x -w 3600 /tmp/isect-cpu.lock scripts/campaign-rates.sh build/release/bin/isect [CASES]
# Prints one line per run: primitive seed cases rate_M/s max_rss_MB output_MB.
# With --families first, one campaign per family of every primitive instead (seed 1, CASES cases,
# default 300000): primitive family rate_M/s checks_per_case.
#   flock -x -w 3600 /tmp/isect-cpu.lock scripts/campaign-rates.sh --families build/release/bin/isect
set -euo pipefail
per_family=0
if [ "${1:-}" = --families ]; then per_family=1; shift; fi
isect=${1:-isect}
cases=${2:-$([ $per_family = 1 ] && echo 300000 || echo 1000000)}
work=$(mktemp -d "${TMPDIR:-/tmp}/isect-rates-XXXXXX")
trap 'rm -rf "$work"' EXIT
field() { sed -n "s/.*\"$1\": \([0-9.e+]*\).*/\1/p" "$2" | head -1; }  # the top-level field (first)
if [ $per_family = 1 ]; then
  printf '%-9s %-9s %-9s %s\n' primitive family M_cases/s checks/case
  declare -A fams=([triangle]="random edge vertex far grazing sliver selfhit scale bits"
                   [box]="random parallel edge flat far bits"
                   [sphere]="random far grazing selfhit inside ground bits"
                   [patch]="random grazing edge planar far saddle bits")
  for p in triangle box sphere patch; do
    for f in ${fams[$p]}; do
      out=$work/$p-$f
      "$isect" fuzz "$p" --out "$out" --cases "$cases" --seed 1 --families "$f" -q
      printf '%-9s %-9s %-9.3f %.2f\n' "$p" "$f" "$(echo "$(field cases_per_second "$out/campaign.json") / 1000000" | bc -l)" \
        "$(echo "$(field checks "$out/campaign.json") / $(field cases "$out/campaign.json")" | bc -l)"
      rm -rf "$out"
    done
  done
  exit 0
fi
printf '%-9s %-4s %-9s %-9s %-11s %s\n' primitive seed cases M_cases/s max_rss_MB output_MB
run() {  # primitive seed cases
  local out=$work/$1-$2-$3
  /usr/bin/time -v "$isect" fuzz "$1" --out "$out" --cases "$3" --seed "$2" -q 2>"$out.time"
  local rate rss size
  rate=$(field cases_per_second "$out/campaign.json")
  rss=$(sed -n 's/.*Maximum resident set size (kbytes): \([0-9]*\)/\1/p' "$out.time")
  size=$(du -sk "$out" | cut -f1)
  printf '%-9s %-4s %-9s %-9.3f %-11.1f %.1f\n' "$1" "$2" "$3" "$(echo "$rate / 1000000" | bc -l)" \
    "$(echo "$rss / 1024" | bc -l)" "$(echo "$size / 1024" | bc -l)"
  rm -rf "$out"
}
for p in triangle box sphere patch; do
  for s in 1 2 3; do run "$p" "$s" "$cases"; done
  run "$p" 1 $((cases * 10))
done
