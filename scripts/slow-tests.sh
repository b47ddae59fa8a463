#!/usr/bin/env bash
# The tests that ctest does not run (hidden with the tag [.slow]: each one's name says why), run
# before a release beside scripts/mutants.sh. Needs the release build.
#   scripts/slow-tests.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/release/bin
status=0
for t in "$bin"/test_*; do
  [ -x "$t" ] || continue
  # Only the binaries that have such tests (Catch2 lists the hidden ones when asked by tag).
  names=$("$t" --list-test-names-only "[.slow]" 2> /dev/null || true)
  if [ -n "$names" ]; then
    echo "== $(basename "$t") [.slow]"
    "$t" "[.slow]" || status=1
  fi
done
exit $status
