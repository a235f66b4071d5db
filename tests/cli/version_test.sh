#!/usr/bin/env bash
# --version of every tool: exit 0 and one line with the tool's name, the project version and the
# file format version. The expected format version is read from runtime/include/ppom/format.h,
# the project version is passed by CMake (project() in CMakeLists.txt).
# Usage: version_test.sh SOURCE_DIR PROJECT_VERSION TOOL...
set -u
src=$1 version=$2
shift 2
format=$(sed -n 's/.*kFormatVersion = \([0-9]*\);.*/\1/p' "$src/runtime/include/ppom/format.h")
[ -n "$format" ] || { echo "FAIL: no kFormatVersion in format.h"; exit 1; }
passed=0 failed=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
says_versions() {  # says_versions TOOL
  local out rc name
  name=$(basename "$1")
  out=$("$1" --version 2>&1)
  rc=$?
  [ "$rc" = 0 ] && grep -q "^$name $version (PPOM_prism_shell format version $format)\$" <<<"$out" ||
    { echo "  $name --version exited $rc: $out"; return 1; }
}
for tool in "$@"; do
  check "$(basename "$tool") --version" says_versions "$tool"
done
echo "$passed passed, $failed failed"
[ "$failed" = 0 ] && [ "$passed" -gt 0 ]
