#!/bin/bash
# ppom-validate on the cooked sample (valid: exit 0, silent) and on a copy with four problems in one
# primitive (a short stream, a triangle and a neighbour link out of range, inverted height bounds):
# exit 2 and every problem named on stderr as "Error: FILE: ...". Then the usage and missing-file
# exit codes, the same classes as ppom-cook's, and --memory-budget.
# Usage: validate_test.sh PPOM_COOK PPOM_VALIDATE
set -u
cook=$1 validate=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { # description, condition (a command)
  if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi
}

"$cook" -o "$work/sample" >/dev/null 2>&1 || { echo "FAIL: ppom-cook could not cook the sample"; exit 1; }

"$validate" "$work/sample/sphere.glb" "$work/sample/cylinder.glb" "$work/sample/textured.glb" >"$work/out" 2>"$work/err"
rc=$?
check "valid sample: exit 0 (got $rc)" '[ $rc -eq 0 ]'
check "valid sample: nothing on stderr" '[ ! -s "$work/err" ]'

bad=$work/bad.glb
python3 "$here/corrupt_shell.py" "$work/sample/sphere.glb" "$bad" \
  "slabDiagonals.count=499" "prismTriangles[3]=0x00FFFFFF" "neighbors[36]=16001" "heightBounds[10]=65535" "heightBounds[11]=0" ||
  { echo "FAIL: corrupt_shell.py"; exit 1; }
"$validate" "$work/sample/sphere.glb" "$bad" >"$work/out" 2>"$work/err"
rc=$?
check "corrupted: exit 2 (got $rc)" '[ $rc -eq 2 ]'
for problem in "slabDiagonals count 499 differs from the prism count 500" \
               "prism triangle out of range at prism 3" \
               "neighbor link out of range at prism 12" \
               "height bounds with lo > hi at prism 5"; do
  check "corrupted: names '$problem'" 'grep -qF "Error: $bad: " "$work/err" && grep -F "Error: $bad: " "$work/err" | grep -qF "$problem"'
done
check "corrupted: every line is 'Error: FILE: problem'" '! grep -vF "Error: $bad: " "$work/err"'
check "corrupted: the valid file is not blamed" '! grep -qF "sphere.glb:" "$work/err"'
[ $fail -eq 0 ] || { echo "stderr was:"; cat "$work/err"; }

"$validate" >/dev/null 2>&1
rc=$?
check "no arguments: exit 1 (got $rc)" '[ $rc -eq 1 ]'
"$validate" "$work/missing.glb" 2>"$work/err"
rc=$?
check "missing file: exit 2 (got $rc)" '[ $rc -eq 2 ]'
check "missing file: named" 'grep -qF "Error: $work/missing.glb" "$work/err"'

# --memory-budget: the sphere decodes to about 0.75 MiB (its 512x512 map's chain); 0.5 MiB refuses it
# with the budget in the message, 1 MiB loads it.
"$validate" --memory-budget 0.5 "$work/sample/sphere.glb" 2>"$work/err"
rc=$?
check "over budget: exit 2 (got $rc)" '[ $rc -eq 2 ]'
check "over budget: named with the budget" 'grep -qF "Error: $work/sample/sphere.glb: " "$work/err" && grep -q "memory budget" "$work/err"'
"$validate" --memory-budget 1 "$work/sample/sphere.glb" 2>"$work/err"
rc=$?
check "within budget: exit 0 (got $rc)" '[ $rc -eq 0 ]'
"$validate" --memory-budget 0 "$work/sample/sphere.glb" 2>/dev/null
rc=$?
check "budget 0: usage error, exit 1 (got $rc)" '[ $rc -eq 1 ]'

# A material image that does not decode (issue 12: the loader decodes the images material slots
# use): the textured sample's GLB with its base colour image's bytes cut short.
python3 - "$work/sample/textured.glb" "$work/broken-image.glb" <<'PY' || { echo "FAIL: could not write broken-image.glb"; exit 1; }
import json, struct, sys
data = bytearray(open(sys.argv[1], "rb").read())
json_len = struct.unpack_from("<I", data, 12)[0]  # GLB: 12-byte header, then the JSON chunk, then BIN
doc = json.loads(data[20:20 + json_len])
view = doc["bufferViews"][doc["images"][0]["bufferView"]]
start = 20 + json_len + 8 + view.get("byteOffset", 0)
data[start + 16:start + view["byteLength"]] = bytes(view["byteLength"] - 16)  # keep the signature and IHDR length, zero the rest
open(sys.argv[2], "wb").write(data)
PY
"$validate" "$work/broken-image.glb" 2>"$work/err"
rc=$?
check "undecodable image: exit 2 (got $rc)" '[ $rc -eq 2 ]'
check "undecodable image: file and image named" 'grep -qF "Error: $work/broken-image.glb: images[0]" "$work/err" && grep -q "cannot be decoded" "$work/err"'

[ $fail -eq 0 ] && echo "PASS: ppom-validate"
exit $fail
