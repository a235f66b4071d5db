# Sourced by the CLI render tests with the tools' folder as its argument: sets up $bin, $here, a $work
# folder removed on exit, fail=0, and cooks ppom-cook's built-in sample (sphere radius 1, height scale
# 0.08) into $work. Then check_render LABEL ASSET MIN_COVERED MAX_MISMATCH MAX_DEPTH MIN_PSNR CAMERA...
# renders ASSET with ppom-render (GLSL, then HLSL) and ppom-reference with the CAMERA options, compares them
# with ppom-compare (height scale $height_scale), prints the figures and sets fail=1 if a bound breaks or the
# HLSL image differs from the GLSL one.
set -eu
bin=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
height_scale=0.08
"$bin/ppom-cook" -o "$work"

check_render() {
  local label=$1 asset=$2 min_covered=$3 max_mismatch=$4 max_depth=$5 min_psnr=$6
  shift 6
  "$bin/ppom-render" -i "$asset" -o "$work/ppom.png" --depth "$work/ppom.exr" "$@" >/dev/null
  "$bin/ppom-render" -i "$asset" -o "$work/hlsl.png" "$@" --hlsl >/dev/null
  # shellcheck disable=SC2086 # reference_args: extra ppom-reference options, word-split on purpose
  "$bin/ppom-reference" -i "$asset" -o "$work/ref.png" --depth "$work/ref.exr" "$@" ${reference_args:-} >/dev/null
  local json
  json=$("$bin/ppom-compare" --reference "$work/ref.png" --reference-depth "$work/ref.exr" --test "$work/ppom.png" \
    --test-depth "$work/ppom.exr" --height-scale "$height_scale" --json)
  echo "$label: $json"
  python3 "$here/judge_render.py" "$json" "$min_covered" "$max_mismatch" "$max_depth" "$min_psnr" || fail=1
  cmp -s "$work/ppom.png" "$work/hlsl.png" || { echo "FAIL: $label: the HLSL shaders render it differently"; fail=1; }
}
