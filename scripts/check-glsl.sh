#!/usr/bin/env bash
# check-glsl.sh IN STAGE OUT.spv [-DNAME[=VALUE] ...] - compiles one GLSL entry point for OpenGL
# with glslang at build time, so a shader error fails the build and names the source file and line
# (includes resolved by glslang, which reports the included file's own path). Quiet on success.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 IN vert|frag OUT.spv [-DNAME[=VALUE] ...]" >&2; exit 2; }
in=$1 stage=$2 out=$3
shift 3
log=$(mktemp "${TMPDIR:-/tmp}/check-glsl.XXXXXX")
trap 'rm -f "$log"' EXIT
if ! glslangValidator -G --target-env opengl -S "$stage" "$@" -o "$out" "$in" >"$log" 2>&1; then
  echo "check-glsl: $in ($stage${*:+ $*}) does not compile:" >&2
  grep -v "^$in\$" "$log" >&2 || true
  exit 1
fi
