#!/bin/bash -eu
# ClusterFuzzLite / OSS-Fuzz build of isect's libFuzzer targets (fuzz/targets/). Runs in the
# base-builder image with the service's variables: SRC (the checkout is $SRC/isect), WORK, OUT, CXX,
# CXXFLAGS (the sanitizer and -fsanitize=fuzzer-no-link instrumentation), LIB_FUZZING_ENGINE.
# Writes $OUT/fuzz_<target> and $OUT/fuzz_<target>_seed_corpus.zip for every target.
# ISECT_FUZZ_TARGETS (default: all) limits the targets built, e.g. "casefile" (the ctest that runs
# this script locally builds one).
targets=${ISECT_FUZZ_TARGETS:-"triangle box sphere patch casefile scene_toml scene_nff scene_obj"}
render=OFF
for t in $targets; do case $t in scene_*) render=ON ;; esac; done
cmake -S "$SRC/isect" -B "$WORK/isect-build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$CXXFLAGS" -DISECT_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" \
  -DISECT_LIBFUZZER=OFF -DISECT_BUILD_TESTS=OFF -DISECT_BUILD_BENCH=OFF -DISECT_BUILD_RENDER=$render
names=()
for t in $targets; do names+=("fuzz_$t"); done
cmake --build "$WORK/isect-build" --target "${names[@]}"
for t in $targets; do
  cp "$WORK/isect-build/bin/fuzz_$t" "$OUT/"
  rm -f "$OUT/fuzz_${t}_seed_corpus.zip"
  (cd "$SRC/isect/fuzz/corpus/$t" && zip -q -r "$OUT/fuzz_${t}_seed_corpus.zip" .)
done
