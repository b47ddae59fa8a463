#!/usr/bin/env bash
# ctest: runs .clusterfuzzlite/build.sh as the service would (SRC, WORK, OUT, CXX, CXXFLAGS,
# LIB_FUZZING_ENGINE set; clang with ASan + UBSan and libFuzzer), for the case-file target only
# (the whole set builds the oracle and the renderer instrumented: minutes), then runs the fuzzer it
# built over its seed corpus zip for a few hundred inputs.
set -euo pipefail
src=$1
clang=$(command -v clang++ || command -v clang++-14 || true)
[ -n "$clang" ] || { echo "clang++ is not installed (scripts/deps.sh installs it)" >&2; exit 1; }
work=$(mktemp -d "${TMPDIR:-/tmp}/isect-ossfuzz-XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/src" "$work/out" "$work/work"
ln -s "$(cd "$src" && pwd)" "$work/src/isect"
SRC=$work/src WORK=$work/work OUT=$work/out CXX=$clang \
  CXXFLAGS="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined -fsanitize=fuzzer-no-link" \
  LIB_FUZZING_ENGINE="-fsanitize=fuzzer,address,undefined" ISECT_FUZZ_TARGETS=casefile \
  bash "$src/.clusterfuzzlite/build.sh" > "$work/build.log" 2>&1 || { tail -30 "$work/build.log" >&2; exit 1; }
test -x "$work/out/fuzz_casefile"
mkdir "$work/corpus"
(cd "$work/corpus" && unzip -q "$work/out/fuzz_casefile_seed_corpus.zip")
test -n "$(ls "$work/corpus")"
"$work/out/fuzz_casefile" -runs=500 -seed=1 -rss_limit_mb=1024 "$work/corpus" 2> "$work/run.log" ||
  { tail -30 "$work/run.log" >&2; exit 1; }
grep -q "Done 500 runs" "$work/run.log"
echo "build.sh built fuzz_casefile with libFuzzer + ASan/UBSan; 500 runs over its seed corpus: no crash"
