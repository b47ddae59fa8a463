#!/usr/bin/env bash
# Builds scripts/generator-dump.cpp with fuzz/src/generators.cpp under several compilers and
# optimisation levels (the project's floating-point flags: -ffp-contract=off -fno-fast-math, and
# for g++ the root CMakeLists.txt's -fno-tree-slp-vectorize) and checks that every build writes
# the same bits for the first N cases of every family: the generated cases depend on (seed,
# index, family, revision) only, not on the compiler, the optimiser, the CPU flags or libm.
#   scripts/generator-portability.sh [N]      (default 20000; needs g++ and clang++)
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-20000}
work=$(mktemp -d "${TMPDIR:-/tmp}/isect-genport-XXXXXX")
trap 'rm -rf "$work"' EXIT
srcs="scripts/generator-dump.cpp fuzz/src/generators.cpp"
inc="-Ifuzz/include -Iintersect/include -Iio/include"
ref="" status=0
for cc in g++ clang++; do
  command -v $cc > /dev/null || { echo "$cc: not found, skipped"; continue; }
  extra=""; [ $cc = g++ ] && extra=-fno-tree-slp-vectorize
  for opt in -O0 -O2 "-O3 -march=native"; do
    $cc -std=c++20 $opt -DNDEBUG -ffp-contract=off -fno-fast-math $extra $inc $srcs -o "$work/dump"
    sum=$("$work/dump" "$n" | sha256sum | cut -c1-16)
    printf '%-8s %-18s %s\n' "$cc" "$opt" "$sum"
    if [ -z "$ref" ]; then ref=$sum; elif [ "$sum" != "$ref" ]; then status=1; fi
  done
done
[ $status = 0 ] && echo "SAME: $n cases per family" || echo "DIFFERENT"
exit $status
