#!/usr/bin/env bash
# compile_shaders.sh SOURCE_DIR - every shader entry point compiles for OpenGL.
#
# GLSL entries (shaders/glsl): glslangValidator -G --target-env opengl.
# HLSL entries (shaders/hlsl): scripts/hlsl-to-glsl.sh (HLSL -> SPIR-V -> GLSL 450), then the result
# through glslangValidator -G like the GLSL; with python3, spirv-cross and spirv-dis present, the
# result's interface must also equal its GLSL twin's (bindings, block layouts, varyings) and a
# fragment entry's inputs must match its HLSL vertex entry's outputs (compare_interface.py).
#
# SOURCE_DIR is the repository root (shaders/ and scripts/ below it). Prints one line per shader,
# then "N passed, M failed"; exits 1 if any failed. Diagnostics go to stderr.
set -uo pipefail

[ $# -eq 1 ] || { echo "usage: $0 SOURCE_DIR" >&2; exit 2; }
root=$(cd "$1" && pwd) || exit 2
here=$(cd "$(dirname "$0")" && pwd)
command -v glslangValidator >/dev/null || { echo "compile_shaders: glslangValidator not found" >&2; exit 2; }
check_interfaces=1
for tool in python3 spirv-cross spirv-dis; do
  command -v "$tool" >/dev/null || { check_interfaces=0; echo "compile_shaders: no $tool, interfaces not compared" >&2; }
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/compile_shaders.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT

passed=0
failed=0
report() {  # report NAME STATUS [LOG]
  if [ "$2" = ok ]; then
    echo "PASS $1"
    passed=$((passed + 1))
  else
    echo "FAIL $1"
    failed=$((failed + 1))
    [ -n "${3:-}" ] && [ -s "$3" ] && sed 's/^/    /' "$3" >&2
  fi
}

# entry stage defines: every variant of shaders/ppom_variants.txt, both stages, with and without
# the counters. A define list is comma-separated, "-" for none.
variants=()
while read -r program feature; do
  for counters in "" PPOM_USE_COUNTERS; do
    defs=$(printf '%s\n' ${feature//+/ } "$counters" | grep -v '^-\?$' | sed 's/^/-D/' | paste -sd, -)
    for stage in vert frag; do variants+=("$program.$stage $stage ${defs:--}"); done
  done
done < <(grep '^[a-z]' "$root/shaders/ppom_variants.txt")
key() { echo "$1${3//[-,]/}"; }  # file-name key of a variant: base.frag -DPPOM_USE_CLASSIC_POM -> base.fragDPPOM_USE_CLASSIC_POM

for v in "${variants[@]}"; do
  read -r entry stage define <<<"$v"
  defs=()
  [ "$define" != - ] && IFS=, read -r -a defs <<<"$define"
  name="glsl/$entry${defs:+ ${defs[*]}}"
  k=$(key $entry $stage $define)
  if glslangValidator -G --target-env opengl "${defs[@]}" -o "$tmp/glsl-$k.spv" "$root/shaders/glsl/$entry" \
    >"$tmp/log" 2>&1; then
    report "$name" ok
  else
    rm -f "$tmp/glsl-$k.spv"
    report "$name" fail "$tmp/log"
  fi
done

for v in "${variants[@]}"; do
  read -r entry stage define <<<"$v"
  defs=()
  [ "$define" != - ] && IFS=, read -r -a defs <<<"$define"
  name="hlsl/$entry.hlsl${defs:+ ${defs[*]}}"
  k=$(key $entry $stage $define)
  glsl="$tmp/hlsl-$k.$stage.glsl"
  spv="$tmp/hlsl-$k.spv"
  log="$tmp/log"
  : >"$log"
  status=fail
  if ! bash "$root/scripts/hlsl-to-glsl.sh" "$root/shaders/hlsl/$entry.hlsl" "$stage" "$glsl" "${defs[@]}" \
    >"$log" 2>&1; then
    :
  elif ! glslangValidator -G --target-env opengl -S "$stage" -o "$spv" "$glsl" >"$log" 2>&1; then
    rm -f "$spv"
  elif [ "$check_interfaces" = 0 ]; then
    status=ok
  elif [ ! -f "$tmp/glsl-$k.spv" ]; then
    echo "GLSL twin failed to compile; interface not compared" >"$log"
  elif ! python3 "$here/compare_interface.py" twin "$tmp/glsl-$k.spv" "$spv" >"$log" 2>&1; then
    sed -i '1i interface differs from the GLSL twin:' "$log"
  elif [ "$stage" = frag ]; then
    vert="$tmp/hlsl-$(key "${entry%.frag}.vert" vert "$define").spv"
    if [ ! -f "$vert" ]; then
      echo "HLSL vertex entry ${entry%.frag}.vert failed; link not checked" >"$log"
    elif python3 "$here/compare_interface.py" link "$vert" "$spv" >"$log" 2>&1; then
      status=ok
    else
      sed -i "1i varyings do not match hlsl/${entry%.frag}.vert.hlsl:" "$log"
    fi
  else
    status=ok
  fi
  report "$name" "$status" "$log"
done

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
