#!/usr/bin/env bash
# The malformed-input corpus: cooks the built-in sample, derives every case from it
# (make_cases.py), runs ppom-cook on each and checks that it fails cleanly: the expected exit
# code (2 load error, 3 unsupported, 1 usage), an "Error:" line matching the case's pattern (which
# names the offending file), no output file and no temporary left behind, no signal and no
# sanitizer report. Control cases (expected exit 0) must cook. Prints per class how many cases
# passed and ends with "N passed, M failed".
# Usage: run_corpus.sh PPOM_COOK
set -u
cook=$1
# Under AddressSanitizer (scripts/test.sh's build-asan) leaks are not checked in ppom-cook here:
# OpenImageIO 2.4's PNG reader leaks a std::string each time libpng longjmps out of a corrupt
# file, which is what many height-map cases are. Memory errors and undefined behaviour still count.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$cook" -o "$work/sample" >/dev/null || { echo "FAIL: the built-in sample does not cook"; echo "0 passed, 1 failed"; exit 1; }
# An OpenEXR height map for the EXR cases, when OpenImageIO's tools are installed.
command -v oiiotool >/dev/null && oiiotool "$work/sample/thin.png" --resize 16x16 -d half -o "$work/sample/thin.exr" >/dev/null 2>&1
python3 "$here/make_cases.py" "$work/sample" "$work/cases" >/dev/null || { echo "FAIL: make_cases.py"; echo "0 passed, 1 failed"; exit 1; }
mkdir -p "$work/out"

declare -A class_passed class_total
classes=()
passed=0 failed=0
while IFS=$'\t' read -r cls name input want regex args; do
  [ -n "${class_total[$cls]+x}" ] || { classes+=("$cls"); class_total[$cls]=0; class_passed[$cls]=0; }
  class_total[$cls]=$((class_total[$cls] + 1))
  out="$work/out/$cls-$name.glb"
  # shellcheck disable=SC2086  # ARGS are generated without spaces
  timeout 120 "$cook" -i "$input" -o "$out" $args >"$work/stdout" 2>"$work/stderr"
  rc=$?
  problem=""
  if grep -aEq "AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:" "$work/stderr"; then
    problem="sanitizer report"
  elif [ "$rc" -ge 124 ]; then
    problem="killed or timed out (exit $rc)"
  elif [ "$rc" != "$want" ]; then
    problem="exit $rc, expected $want"
  elif [ "$want" = 0 ]; then
    [ -s "$out" ] || problem="no output file"
  else
    if [ -e "$out" ]; then problem="output file left behind"
    elif ls "$work/out" | grep -q "^$cls-$name\.glb\.tmp"; then problem="temporary file left behind"
    elif ! grep -aq "^Error: " "$work/stderr"; then problem="no Error: line"
    elif ! grep -a "^Error: " "$work/stderr" | grep -aEq -- "$regex"; then problem="message does not match /$regex/"
    fi
  fi
  rm -f "$work/out/$cls-$name".glb*
  if [ -z "$problem" ]; then
    passed=$((passed + 1)); class_passed[$cls]=$((class_passed[$cls] + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $cls/$name: $problem"
    sed 's/^/    /' "$work/stderr" | head -n 5
  fi
done <"$work/cases/cases.tsv"

for cls in "${classes[@]}"; do
  printf '%-10s %3d/%-3d passed\n' "$cls" "${class_passed[$cls]}" "${class_total[$cls]}"
done
echo "$passed passed, $failed failed"
[ "$failed" = 0 ] && [ "$passed" -gt 0 ]
