#!/usr/bin/env bash
# Runs each libFuzzer target of build/fuzz for a bounded time on a copy of its seed corpus
# (fuzz/corpus/<target>/ is never modified). Any crash, timeout, leak, out-of-memory or
# sanitizer report makes the target exit non-zero, and then this script fails after running
# the others; the reproducer is left in build/fuzz/artifacts/.
# -max_len (64 KiB) is far above what reaches the configuration's depth limits: the TMBS file
# with a key of config::kMaxKeyParts (64) parts, or arrays nested 256 deep as toml++ allows,
# is about 2.5 KB (seeds deep_key_64, deep_key_65, deep_arrays_256 in fuzz/corpus/fuzz_config/).
# Usage: fuzz/run.sh [seconds per target, default 30]
set -uo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
build=build/fuzz
targets=(fuzz_list_directed fuzz_menu fuzz_csv_reader fuzz_config fuzz_batch fuzz_options)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
mkdir -p "$build/artifacts"
failed=()
for target in "${targets[@]}"; do
  work="$build/corpus/$target"
  rm -rf "$work"
  mkdir -p "$work"
  cp fuzz/corpus/"$target"/* "$work"/
  echo "fuzz: $target for ${seconds} s"
  if ! "$build/fuzz/$target" "$work" -max_total_time="$seconds" -timeout=5 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$target-" >"$build/$target.log" 2>&1; then
    failed+=("$target")
    tail -n 60 "$build/$target.log"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" \
    "$build/$target.log" | sed "s/^/fuzz: $target: /"
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (reproducers in $build/artifacts/)" >&2
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets ran ${seconds} s each without a crash or a failed check"
