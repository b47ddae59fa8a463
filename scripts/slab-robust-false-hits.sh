#!/usr/bin/env bash
# slab_robust's false hits and false misses, before and after a change of its widening
# (docs/bounds/box.md, "Measured"): the box campaign `isect fuzz box --cases N --seed 3` with each
# of two isect binaries, then the old binary's edge and far false hits (the findings' first 15
# columns are a case file) through `isect eval box` with both.
#   [METHOD=slab_robust_accurate] scripts/slab-robust-false-hits.sh OLD_ISECT [NEW_ISECT] [CASES]
# NEW_ISECT defaults to build/release/bin/isect, CASES to 1000000, METHOD to slab_robust (any
# conservative box method of the registry). Counts only (no timing), so a
# shared lock is enough: flock -s /tmp/isect-cpu.lock scripts/slab-robust-false-hits.sh ...
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 OLD_ISECT [NEW_ISECT] [CASES]" >&2; exit 2; }
old=$1
new=${2:-$(dirname "$0")/../build/release/bin/isect}
cases=${3:-1000000}
method=${METHOD:-slab_robust}
for b in "$old" "$new"; do [ -x "$b" ] || { echo "$b: not an executable" >&2; exit 2; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for which in old new; do
  bin=$old; [ $which = new ] && bin=$new
  "$bin" fuzz box --cases "$cases" --seed 3 --methods "$method" -q -o "$work/$which" > /dev/null
done
python3 - "$work" "$method" << 'EOF'
import csv, os, sys
work, method = sys.argv[1], sys.argv[2]
def counts(which):
    out = {}
    for r in csv.DictReader(open(os.path.join(work, which, "summary.csv"))):
        if r["method"] == method:
            out[(r["precision"], r["family"])] = (r["cases"], r["false_miss"], r["false_hit"])
    return out
old, new = counts("old"), counts("new")
print(f"campaign: {method}, false misses and false hits, old / new")
print("| precision | family | cases | false misses old / new | false hits old / new |")
print("|---|---|--:|--:|--:|")
for k in sorted(old):
    c, fm0, fh0 = old[k]
    _, fm1, fh1 = new[k]
    print(f"| {k[0]} | {k[1]} | {c} | {fm0} / {fm1} | {fh0} / {fh1} |")
# The old binary's f32 false hits on the edge and far families, as a case file.
cols = "id,ox,oy,oz,dx,dy,dz,tmin,tmax,minx,miny,minz,maxx,maxy,maxz".split(",")
seen = set()
with open(os.path.join(work, "false_hits.csv"), "w") as f:
    f.write(",".join(cols) + "\n")
    for r in csv.DictReader(open(os.path.join(work, "old", "findings", f"{method}-f32.csv"))):
        if r["kind"] == "false_hit" and r["id"].rstrip("0123456789") in ("edge", "far") and r["id"] not in seen:
            seen.add(r["id"])
            f.write(",".join(r[c] for c in cols) + "\n")
EOF
for which in old new; do
  bin=$old; [ $which = new ] && bin=$new
  "$bin" eval box -i "$work/false_hits.csv" --methods "$method",exact --precision f32 > "$work/eval-$which.csv"
done
python3 - "$work" "$method" << 'EOF'
import csv, os, sys
work, method = sys.argv[1], sys.argv[2]
print()
print(f"eval: the old binary's edge and far f32 false hits through `isect eval box --methods {method},exact --precision f32`")
for which in ("old", "new"):
    rows = list(csv.DictReader(open(os.path.join(work, f"eval-{which}.csv"))))
    exact = {r["id"]: r["hit"] == "1" for r in rows if r["method"] == "exact"}
    got = {r["id"]: r["hit"] == "1" for r in rows if r["method"] == method}
    fh = sum(g and not exact[i] for i, g in got.items())
    fm = sum(exact[i] and not g for i, g in got.items())
    print(f"{which}: {len(got)} cases, {fh} false hits, {fm} false misses")
EOF
