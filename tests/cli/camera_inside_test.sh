#!/usr/bin/env bash
# A camera inside the prism shell, end to end through the command-line tools (issue 5): the
# built-in sphere cooked by ppom-cook, rendered by ppom-render (GLSL and HLSL shaders) and by
# ppom-reference from eyes 1.006 and 1.01 from the centre (the shell spans 0.96 .. 1.04), compared
# by ppom-compare. Bounds about twice the measured figures. Looking down, the surface under the
# camera lies in the camera's own prism: without the renderer's inside pass that view measured
# 31,836 mismatched pixels of 65,536 and PSNR 10.8 dB. Also: --near must lie below --far.
# Usage: camera_inside_test.sh BIN_DIR
set -eu
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
"$bin/ppom-cook" -o "$work"
# name | eye | target | field of view | bounds: mismatch per silhouette px, depth p95, PSNR (measured: 0, 0.0112,
# 41.4 down; 0.368, 0.0082, 30.4 oblique)
views=("down|0.60607,0.70708,0.39092|0.59006,0.68007,0.39834|60|0.1|0.025|36"
       "oblique|0.3,0.955,0.1|1,0.5,1|40|0.75|0.02|27")
for view in "${views[@]}"; do
  IFS='|' read -r name eye target fov maxMismatch maxDepth minPsnr <<<"$view"
  camera=(--eye "$eye" --target "$target" --fov "$fov" --near 0.001 --far 10 --size 256x256)
  "$bin/ppom-render" -i "$work/sphere.glb" -o "$work/ppom.png" --depth "$work/ppom.exr" "${camera[@]}" >/dev/null
  "$bin/ppom-render" -i "$work/sphere.glb" -o "$work/hlsl.png" "${camera[@]}" --hlsl >/dev/null
  "$bin/ppom-reference" -i "$work/sphere.glb" -o "$work/ref.png" --depth "$work/ref.exr" "${camera[@]}" >/dev/null
  json=$("$bin/ppom-compare" --reference "$work/ref.png" --reference-depth "$work/ref.exr" --test "$work/ppom.png" \
    --test-depth "$work/ppom.exr" --height-scale 0.08 --json)
  echo "camera inside the shell, $name: $json"
  python3 "$here/judge_render.py" "$json" 30000 "$maxMismatch" "$maxDepth" "$minPsnr" || fail=1
  cmp -s "$work/ppom.png" "$work/hlsl.png" || { echo "FAIL: $name: the HLSL shaders render it differently"; fail=1; }
done
if "$bin/ppom-render" -i "$work/sphere.glb" -o "$work/x.png" --near 5 --far 1 2>"$work/err"; then
  echo "FAIL: --near 5 --far 1 was accepted"; fail=1
fi
grep -q "near 5 must be below --far 1" "$work/err" || { echo "FAIL: no clear message for --near >= --far"; fail=1; }
[ $fail = 0 ] && echo "1 passed, 0 failed" || exit 1
