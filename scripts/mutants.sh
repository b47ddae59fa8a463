#!/usr/bin/env bash
# Mutation testing: applies each mutant of scripts/mutants.list (one small deliberate bug: a margin
# halved, a comparison flipped, a fallback dropped...) to a private copy of the source tree, builds
# only the test target the mutant names, runs that whole test binary, and counts the mutant killed
# when the binary fails (the failing test cases are listed). Fails if any mutant survives, if a
# mutant's original text is not found exactly once (the list is stale), or if a mutant does not
# compile (it would test nothing). Prints a table: mutant, file:line, killed by which tests.
#   scripts/mutants.sh [-j N] [NAME-REGEX]     (a pre-release command; see docs/mutants.md)
# NAME-REGEX runs a subset. The scratch tree and build stay in build/mutants (the next run is
# incremental).
# List format: one mutant per line, fields separated by " @@ ":
#   name @@ file @@ original text @@ replacement text @@ test target
# The original must occur exactly once in the file; it is replaced literally (no regex).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=2
while getopts "j:" opt; do
  case $opt in
    j) jobs=$OPTARG ;;
    *) echo "usage: $0 [-j N] [NAME-REGEX]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
filter=${1:-}
list=scripts/mutants.list
[ -f "$list" ] || { echo "$list not found" >&2; exit 2; }
command -v python3 > /dev/null || { echo "python3 is needed" >&2; exit 2; }

work=build/mutants
src=$work/src
bld=$work/build
# A private copy of the tree as it is now (tracked and untracked files, not ignored ones), so that
# an interrupted run never leaves a mutant in the working tree. Only files whose content differs
# are written (with a new mtime, so that an interrupted mutant's objects are rebuilt); files the
# tree no longer has (moved or deleted since the last run) are removed from the copy.
mkdir -p "$src"
git ls-files -z --cached --others --exclude-standard | python3 -c '
import os, sys
dst = sys.argv[1]
files = [f for f in sys.stdin.buffer.read().decode().split("\0") if f and os.path.isfile(f)]
keep = set(files)
for d, _, names in os.walk(dst):
    for n in names:
        rel = os.path.relpath(os.path.join(d, n), dst)
        if rel not in keep:
            os.remove(os.path.join(d, n))
for f in files:
    data = open(f, "rb").read()
    out = os.path.join(dst, f)
    if os.path.isfile(out) and open(out, "rb").read() == data:
        continue
    os.makedirs(os.path.dirname(out), exist_ok=True)
    open(out, "wb").write(data)
    os.chmod(out, os.stat(f).st_mode)
' "$src"
if [ ! -f "$bld/build.ninja" ]; then
  cmake -S "$src" -B "$bld" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
    -DISECT_LIBFUZZER=OFF > "$work/configure.log" 2>&1 || { echo "configure failed: $work/configure.log" >&2; exit 2; }
fi

# Parse the list (python: literal fields, no shell quoting trouble) into NUL-separated records.
mapfile -d '' records < <(python3 - "$list" "$filter" << 'EOF'
import re, sys
path, flt = sys.argv[1], sys.argv[2]
out = []
for n, line in enumerate(open(path, encoding="utf-8"), 1):
    if not line.strip() or line.lstrip().startswith("#"):
        continue
    f = line.rstrip("\n").split(" @@ ")
    if len(f) != 5:
        sys.exit(f"{path}:{n}: expected 5 fields separated by ' @@ ', got {len(f)}")
    if flt and not re.search(flt, f[0]):
        continue
    out.extend(f)
sys.stdout.write("".join(x + "\0" for x in out))
EOF
)
count=$(( ${#records[@]} / 5 ))
[ "$count" -gt 0 ] || { echo "no mutants selected" >&2; exit 2; }

# Unmutated baseline: every target builds and passes, else the kills below would mean nothing.
targets=$(for ((i = 0; i < count; ++i)); do echo "${records[i * 5 + 4]}"; done | sort -u)
# test_fuzz's command-line tests run bin/isect (ISECT_BIN_DIR): it is built beside it, mutated too.
with_cli() { for t in "$@"; do echo "$t"; [ "$t" = test_fuzz ] && echo isect; done | sort -u; }
echo "baseline: building $(with_cli $targets | tr '\n' ' ')" >&2
cmake --build "$bld" -j "$jobs" --target $(with_cli $targets) > "$work/baseline-build.log" 2>&1 ||
  { echo "baseline build failed: $work/baseline-build.log" >&2; exit 2; }
for t in $targets; do
  "$bld/bin/$t" > "$work/baseline-$t.log" 2>&1 || { echo "baseline $t fails: $work/baseline-$t.log" >&2; exit 2; }
done

table=$work/table.md
printf '| mutant | file:line | killed by |\n|---|---|---|\n' > "$table"
survived=0
broken=0
for ((i = 0; i < count; ++i)); do
  name=${records[i * 5]} file=${records[i * 5 + 1]} orig=${records[i * 5 + 2]} repl=${records[i * 5 + 3]}
  target=${records[i * 5 + 4]}
  echo "[$((i + 1))/$count] $name" >&2
  # Apply: the original must be found exactly once; its line number goes into the table.
  line=$(python3 - "$src/$file" "$orig" "$repl" << 'EOF'
import sys
path, orig, repl = sys.argv[1], sys.argv[2], sys.argv[3]
text = open(path, encoding="utf-8").read()
n = text.count(orig)
if n != 1:
    print(f"found {n} times")
    sys.exit(1)
k = text.index(orig)
open(path + ".orig", "w", encoding="utf-8").write(text)
open(path, "w", encoding="utf-8").write(text.replace(orig, repl))
print(text.count("\n", 0, k) + 1)
EOF
) || { printf '| %s | %s | STALE: original %s |\n' "$name" "$file" "$line" >> "$table"; broken=$((broken + 1)); continue; }
  verdict=
  if ! cmake --build "$bld" -j "$jobs" --target $(with_cli "$target") > "$work/mutant-build.log" 2>&1; then
    verdict="BROKEN: does not compile"
    broken=$((broken + 1))
  else
    xml=$work/mutant.xml
    set +e
    timeout 600 "$bld/bin/$target" -r xml -o "$xml" > /dev/null 2>&1
    rc=$?
    set -e
    if [ "$rc" -eq 0 ]; then
      verdict="SURVIVED"
      survived=$((survived + 1))
    elif [ "$rc" -eq 124 ]; then
      verdict="killed: $target timed out (600 s)"
    else
      verdict=$(python3 - "$xml" "$target" << 'EOF'
import sys, xml.etree.ElementTree as ET
path, target = sys.argv[1], sys.argv[2]
try:
    root = ET.parse(path).getroot()
    failed = [tc.get("name") for tc in root.iter("TestCase")
              if (r := tc.find("OverallResult")) is not None and r.get("success") == "false"]
except Exception:
    failed = []
if not failed:
    print(f"killed: {target} crashed or failed outside a test case")
else:
    shown = "; ".join(f"`{n}`" for n in failed[:3])
    more = f" (+{len(failed) - 3} more)" if len(failed) > 3 else ""
    print(f"{target}: {shown}{more}")
EOF
)
    fi
  fi
  printf '| %s | %s:%s | %s |\n' "$name" "$file" "$line" "$verdict" >> "$table"
  mv "$src/$file.orig" "$src/$file"
  touch "$src/$file"  # newer than the mutant's objects, so that the next build recompiles them
done
# Leave the scratch build matching the tree (the last mutant's objects would otherwise linger).
cmake --build "$bld" -j "$jobs" --target $(with_cli $targets) > /dev/null 2>&1 || true
cat "$table"
echo
echo "$count mutants: $((count - survived - broken)) killed, $survived survived, $broken stale or broken"
[ "$survived" -eq 0 ] && [ "$broken" -eq 0 ]
