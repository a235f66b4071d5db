#!/usr/bin/env bash
# Two of issue 5's worst cases end to end through the command-line tools (the third, a camera inside
# the shell, is camera_inside_test.sh): ppom-cook's built-in sphere (radius 1, height scale 0.08)
#  - far from the origin: its node translated 1e3 and 1e4 units along x (translate_glb.py). The
#    renderer casts rays in mesh-local coordinates (the eye goes through the inverse node matrix), the
#    reference bakes the node matrix into its micro-mesh, so both meet float's step at 1e4 (1e-3,
#    1.2 % of the height scale). At 1e5 (not asserted) it measured 0.21, 0.165, 28.5 (columns below).
#  - twisted: the sphere's input normals tilted by up to 0.3 rad as a function of position
#    (tilt_normals.py) and cooked again, so neighbouring extrusion directions differ and every slab
#    is twisted.
# each rendered by ppom-render (GLSL and HLSL shaders) and ppom-reference from the orbit camera (which
# follows the scene), compared by ppom-compare. At the origin, untwisted, the same camera measured
# 0.027 mismatch per silhouette px, depth p95 0.019 height scales, PSNR 35.4.
# Usage: hard_cases_test.sh BIN_DIR
. "$(dirname "$0")/render_check.sh" "$1"
python3 "$here/translate_glb.py" "$work/sphere.glb" "$work/far1e3.glb" 1000,0,0
python3 "$here/translate_glb.py" "$work/sphere.glb" "$work/far1e4.glb" 10000,0,0
python3 "$here/tilt_normals.py" "$work/sphere.source.glb" "$work/twisted.source.glb" 0.3
"$bin/ppom-cook" -i "$work/twisted.source.glb" -o "$work/twisted.glb" --height "$work/bricks.png" \
  --height-scale 0.08 --height-offset -0.04
# asset | orbit yaw, pitch | bounds: mismatch per silhouette px, depth p95, PSNR; about twice the measured
# far1e3 0.029, 0.019, 35.3; far1e4 0.046, 0.025, 34.3 and 0.035, 0.026, 35.7; twisted 0.032, 0.023,
# 34.7 and 0.096, 0.023, 31.5
cases=("far1e3|30|20|0.06|0.04|32"
       "far1e4|30|20|0.1|0.05|31"
       "far1e4|80|5|0.08|0.05|32"
       "twisted|30|20|0.065|0.045|31"
       "twisted|30|60|0.2|0.045|28")
for c in "${cases[@]}"; do
  IFS='|' read -r asset yaw pitch maxMismatch maxDepth minPsnr <<<"$c"
  check_render "$asset, yaw $yaw pitch $pitch" "$work/$asset.glb" 10000 "$maxMismatch" "$maxDepth" "$minPsnr" \
    --orbit-yaw "$yaw" --orbit-pitch "$pitch" --size 256x256
done
[ $fail = 0 ] && echo "1 passed, 0 failed" || exit 1
