#!/usr/bin/env bash
# A longer fuzzing campaign, outside CI (docs/fuzzing.md gives its figures): each target for its
# own time, two at a time (the machine's two cores), then the corpus each run grew is minimized
# (libFuzzer -merge=1) into OUT_DIR/merged/TARGET, to be reviewed and committed as fuzz/corpus/TARGET.
# Prints per target: executions, executions per second, coverage (libFuzzer's cov/ft), corpus
# size, peak RSS and findings (reproducers in OUT_DIR/artifacts).
# Usage: fuzz/campaign.sh BIN_DIR SEED_DIR OUT_DIR TARGET=SECONDS...   e.g. cook=1500 gltf=150
set -u
bin=$1 seeds=$2 out=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/artifacts"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

run() {  # TARGET SECONDS
  local target=$1 seconds=$2 options=()
  mkdir -p "$out/corpus/$target"
  [ "$target" = heightmap ] || options+=(-dict="$here/gltf.dict")
  [ "$target" = cook ] && options+=(-max_len=32768)  # the sphere-sized seeds whole; larger ones cut
  local leaks=1
  case $target in heightmap | cook) leaks=0 ;; esac  # OpenImageIO's PNG leak (run-fuzzers.sh)
  ASAN_OPTIONS=detect_leaks=$leaks:allocator_may_return_null=0 "$bin/fuzz_$target" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$out/artifacts/$target-" "${options[@]}" \
    "$out/corpus/$target" "$seeds/$target" \
    $(for kind in corpus regressions; do [ -d "$here/$kind/$target" ] && echo "$here/$kind/$target"; done) \
    >"$out/$target.log" 2>&1
  echo "$target exit $?" >>"$out/exits"
}

# Longest first, two at a time.
pending=$(for spec in "$@"; do echo "${spec#*=} ${spec%%=*}"; done | sort -rn)
while read -r seconds target; do
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
  run "$target" "$seconds" &
done <<<"$pending"
wait

printf "%-10s %10s %8s %6s %7s %8s %8s %s\n" target executions exec/s cov ft corpus peak_rss findings
for spec in "$@"; do
  target=${spec%%=*}
  log="$out/$target.log"
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -n 1)
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -n 1)
  cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' <<<"$last") ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  findings=$(ls "$out/artifacts/$target-"* 2>/dev/null | wc -l)
  mkdir -p "$out/merged/$target"
  ASAN_OPTIONS=detect_leaks=0 "$bin/fuzz_$target" -merge=1 "$out/merged/$target" "$out/corpus/$target" "$seeds/$target" \
    >"$out/$target.merge.log" 2>&1
  printf "%-10s %10s %8s %6s %7s %8s %7sM %s\n" "$target" "${runs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" \
    "$(ls "$out/merged/$target" | wc -l)" "${rss:-?}" "$findings"
done
