#!/usr/bin/env bash
# A camera inside the prism shell, end to end through the command-line tools (issue 5): the
# built-in sphere cooked by ppom-cook, rendered by ppom-render (GLSL and HLSL shaders) and by
# ppom-reference from eyes 1.006 and 1.01 from the centre (the shell spans 0.96 .. 1.04), compared
# by ppom-compare. Bounds about twice the measured figures. Looking down, the surface under the
# camera lies in the camera's own prism: without the renderer's inside pass that view measured
# 31,836 mismatched pixels of 65,536 and PSNR 10.8 dB. The reference is tessellated at 0.25 texels
# per edge: on the oblique view's grazing horizon the default 1 texel per edge is itself 0.77
# mismatched pixels per silhouette pixel from the 0.25 one, more than the exact hit (0.24).
# Also: --near must lie below --far.
# Usage: camera_inside_test.sh BIN_DIR
. "$(dirname "$0")/render_check.sh" "$1"
reference_args="--texels-per-edge 0.25"
# name | eye | target | field of view | bounds: mismatch per silhouette px, depth p95, PSNR (measured with the
# exact hit: 0, 0.0054, 55.9 down; 0.238, 0.0013, 33.5 oblique)
views=("down|0.60607,0.70708,0.39092|0.59006,0.68007,0.39834|60|0.1|0.012|50"
       "oblique|0.3,0.955,0.1|1,0.5,1|40|0.5|0.005|30")
for view in "${views[@]}"; do
  IFS='|' read -r name eye target fov maxMismatch maxDepth minPsnr <<<"$view"
  check_render "camera inside the shell, $name" "$work/sphere.glb" 30000 "$maxMismatch" "$maxDepth" "$minPsnr" \
    --eye "$eye" --target "$target" --fov "$fov" --near 0.001 --far 10 --size 256x256
done
if "$bin/ppom-render" -i "$work/sphere.glb" -o "$work/x.png" --near 5 --far 1 2>"$work/err"; then
  echo "FAIL: --near 5 --far 1 was accepted"; fail=1
fi
grep -q "near 5 must be below --far 1" "$work/err" || { echo "FAIL: no clear message for --near >= --far"; fail=1; }
[ $fail = 0 ] && echo "1 passed, 0 failed" || exit 1
