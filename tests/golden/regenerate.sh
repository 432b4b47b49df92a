#!/usr/bin/env bash
# Rewrites the golden transcripts (cases/*.out, *.err, *.status) from the built tmbs.
# Usage: tests/golden/regenerate.sh [build-dir] [case ...]   (default build/default, all cases)
# Review the diff (git diff tests/golden) before committing: the transcripts are the
# specification of the screens. menu_transcript_test then re-checks their numbers against
# the core library and the report's Table 5-2, and listing_test compares every case of the
# default menu with the compiled listing (tests/listing), so a wrong transcript cannot pass.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../../build/default}"
shift || true
tmbs="$build/tmbs"
[ -x "$tmbs" ] || { echo "regenerate.sh: no tmbs at $tmbs (build first)" >&2; exit 1; }
cases=("$@")
if [ ${#cases[@]} -eq 0 ]; then
  for input in "$here"/cases/*.in; do cases+=("$(basename "$input" .in)"); done
fi
for case_name in "${cases[@]}"; do
  cmake -DTMBS="$tmbs" -DCASE_DIR="$here/cases" -DCASE="$case_name" \
        -DWORK_DIR="$build/tests/golden/actual" -DUPDATE=ON -P "$here/run_golden.cmake"
done
