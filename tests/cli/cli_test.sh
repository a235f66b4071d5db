#!/usr/bin/env bash
# Command-line behaviour of ppom-cook: exit codes by class, Error: lines naming the file, --help
# covering every flag, quiet by default, -v statistics, no partial output, -o without -i, the -r
# report of a failed cook.
# Usage: cli_test.sh PPOM_COOK SOURCE_DIR
set -u
cook=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
run() {  # run EXPECTED_RC ARGS... ; leaves stdout/stderr in $work/out, $work/err
  local want=$1; shift
  "$cook" "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  [ "$rc" = "$want" ] || { echo "  ppom-cook $* exited $rc, expected $want"; cat "$work/err"; return 1; }
}

# Built-in sample, quiet by default.
check "sample cooks" run 0 -o "$work/sample"
check "quiet by default" test ! -s "$work/out"
check "sample files" test -f "$work/sample/sphere.glb" -a -f "$work/sample/cylinder.glb"
check "verbose statistics" run 0 -v -o "$work/sample2"
check "input: lines" grep -q "^input: .* triangles" "$work/out"
check "output: lines" grep -q "^output: .* prisms" "$work/out"
check "bytes per prism" grep -q "21 bytes/prism" "$work/out"

in="$work/sample/sphere.source.glb" height="$work/sample/bricks.png"
check "cook a file" run 0 -i "$in" -o "$work/a.glb" --height "$height" --height-scale 0.1 -r "$work/r.json" --depfile "$work/a.d"
check "report written" grep -q '"prisms": 500' "$work/r.json"
check "depfile written" grep -q "bricks.png" "$work/a.d"

# --help documents every flag the parser knows.
check "help" run 0 --help
for flag in --input --output --height --height-scale --height-offset --height-channel --wrap --wrap-s --wrap-t \
            --no-uv-inherit --flat-tolerance --weld-tolerance --skip-degenerate --strict --embed --draco --allow-external-uris --memory-budget \
            --threads --verbose --report --depfile; do
  check "help mentions $flag" grep -q -- "$flag" "$work/out"
done

# Usage errors (exit 1) are refused before any work.
check "no output" run 1 -i "$in" --height "$height"
check "bad wrap" run 1 -i "$in" -o "$work/b.glb" --height "$height" --wrap sideways
check "embed with glb" run 1 -i "$in" -o "$work/b.glb" --height "$height" --embed
check "no height" run 1 -i "$in" -o "$work/b.glb"
check "bad extension" run 1 -i "$in" -o "$work/b.obj" --height "$height"
check "unknown flag" run 1 --frobnicate
check "negative weld tolerance" run 1 -i "$in" -o "$work/b.glb" --height "$height" --weld-tolerance -1e-6
check "no output written" test ! -e "$work/b.glb"

# Load errors (exit 2) name the file.
check "missing input" run 2 -i "$work/nope.glb" -o "$work/c.glb" --height "$height"
check "error names file" grep -q "^Error: .*nope.glb" "$work/err"
echo "not a gltf" >"$work/bad.gltf"
check "malformed input" run 2 -i "$work/bad.gltf" -o "$work/c.glb" --height "$height"
check "error names malformed file" grep -q "^Error: .*bad.gltf" "$work/err"
check "missing height map" run 2 -i "$in" -o "$work/c.glb" --height "$work/none.png"
check "error names height map" grep -q "^Error: .*none.png" "$work/err"
check "no partial output" test ! -e "$work/c.glb"
check "no temporaries" bash -c "! ls '$work' | grep -q tmp"

# Unsupported (exit 3): cooking a cooked file.
check "already cooked" run 3 -i "$work/a.glb" -o "$work/d.glb" --height "$height"

# Without -i, -o is the sample's folder: a glTF file name (or an existing file) there is a
# forgotten -i, refused as a usage error before anything is created.
check "-o x.glb without -i" run 1 -o "$work/x.glb"
check "-o x.glb error names it" grep -q "^Error: .*x.glb" "$work/err"
check "no x.glb file or folder" test ! -e "$work/x.glb"
check "-o x.GLTF without -i" run 1 -o "$work/x.GLTF"
check "no x.GLTF file or folder" test ! -e "$work/x.GLTF"
echo "a file" >"$work/plain"
check "-o FILE without -i" run 1 -o "$work/plain"
check "the file is left alone" grep -q "a file" "$work/plain"

# A failed cook still writes its -r report, with the failure's status and message.
report_says() {  # report_says FILE STATUS TEXT: the report holds that status and TEXT in its message
  python3 - "$@" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
sys.exit(0 if report.get("status") == int(sys.argv[2]) and sys.argv[3] in report.get("message", "") else 1)
PY
}
check "load failure with -r" run 2 -i "$in" -o "$work/e.glb" --height "$work/none.png" -r "$work/load.json"
check "load failure report" report_says "$work/load.json" 2 none.png
check "no output beside the report" test ! -e "$work/e.glb"
check "unsupported with -r" run 3 -i "$work/a.glb" -o "$work/e.glb" --height "$height" -r "$work/unsupported.json"
check "unsupported report" report_says "$work/unsupported.json" 3 "already cooked"
check "write failure with -r" run 4 -i "$in" -o "$work/missing-dir/e.glb" --height "$height" -r "$work/write.json"
check "write failure report" report_says "$work/write.json" 4 "missing-dir/e.glb"
check "a successful report has no message" python3 -c \
  'import json, sys; r = json.load(open(sys.argv[1])); sys.exit(0 if r["status"] == 0 and "message" not in r else 1)' "$work/r.json"
check "no report temporaries" bash -c "! ls '$work' | grep -q tmp"

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
