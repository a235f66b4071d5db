#!/usr/bin/env bash
# ppom-viewer under Xvfb (Mesa llvmpipe, GLX, OpenGL 4.5 core): scripted frames and a screenshot of
# the built-in sample and of a file given on the command line (positional or -i); exit codes for a missing file, a bad
# file, a bad --size and a context below OpenGL 4.5.
# Usage: viewer_test.sh PPOM_VIEWER [PPOM_COOK]   (PPOM_COOK cooks the file opened by name)
# Exits 77, a CTest skip, without xvfb-run or oiiotool.
set -u
viewer=$1
cook=${2:-}
for tool in xvfb-run oiiotool timeout; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed"; exit 77; }
done
work=$(mktemp -d)
# A viewer killed by `timeout` can leave its Xvfb behind (xvfb-run does not clean up when it is
# signalled), still holding whatever file descriptors the test inherited: end the X servers this
# test started (their auth files live under $work), by PID.
cleanup() {
  for pid in $(pgrep -f -- "-auth $work/" || true); do kill "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
# The viewer cooks the built-in sample into a temporary folder under TMPDIR: it must remove it.
export TMPDIR="$work/tmp"
mkdir "$TMPDIR"
passed=0 failed=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
run() {  # run EXPECTED_RC ARGS... ; stdout and stderr in $work/out, $work/err
  local want=$1; shift
  timeout 120 xvfb-run -a -s "-screen 0 1280x1024x24" "$viewer" "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  [ "$rc" = "$want" ] || { echo "  ppom-viewer $* exited $rc, expected $want"; cat "$work/err"; return 1; }
}
fails() {  # fails ARGS... ; non-zero exit and an Error: line on stderr
  local rc
  timeout 120 xvfb-run -a -s "-screen 0 1280x1024x24" "$viewer" "$@" >"$work/out" 2>"$work/err"
  rc=$?
  [ "$rc" != 0 ] && [ "$rc" != 124 ] && grep -q "^Error: " "$work/err" ||
    { echo "  ppom-viewer $* exited $rc"; cat "$work/err"; return 1; }
}
# not_constant PNG [CROP]: the image (or the crop WxH+X+Y of it) holds more than one colour.
not_constant() {
  local args=("$1")
  [ $# -gt 1 ] && args+=(--cut "$2")
  oiiotool "${args[@]}" --printstats 2>/dev/null | grep -q "Constant: No"
}
size_is() { oiiotool --info "$1" 2>/dev/null | grep -q " $2,"; }
counter() { sed -n "s/.*$1: \([0-9]*\).*/\1/p" "$work/out" | head -n 1; }
positive() { [ -n "$1" ] && [ "$1" -gt 0 ]; }
empty_dir() { [ -z "$(ls -A "$1")" ]; }
fails_without_gl45() { MESA_GL_VERSION_OVERRIDE=3.3 fails "$@"; }

# The built-in sample, cooked in-process: three frames, then the window as a PNG.
shot="$work/sample.png"
check "sample renders 3 frames" run 0 --frames 3 --screenshot "$shot" --size 640x480
check "screenshot written" test -s "$shot"
check "screenshot is 640x480" size_is "$shot" "640 x  480"
check "screenshot is not one colour" not_constant "$shot"
# The panel covers x < 340, the counters x > 370 down to y 180: this box holds only the sphere's
# right side and the background.
check "the scene is drawn outside the panel" not_constant "$shot" 250x200+345+200
check "frames reported" grep -q "^frames: 3" "$work/out"
check "prisms drawn" positive "$(counter "prisms drawn")"
check "shaded fragments" positive "$(counter "shaded fragments")"
check "march steps" positive "$(counter "march steps")"
check "no errors or warnings" bash -c "! grep -q -E '^(Error|Warning): ' '$work/err'"
check "temporary sample folder removed" empty_dir "$TMPDIR"

# A cooked file by name (the built-in sample's cylinder, cooked by ppom-cook).
if [ -n "$cook" ]; then
  if "$cook" -o "$work/cooked" >/dev/null 2>&1; then
    check "cylinder by name renders" run 0 "$work/cooked/cylinder.glb" --frames 2 --screenshot "$work/cylinder.png" --size 320x240
    check "cylinder screenshot is not one colour" not_constant "$work/cylinder.png"
    check "cylinder prisms drawn" positive "$(counter "prisms drawn")"
    positional_prisms=$(counter "prisms drawn")
    # -i FILE, like the other tools (the positional form above still works). The screenshots are
    # not compared: the panel shows timings.
    check "cylinder by -i renders" run 0 -i "$work/cooked/cylinder.glb" --frames 2 --screenshot "$work/cylinder-i.png" --size 320x240
    check "cylinder by -i screenshot is not one colour" not_constant "$work/cylinder-i.png"
    check "-i draws the prisms the positional file drew" test "$(counter "prisms drawn")" = "$positional_prisms"
    check "-i and a positional file together are a usage error" run 1 -i "$work/cooked/cylinder.glb" "$work/cooked/sphere.glb" --frames 1
  else
    check "ppom-cook writes the sample" false
  fi
fi
check "help" run 0 --help
check "help mentions the flags" bash -c "grep -q -- --frames '$work/out' && grep -q -- --screenshot '$work/out' && grep -q -- --size '$work/out'"

# Failures: non-zero exits with an Error: line.
check "missing file fails" fails "$work/missing.glb" --frames 1
check "missing file named" grep -q "missing.glb" "$work/err"
check "missing file by -i fails" fails -i "$work/missing-i.glb" --frames 1
check "missing file by -i named" grep -q "missing-i.glb" "$work/err"
check "help mentions -i" bash -c "'$viewer' --help | grep -q -- '-i,--input'"
echo "not a glTF" >"$work/junk.glb"
check "junk file fails" fails "$work/junk.glb" --frames 1
check "junk file named" grep -q "junk.glb" "$work/err"
check "bad --size is a usage error" run 1 --size 640 --frames 1
check "no OpenGL 4.5 fails" fails_without_gl45 --frames 1
check "no OpenGL 4.5 says so" grep -q "4.5" "$work/err"
check "temporary sample folder removed after a failure" empty_dir "$TMPDIR"

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
