#!/usr/bin/env bash
# ppom-render --api vulkan as a user runs it: the sample drawn on lavapipe with the validation
# layer on, outputs that ppom-compare reads unchanged and that cover exactly the GL render's
# pixels; a missing driver or validation layer named, with the shared exit code 3 (unsupported),
# while OpenGL keeps working; --validation without Vulkan refused as usage (1).
# Usage: vulkan_cli_test.sh BIN_DIR
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
"$bin/ppom-cook" -o "$work/sample" >/dev/null || { echo "FAIL: ppom-cook"; exit 1; }
# No Vulkan here: skipped (77), unless PPOM_REQUIRE_VULKAN=1 (scripts/test.sh), where it fails.
if ! "$bin/ppom-render" -i "$work/sample/sphere.glb" -o "$work/probe.png" --size 8x8 --api vulkan --validation >"$work/probe.log" 2>&1 &&
  [ "${PPOM_REQUIRE_VULKAN:-0}" != 1 ]; then
  echo "skipped: $(cat "$work/probe.log")"
  exit 77
fi
render() {  # render NAME ARGS...
  local name=$1; shift
  "$bin/ppom-render" -i "$work/sample/sphere.glb" --size 160x120 -o "$work/$name.png" --depth "$work/$name.exr" \
    --coverage "$work/$name-coverage.png" "$@" >"$work/$name.log" 2>&1
}
check "renders on Vulkan with the validation layer" render vk --api vulkan --validation --shadows --ao
check "and says so" grep -q "(Vulkan, validation layer on: 0 messages)" "$work/vk.log"
check "HLSL-built SPIR-V renders too" render vk-hlsl --api vulkan --validation --hlsl
check "the GL render of the same view" render gl --shadows --ao
same_coverage() {
  "$bin/ppom-compare" --reference "$work/gl.png" --reference-depth "$work/gl.exr" --test "$work/$1.png" \
    --test-depth "$work/$1.exr" --height-scale 0.08 --json >"$work/$1.json" && grep -q '"coverageMismatch": 0,' "$work/$1.json"
}
check "ppom-compare reads the Vulkan outputs: coverage identical to GL" same_coverage vk
check "HLSL on Vulkan: coverage identical to GLSL on GL" same_coverage vk-hlsl

fails_with() {  # fails_with CODE TEXT NAME ARGS... (env set by the caller)
  local code=$1 text=$2 name=$3; shift 3
  render "$name" "$@"
  local rc=$?
  [ "$rc" = "$code" ] && grep -q "$text" "$work/$name.log" && [ ! -e "$work/$name.png" ]
}
no_driver() { VK_ICD_FILENAMES="$work/none.json" VK_DRIVER_FILES="$work/none.json" "$@"; }
no_layer() { VK_LAYER_PATH="$work/no-layers" VK_ADD_LAYER_PATH="" "$@"; }
check "no Vulkan driver: exit 3, named" no_driver fails_with 3 "no Vulkan 1.2 driver is installed" no-driver --api vulkan
check "no validation layer: exit 3, named" no_layer fails_with 3 "VK_LAYER_KHRONOS_validation is not installed" no-layer \
  --api vulkan --validation
check "OpenGL still renders without a Vulkan driver" no_driver render gl-no-vk
check "--validation without --api vulkan is a usage error" fails_with 1 "goes with --api vulkan" usage --validation

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
