#!/usr/bin/env bash
# compile-spirv.sh glsl|hlsl IN STAGE OUT.spv [-DNAME[=VALUE] ...] - one entry point to SPIR-V for
# Vulkan with glslang at build time, checked by spirv-val; quiet on success, the compiler's log
# (file and line) on failure.
#
# Both languages: SPIR-V 1.3 (--target-env vulkan1.1: glslang's HLSL front end still decorates
# storage buffers with BufferBlock, which SPIR-V 1.4 and later forbid), unoptimised (-Od: the
# arithmetic stays as written, as in the OpenGL builds). HLSL goes straight to SPIR-V with
# PPOM_API_VULKAN; --auto-sampled-textures merges each Texture2D with its SamplerState into one
# combined image sampler at the texture's binding, as the GLSL declares it.
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: $0 glsl|hlsl IN vert|frag OUT.spv [-DNAME[=VALUE] ...]" >&2; exit 2; }
lang=$1 in=$2 stage=$3 out=$4
shift 4
shaders=$(cd "$(dirname "$0")/../shaders" && pwd)
log=$(mktemp "${TMPDIR:-/tmp}/compile-spirv.XXXXXX")
trap 'rm -f "$log"' EXIT
case "$lang" in
  glsl) args=(-V --target-env vulkan1.1 -Od -S "$stage") ;;
  hlsl) args=(-D -e main -V --target-env vulkan1.1 -Od -S "$stage" --auto-sampled-textures -DPPOM_API_VULKAN -I"$shaders") ;;
  *) echo "compile-spirv: language must be glsl or hlsl, got '$lang'" >&2; exit 2 ;;
esac
if ! glslangValidator "${args[@]}" "$@" -o "$out" "$in" >"$log" 2>&1; then
  echo "compile-spirv: $in ($lang $stage${*:+ $*}) does not compile for Vulkan:" >&2
  grep -v "^$in\$" "$log" >&2 || true
  rm -f "$out"
  exit 1
fi
if ! spirv-val --target-env vulkan1.2 "$out" >"$log" 2>&1; then
  echo "compile-spirv: invalid SPIR-V from $in ($lang $stage${*:+ $*}):" >&2
  cat "$log" >&2
  rm -f "$out"
  exit 1
fi
