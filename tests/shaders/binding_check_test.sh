#!/usr/bin/env bash
# The binding table check (scripts/binding-table.py) as the build runs it: every SPIR-V module of
# the build passes; a module with a deliberately colliding binding (the HLSL prism fragment
# compiled without --auto-sampled-textures, so each Texture2D and its SamplerState share a
# binding) fails, naming the collision; so does a resource the table does not place.
# Usage: binding_check_test.sh SOURCE_DIR SPIRV_DIR
set -u
src=$1 spirv=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
check() {
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
table() { python3 "$src/scripts/binding-table.py" "$src/shaders" "$@"; }
modules=("$spirv"/glsl/*.spv "$spirv"/hlsl/*.spv)
check "the build has SPIR-V of every variant from both languages" \
  test "${#modules[@]}" = "$(($(grep -c '^[a-z]' "$src/shaders/ppom_variants.txt") * 2 * 2 * 2))"
check "every module of the build passes" table --backend-table "$src/runtime/include/ppom/bindings.h" --check "${modules[@]}" \
  --out "$work/table.json"
check "the table lists the stages and what fills each resource" grep -q '"filledBy": "PrimitiveBuffer::Positions"' "$work/table.json"
sed 's/PPOM_RESOURCE("bUvs", UVS/PPOM_RESOURCE("bUvs", INDICES/' "$src/runtime/include/ppom/bindings.h" >"$work/bindings.h"
check "a backend table that places a resource elsewhere fails" bash -c "! python3 '$src/scripts/binding-table.py' '$src/shaders' --backend-table '$work/bindings.h' 2>'$work/backend.log'"
check "and names it" grep -q "bUvs: .* has INDICES ReadOnlyBuffer, the shaders UVS" "$work/backend.log"

glslangValidator -D -e main -S frag -V --target-env vulkan1.1 -Od -DPPOM_API_VULKAN -I"$src/shaders" \
  "$src/shaders/hlsl/prism.frag.hlsl" -o "$work/colliding.spv" >/dev/null
check "a colliding binding fails" bash -c "! python3 '$src/scripts/binding-table.py' '$src/shaders' --check '$work/colliding.spv' 2>'$work/colliding.log'"
check "and names it" grep -q "uHeightMapSampler (separate_samplers) collides with uHeightMap" "$work/colliding.log"

cat >"$work/stray.frag" <<'GLSL'
#version 450
layout(set = 3, binding = 7) uniform Stray { vec4 v; };
layout(location = 0) out vec4 o;
void main() { o = v; }
GLSL
glslangValidator -V -S frag "$work/stray.frag" -o "$work/stray.spv" >/dev/null
check "a resource the table does not place fails" bash -c "! python3 '$src/scripts/binding-table.py' '$src/shaders' --check '$work/stray.spv' 2>'$work/stray.log'"
check "and says so" grep -q "not in the binding table" "$work/stray.log"

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
