#!/usr/bin/env bash
# Open shells, built from numbers (tests/cli/open_cases.py), against ppom-reference's micro-mesh at a
# quarter texel per edge (at one texel its piecewise-linear surface misses ridges of a texel and
# rounds the bilinear surface's grazing outlines by a pixel):
# - a flat 16x16-quad patch seen across each of its four open edges at 2, 5 and 10 degrees above its
#   plane, with an outward map (noise, heights 0 to 0.08) and a mid-level one (bricks, -0.04 to 0.04);
# - an open tube with 1-texel ridge rings (lines map, outward 0.05) seen from the side, and through
#   its rim from above, where the rings' front sides are seen through the back of the far wall.
# What is right: a single-sided surface. A ray passing under a displaced open edge, or through the
# back of the surface, sees nothing of it until it meets its front side further on.
# Measured, 256x256, llvmpipe, mismatched px per silhouette px, before the open shell's inner side
# and the search on from behind the surface (ppom_hull.h, ppom_fragment.h) -> after:
#   against ppom-reference at one texel per edge (the issue's figures; that reference is itself 0.1 to
#   0.4 off on these views):
#     noise 3 deg across +z 1.570 -> 0.163, brick 3 deg across +x 4.064 -> 0.239,
#     noise 8 deg across +z 1.704 -> 0.140, brick 8 deg across +x 3.519 -> 0.413;
#   against the quarter-texel reference used here (an eighth of a texel agrees with it to 0.000):
#     patch, noise: 0.004 to 0.029 over the 12 views; bricks: 0.000 to 0.003;
#     tube through the rim 1.204 (inner side drawn, no search from behind) -> 0.006; from the side 0.000.
# Bounds: what llvmpipe measures plus a margin; the figures per view are printed.
# Usage: open_edge_test.sh BIN_DIR
. "$(dirname "$0")/render_check.sh" "$1"
python3 "$here/open_cases.py" "$work/open"
reference_args="--texels-per-edge 0.25"
"$bin/ppom-cook" -i "$work/open/patch.glb" -o "$work/noise.glb" --height "$work/open/noise.png" --height-scale 0.08 2>/dev/null
"$bin/ppom-cook" -i "$work/open/patch.glb" -o "$work/brick.glb" --height "$work/open/brick.png" --height-scale 0.08 \
  --height-offset -0.04 2>/dev/null
"$bin/ppom-cook" -i "$work/open/cylinder.glb" -o "$work/tube.glb" --height "$work/open/lines.png" --height-scale 0.05 2>/dev/null
view=(--target 0,0,0 --near 0.05 --far 5 --size 256x256)
# eye DIRECTION DEGREES: 1.6 from the patch's centre across the edge in DIRECTION (+x, -x, +z, -z),
# DEGREES above the plane, 0.15 to the side.
eye() {
  python3 -c "
import math, sys
axis, deg = sys.argv[1], math.radians(float(sys.argv[2]))
h, v = 1.6 * math.cos(deg), 1.6 * math.sin(deg)
s = -1.0 if axis[0] == '-' else 1.0
x, z = (s * h, 0.15) if axis[1] == 'x' else (0.15, s * h)
print('%.5f,%.5f,%.5f' % (x, v, z))" "$1" "$2"
}
# map: mismatch bound, depth p95 bound (height scales), PSNR bound
declare -A bounds=([noise]="0.04 0.05 27" [brick]="0.01 0.02 38")
for map in noise brick; do
  read -r max_mismatch max_depth min_psnr <<<"${bounds[$map]}"
  for axis in +x -x +z -z; do
    for deg in 2 5 10; do
      check_render "patch $map across $axis at $deg deg" "$work/$map.glb" 2000 "$max_mismatch" "$max_depth" "$min_psnr" \
        --eye "$(eye $axis $deg)" "${view[@]}"
    done
  done
done
height_scale=0.05
check_render "tube from the side" "$work/tube.glb" 30000 0.01 0.01 55 --eye 2.6,0.8,0.0 --target 0,0,0 --near 0.05 --far 8 --size 256x256
check_render "tube through the rim" "$work/tube.glb" 15000 0.025 0.01 31 --eye 1.2,2.4,0.0 --target 0,0,0 --near 0.05 --far 8 --size 256x256
check_render "tube from above the side" "$work/tube.glb" 30000 0.01 0.01 50 --eye 2.3,1.5,0.6 --target 0,0,0 --near 0.05 --far 8 --size 256x256
[ $fail = 0 ] && echo "1 passed, 0 failed" || exit 1
