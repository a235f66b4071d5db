#!/usr/bin/env bash
# External reference (issue 4): a renderer nobody here wrote checks ppom's output.
#
# The Khronos glTF Sample Viewer (npm @khronosgroup/gltf-viewer, WebGL2) renders, in headless Debian
# Chromium on SwiftShader, from a page served on 127.0.0.1, with the same look-at camera as
# ppom-render (a glTF camera node added to a copy of each file):
#   - the baked sample (ppom-bake: the displaced surface as a plain triangle mesh): its coverage must
#     match ppom-render's prism POM coverage of the cooked file to within PRISM_BOUND, measured as
#     pixels covered by one only (XOR) per silhouette pixel;
#   - the uncooked input and the cooked file: they must be identical (PPOM_prism_shell is only in
#     extensionsUsed, so the viewer ignores it and draws the base mesh, which cooking leaves intact).
#   - the textured wall's uncooked input (issue 12: base colour, normal, ORM maps): coverage as the
#     sphere's, and colour: the brick pattern's chroma (R - G) correlated between the viewer and
#     ppom-render --method base (lighting differs: environment and tone mapping against one light).
# Controls: the viewer's plain input against ppom-render --method base (the camera matches), the
# baked surface against the undisplaced base mesh (the measure sees the relief's silhouette), and the
# colour check with ppom's image mirrored (the measure sees a misplaced texture).
#
# Usage: run_external.sh SOURCE_DIR BIN_DIR   (BIN_DIR holds ppom-cook, ppom-bake, ppom-render)
# Exits 77, a CTest skip, without chromium, node or the npm packages (npm install); non-zero on a
# failure. PPOM_EXTERNAL_OUT=DIR keeps the images; CHROMIUM=PATH picks another browser binary.
set -u
src=$(cd "$1" && pwd)
bin=$2
here="$src/tests/external"
chromium=${CHROMIUM:-$(command -v chromium || true)}

# Measured bounds (docs/external-reference.md): sphere 0.062, cameras 0.016 / 0.019, control 3.49.
PRISM_BOUND=0.2        # XOR / silhouette, viewer(baked) vs ppom prism POM
CAMERA_BOUND=0.05      # XOR / silhouette, viewer(input) vs ppom-render --method base
CONTROL_MIN=1.0        # XOR / silhouette, viewer(baked) vs the undisplaced base mesh, must exceed
IDENTICAL_TOLERANCE=0  # largest RGBA channel difference, viewer(input) vs viewer(cooked)
COLOR_BOUND=0.85       # R - G correlation, viewer(textured input) vs ppom-render --method base; measured 0.966 (control -0.016)
SIZE=256 FOV=40

[ -n "$chromium" ] && [ -x "$chromium" ] || { echo "SKIP: chromium not installed (apt-get install chromium)"; exit 77; }
command -v node >/dev/null || { echo "SKIP: node not installed"; exit 77; }
command -v python3 >/dev/null || { echo "SKIP: python3 not installed"; exit 77; }
for pkg in @khronosgroup/gltf-viewer/package.json playwright-core fast-png; do
  (cd "$here" && node -e "require.resolve('$pkg')" 2>/dev/null) ||
    { echo "SKIP: npm package ${pkg%/package.json} missing (npm install in $src)"; exit 77; }
done
for tool in ppom-cook ppom-bake ppom-render; do
  [ -x "$bin/$tool" ] || { echo "FAIL: $bin/$tool not built"; echo "0 passed, 1 failed"; exit 1; }
done

start=$(date +%s)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
check() {  # check ARGS... : one compare.mjs run, counted
  if node "$here/compare.mjs" "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
}
die() {
  echo "FAIL: $*"
  failed=$((failed + 1))
  echo "$passed passed, $failed failed"
  exit 1
}

# The sample, its bake, and copies that carry the camera.
"$bin/ppom-cook" -o "$work/sample" >/dev/null || die "ppom-cook -o"
"$bin/ppom-bake" -i "$work/sample/sphere.glb" -o "$work/sample/sphere.baked.glb" --texels-per-edge 1 ||
  die "ppom-bake sphere"
declare -A eye=([sphere]=1.8,1.2,2.9 [cylinder]=2.0,1.1,2.4 [textured]=1.1,2.0,1.9)
target=0,0,0
python3 "$here/add_camera.py" --cooked "$work/sample/sphere.glb" --eye "${eye[sphere]}" --target $target --fov $FOV \
  "$work/sample/sphere.source.glb" "$work/sphere.source.glb" "$work/sample/sphere.glb" "$work/sphere.cooked.glb" \
  "$work/sample/sphere.baked.glb" "$work/sphere.baked.glb" || die "add_camera sphere"
python3 "$here/add_camera.py" --cooked "$work/sample/cylinder.glb" --eye "${eye[cylinder]}" --target $target --fov $FOV \
  "$work/sample/cylinder.source.glb" "$work/cylinder.source.glb" "$work/sample/cylinder.glb" "$work/cylinder.cooked.glb" ||
  die "add_camera cylinder"

# Issue 12: the textured wall (base colour, normal and ORM maps), uncooked, for the colour check.
python3 "$here/add_camera.py" --cooked "$work/sample/textured.glb" --eye "${eye[textured]}" --target $target --fov $FOV \
  "$work/sample/textured.source.glb" "$work/textured.source.glb" || die "add_camera textured"

# ppom-render: prism POM and the base mesh, same camera.
for s in sphere cylinder textured; do
  for m in ppom base; do
    "$bin/ppom-render" -i "$work/sample/$s.glb" --method $m -o "$work/ppom.$s.$m.png" --coverage "$work/ppom.$s.$m.cov.png" \
      --size ${SIZE}x$SIZE --eye "${eye[$s]}" --target $target --fov $FOV >"$work/render.log" 2>&1 ||
      { cat "$work/render.log"; die "ppom-render $s --method $m"; }
  done
done

# The Khronos sample viewer, one page and one environment prefilter for all five files.
viewer_start=$(date +%s)
node "$here/render_viewer.mjs" --chromium "$chromium" --out "$work" --size $SIZE --timeout 420 \
  "$work/sphere.baked.glb" viewer.sphere.baked.png "$work/sphere.source.glb" viewer.sphere.source.png \
  "$work/sphere.cooked.glb" viewer.sphere.cooked.png "$work/cylinder.source.glb" viewer.cylinder.source.png \
  "$work/cylinder.cooked.glb" viewer.cylinder.cooked.png "$work/textured.source.glb" viewer.textured.source.png ||
  die "the sample viewer did not render"
viewer_time=$(($(date +%s) - viewer_start))

check binary viewer_no_antialiasing "$work/viewer.sphere.baked.png"
check coverage sphere_prism_vs_viewer_baked "$work/viewer.sphere.baked.png" "$work/ppom.sphere.ppom.cov.png" $PRISM_BOUND \
  "$work/diff.sphere.prism.png"
check coverage sphere_camera_match "$work/viewer.sphere.source.png" "$work/ppom.sphere.base.cov.png" $CAMERA_BOUND
check coverage cylinder_camera_match "$work/viewer.cylinder.source.png" "$work/ppom.cylinder.base.cov.png" $CAMERA_BOUND
check coverage-above sphere_relief_control "$work/viewer.sphere.baked.png" "$work/ppom.sphere.base.cov.png" $CONTROL_MIN
check identical sphere_cooked_equals_input "$work/viewer.sphere.source.png" "$work/viewer.sphere.cooked.png" $IDENTICAL_TOLERANCE
check identical cylinder_cooked_equals_input "$work/viewer.cylinder.source.png" "$work/viewer.cylinder.cooked.png" \
  $IDENTICAL_TOLERANCE

check coverage textured_camera_match "$work/viewer.textured.source.png" "$work/ppom.textured.base.cov.png" $CAMERA_BOUND
check color textured_color_vs_viewer "$work/viewer.textured.source.png" "$work/ppom.textured.base.png" $COLOR_BOUND
check color-below textured_color_control "$work/viewer.textured.source.png" "$work/ppom.textured.base.png" $COLOR_BOUND

if [ -n "${PPOM_EXTERNAL_OUT:-}" ]; then
  mkdir -p "$PPOM_EXTERNAL_OUT" && cp "$work"/*.png "$PPOM_EXTERNAL_OUT"/ && echo "images kept in $PPOM_EXTERNAL_OUT"
fi
echo "time: ${viewer_time} s in the sample viewer, $(($(date +%s) - start)) s in all"
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
