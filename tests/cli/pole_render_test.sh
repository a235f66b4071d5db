#!/usr/bin/env bash
# Issue 12 part 3 end to end: a closed 2,000-triangle UV sphere whose pole rows are quads collapsed to
# triangles (tests/cli/asset_cases.py, 80 degenerate triangles), a step-pattern height map, cooked and
# rendered looking at each pole by ppom-render (GLSL and HLSL) and ppom-reference, compared by
# ppom-compare (render_check.sh). While the collapsed triangles took part in edge matching, the 160
# pole edges were non-manifold, the pole prisms lost their links and the background showed through
# at the poles: same cameras, 256x256, llvmpipe, measured
#   south pole: 0.0967 mismatched px per silhouette px, PSNR 40.1 (now 0.0133, 48.7)
#   north pole: 0.1266, PSNR 30.8 (now 0.0836, 34.7; the step edges near the silhouette dominate)
# The bounds sit between the two.
# Usage: pole_render_test.sh BIN_DIR
. "$(dirname "$0")/render_check.sh" "$1"
python3 "$here/asset_cases.py" "$work/cases" >/dev/null
sphere="$work/cases/pole_sphere"
"$bin/ppom-cook" -i "$sphere/pole_sphere.glb" -o "$work/pole.glb" --height "$sphere/height.png" \
  --height-scale "$height_scale" --height-offset -0.04 -r "$work/pole.json" 2>/dev/null
python3 - "$work/pole.json" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
got = (r["prisms"], r["degenerateTriangles"], r["boundaryEdges"], r["nonManifoldEdges"])
print("pole sphere: prisms, degenerate, boundary, non-manifold edges:", got)
sys.exit(0 if got == (1920, 80, 0, 0) else "FAIL: expected (1920, 80, 0, 0)")
PY
near=(--near 0.05 --far 5 --size 256x256)
check_render "south pole" "$work/pole.glb" 50000 0.04 0.03 45 --eye -0.3,-1.8,0.4 --target 0,-1,0 "${near[@]}"
check_render "north pole" "$work/pole.glb" 50000 0.1 0.03 33 --eye 0.3,1.8,0.4 --target 0,1,0 "${near[@]}"
[ $fail = 0 ] && echo "1 passed, 0 failed" || exit 1
