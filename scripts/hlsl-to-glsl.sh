#!/usr/bin/env bash
# hlsl-to-glsl.sh IN.hlsl STAGE OUT.glsl [-DNAME[=VALUE] ...]
#
# The HLSL route to OpenGL: HLSL -> SPIR-V (glslang) -> GLSL 450 core (SPIRV-Cross), which an
# OpenGL 4.5 context compiles like the native GLSL. STAGE is vert or frag; the entry point is main.
#
# glslang runs with -Od. Its default optimiser (spirv-opt) rewrites float arithmetic (a * b + c into
# fma(), x / c into x * (1 / c)), which the native GLSL never sees, and merges the identical
# struct { float[] } types of the storage buffers, so SPIRV-Cross names the binding-1 block
# "bExtrusion" in one stage and the binding-2 block "bExtrusion" in another: Mesa then refuses to
# link the program ("buffer block has mismatching definitions"). Unoptimised, the cross-compiled
# GLSL computes what the GLSL entry points compute. The HLSL entry points pass no resources through
# functions or locals, so they need no legalisation; spirv-val checks the SPIR-V (when installed).
# --combined-samplers-inherit-bindings keeps the texture's binding on the combined GLSL sampler.
set -euo pipefail

usage() {
  echo "usage: $0 IN.hlsl vert|frag OUT.glsl [-DNAME[=VALUE] ...]" >&2
  exit 2
}

[ $# -ge 3 ] || usage
in=$1 stage=$2 out=$3
shift 3
case "$stage" in vert | frag) ;; *) echo "hlsl-to-glsl: stage must be vert or frag, got '$stage'" >&2; usage ;; esac
defines=()
for arg in "$@"; do
  case "$arg" in
    -D?*) defines+=("$arg") ;;
    *) echo "hlsl-to-glsl: unexpected argument '$arg' (only -DNAME[=VALUE])" >&2; usage ;;
  esac
done
[ -f "$in" ] || { echo "hlsl-to-glsl: no such file: $in" >&2; exit 1; }
for tool in glslangValidator spirv-cross; do
  command -v "$tool" >/dev/null || { echo "hlsl-to-glsl: $tool not found" >&2; exit 1; }
done

shaders=$(cd "$(dirname "$0")/../shaders" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hlsl-to-glsl.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# glslangValidator prints the input's name on success; keep its output for failures only.
if ! glslangValidator -D -e main -S "$stage" -V -Od --auto-sampled-textures -DPPOM_API_GL -I"$shaders" "${defines[@]}" -o "$tmp/shader.spv" "$in" \
  >"$tmp/glslang.log" 2>&1; then
  echo "hlsl-to-glsl: glslang failed on $in ($stage${defines:+ ${defines[*]}}):" >&2
  cat "$tmp/glslang.log" >&2
  exit 1
fi
if command -v spirv-val >/dev/null && ! spirv-val --target-env vulkan1.0 "$tmp/shader.spv" >"$tmp/val.log" 2>&1; then
  echo "hlsl-to-glsl: invalid SPIR-V from $in ($stage):" >&2
  cat "$tmp/val.log" >&2
  exit 1
fi
if ! spirv-cross --version 450 --no-es --combined-samplers-inherit-bindings "$tmp/shader.spv" \
  --output "$tmp/shader.glsl" >"$tmp/cross.log" 2>&1; then
  echo "hlsl-to-glsl: spirv-cross failed on $in ($stage):" >&2
  cat "$tmp/cross.log" >&2
  exit 1
fi
if ! cp "$tmp/shader.glsl" "$out"; then
  echo "hlsl-to-glsl: cannot write $out" >&2
  exit 1
fi
