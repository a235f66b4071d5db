#!/usr/bin/env bash
# Issue 21 items 3, 4 and 5 (poles): both poles of two 44x22 UV spheres with the step height map (repeat
# wrap), tests/cli/pole_cases.py: "exact" (poles and seam column exact copies) and "double" (computed in
# double, stored in float: the south pole on a circle of radius 1e-16, the seam column 1e-16 off
# column 0). Cooked, then rendered from above each pole from two sides by ppom-render (GLSL, HLSL) and
# ppom-reference, compared by ppom-compare (render_check.sh).
#
# The seam crack next to the pole, two causes:
# - With bit-equal welding only, the double sphere's seam was 44 boundary edges, and the shell has no
#   walls across a boundary: the wall of the map's u = 0/1 step was missing and the background showed
#   through along the seam. Fixed by the tolerance weld (ppom-cook --weld-tolerance, default 1e-6).
# - The fan's pole corners carry one u per slice, so neighbouring pole prisms sample the map along their
#   shared edge at different u and the surface steps there (most at the u = 0/1 seam). The walk lost a
#   ray that left one prism below the neighbour's range (pinholes next to the pole); it now meets the
#   neighbour's wall (ppom_fragment.h, Walk.RaysUnderANeighboursSurfaceAtAPoleFanMeetItsWall).
# Measured, 256x256, llvmpipe, mismatched px per silhouette px: before (exact weld, old walk) -> weld
# -> weld and walk:
#   double north, eye z -0.4:  0.2305 (207 px, 198 only in the reference, along the seam) -> 0.0145 -> 0.0111
#   double south, eye z +0.4:  0.0189 -> 0.0078 -> 0.0078
#   double south, eye z -0.4:  0.0203 -> 0.0102 -> 0.0068
#   north, eye z +0.4:         0.0293 -> 0.0293 -> 0.0293 (the limb's step edges; no seam wall in view)
# The exact sphere measures as the double one does with the weld (its PSNR is higher). Those figures
# are against the uniform micro-mesh at 1 texel, which cut the step's corners. Against the texel-grid
# truth at 0.25 texels (reference_args below), every view measures 0 or 1 mismatched px (at most 0.0011
# per silhouette px), depth p95 at most 0.0007, PSNR 41.8 (north z-) to 99. Bounds: about 4x the
# mismatch (5 px), 3x the depth, PSNR 3 to 10 dB below.
reference_args="--texels-per-edge 0.25"
# Usage: pole_seam_test.sh BIN_DIR
. "$(dirname "$0")/render_check.sh" "$1"
python3 "$here/pole_cases.py" "$work/poles"
cook() {  # cook NAME OUT [ARGS...]
  local name=$1 out=$2
  shift 2
  "$bin/ppom-cook" -i "$work/poles/$name.glb" -o "$out" --height "$work/poles/height.png" --height-scale "$height_scale" \
    --height-offset -0.04 "$@"
}
cook double_sphere "$work/double-exact-weld.glb" --weld-tolerance 0 -r "$work/double-exact-weld.json" 2>/dev/null
cook double_sphere "$work/double.glb" -j 1 -r "$work/double.json" 2>/dev/null
cook double_sphere "$work/double-j2.glb" -j 2 2>/dev/null
cook exact_sphere "$work/exact.glb" -r "$work/exact.json" 2>/dev/null
cmp -s "$work/double.glb" "$work/double-j2.glb" || { echo "FAIL: double sphere: -j 1 and -j 2 differ"; fail=1; }
python3 - "$work" <<'PY' || fail=1
import json, os, sys
work = sys.argv[1]
def report(name):
    return json.load(open(os.path.join(work, name + ".json")))
bad = []
def expect(name, weld, prisms, degenerate, boundary, sliver_warning):
    r = report(name)
    got = (r["weldTolerance"], r["prisms"], r["degenerateTriangles"], r["boundaryEdges"], r["nonManifoldEdges"],
           any("sliver" in w for w in r["warnings"]))
    want = (weld, prisms, degenerate, boundary, 0, sliver_warning)
    print("%s: weld tolerance, prisms, degenerate, boundary, non-manifold edges, sliver warning: %s" % (name, got))
    if got != want:
        bad.append("%s: expected %s" % (name, want))
# Issue 21's figures under the exact weld: 44 slivers kept as prisms, 88 boundary edges (pole and seam).
expect("double-exact-weld", 0.0, 1892, 44, 88, True)
expect("double", 1e-6, 1848, 88, 0, False)
expect("exact", 1e-6, 1848, 88, 0, False)
for b in bad:
    print("FAIL: " + b)
sys.exit(1 if bad else 0)
PY
near=(--near 0.05 --far 5 --size 256x256)
for sphere in exact double; do
  check_render "$sphere north z+" "$work/$sphere.glb" 50000 0.005 0.002 60 --eye 0.3,1.8,0.4 --target 0,1,0 "${near[@]}"
  check_render "$sphere north z-" "$work/$sphere.glb" 50000 0.005 0.002 38 --eye 0.3,1.8,-0.4 --target 0,1,0 "${near[@]}"
  check_render "$sphere south z+" "$work/$sphere.glb" 50000 0.005 0.002 44 --eye -0.3,-1.8,0.4 --target 0,-1,0 "${near[@]}"
  check_render "$sphere south z-" "$work/$sphere.glb" 50000 0.005 0.003 50 --eye -0.3,-1.8,-0.4 --target 0,-1,0 "${near[@]}"
done
[ $fail = 0 ] && echo "1 passed, 0 failed" || exit 1
