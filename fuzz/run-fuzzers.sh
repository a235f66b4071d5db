#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time on the seeds from make-corpus.sh and fails on
# any crash, sanitizer report, timeout or out-of-memory. The reproducer of a finding is left in
# OUT_DIR/artifacts/ (replay: BIN_DIR/fuzz_TARGET FILE); units the run discovers go to
# OUT_DIR/corpus/TARGET, never into the seeds or the committed inputs (fuzz/corpus/TARGET, the
# campaign's minimized corpus, and fuzz/regressions/TARGET, which the runs start from too).
# Usage: fuzz/run-fuzzers.sh BIN_DIR SEED_DIR OUT_DIR [SECONDS_PER_TARGET=30]
set -u
bin=$1 seeds=$2 out=$3 seconds=${4:-30}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/artifacts"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
targets=(gltf heightmap cook load)
for target in "${targets[@]}"; do
  mkdir -p "$out/corpus/$target"
  options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
           -artifact_prefix="$out/artifacts/$target-")
  [ "$target" = heightmap ] || options+=(-dict="$here/gltf.dict")
  # fuzz_heightmap and fuzz_cook without LeakSanitizer: OpenImageIO 2.4's PNG reader leaks a
  # std::string each time libpng longjmps out of its read callback on a corrupt file
  # (third-party, not ppom's); memory errors and undefined behaviour still stop the run.
  leaks=1
  case $target in heightmap | cook) leaks=0 ;; esac
  log="$out/fuzz_$target.log"
  start=$(date +%s)
  ASAN_OPTIONS=detect_leaks=$leaks:allocator_may_return_null=0 \
    "$bin/fuzz_$target" "${options[@]}" "$out/corpus/$target" "$seeds/$target" \
    $(for kind in corpus regressions; do [ -d "$here/$kind/$target" ] && echo "$here/$kind/$target"; done) >"$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  if [ "$rc" = 0 ]; then
    echo "fuzz_$target: ${runs:-?} executions in $(( $(date +%s) - start )) s, no finding"
  else
    failed=$((failed + 1))
    echo "FAIL: fuzz_$target exited $rc after ${runs:-?} executions; reproducer(s):"
    ls "$out/artifacts/$target-"* 2>/dev/null | sed 's/^/    /'
    grep -E "ERROR|SUMMARY|runtime error|#[0-9]+ .* in ppom" "$log" | head -n 20 | sed 's/^/    /'
  fi
done
echo "$((${#targets[@]} - failed)) passed, $failed failed"
[ "$failed" = 0 ]
