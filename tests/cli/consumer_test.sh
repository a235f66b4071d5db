#!/usr/bin/env bash
# The installed package as an engine sees it. Installs the build into a temporary prefix, then
# builds tests/consumer against it with find_package(ppom VERSION COMPONENTS ...):
#  - every component: ppom::runtime loads, ppom::core's ppom_core.h compiles, ppom::gl links, and
#    ppom_cook() cooks an asset as a build step by running the exported ppom::cook;
#  - without epoxy (pkg-config finds nothing): the runtime, core and cook still work, while asking
#    for the gl component fails and says why;
#  - ppom::vk: links without Vulkan libraries, draws with lavapipe, names a missing driver;
#  - a 0.x version is compatible only with the same minor: asking for the previous minor fails.
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR PPOM_COOK PROJECT_VERSION
set -u
build=$1 src=$2 cook=$3 version=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
configure() {  # configure DIR ARGS... ; the log in DIR.log
  local dir=$1; shift
  cmake -S "$src/tests/consumer" -B "$dir" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DPPOM_SAMPLE_DIR="$work/sample" "$@" >"$dir.log" 2>&1 || { cat "$dir.log"; return 1; }
}
fails_to_configure() {  # fails_to_configure DIR ARGS... ; the log in DIR.log
  local dir=$1; shift
  ! cmake -S "$src/tests/consumer" -B "$dir" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" "$@" >"$dir.log" 2>&1
}
builds() { cmake --build "$1" >"$1.build.log" 2>&1 || { cat "$1.build.log"; return 1; }; }
loads_cooked_sphere() {  # loads_cooked_sphere DIR: the consumer loads what ppom_cook() cooked there
  "$1/consumer" "$1/cooked/sphere.glb" >"$1.out" && grep -q "prisms: 500, height maps: 1" "$1.out" &&
    grep -q "^core: slab split" "$1.out"
}
without_epoxy() { PKG_CONFIG_LIBDIR="$work/no-pkg-config" PKG_CONFIG_PATH="" "$@"; }

cmake --install "$build" --prefix "$work/prefix" >/dev/null || { echo "FAIL: cmake --install"; exit 1; }
"$cook" -o "$work/sample" || { echo "FAIL: ppom-cook -o"; exit 1; }
mkdir "$work/no-pkg-config"

check "configures with ppom $version, every component" configure "$work/all" -DPPOM_VERSION="$version"
check "builds, cooking with the exported ppom::cook" builds "$work/all"
check "loads the asset ppom::cook cooked" loads_cooked_sphere "$work/all"

check "configures without epoxy (no gl component)" without_epoxy configure "$work/no-gl" -DPPOM_VERSION="$version" \
  -DPPOM_CONSUMER_GL=OFF
check "builds without epoxy" builds "$work/no-gl"
check "runs without epoxy" loads_cooked_sphere "$work/no-gl"
check "the gl component without epoxy fails" without_epoxy fails_to_configure "$work/gl-no-epoxy" -DPPOM_VERSION="$version"
check "and says it needs epoxy" grep -q "needs epoxy" "$work/gl-no-epoxy.log"

# Vulkan: ppom::vk links nothing of Vulkan (the loader is opened at run time), draws the cooked
# sphere on lavapipe, and names what is missing where no driver is installed.
check "configures with ppom::vk" configure "$work/vk" -DPPOM_VERSION="$version" -DPPOM_CONSUMER_VK=ON
check "builds with ppom::vk" builds "$work/vk"
draws_with_vulkan() { "$work/vk/consumer" "$work/vk/cooked/sphere.glb" >"$work/vk.out" && grep -q "^vulkan: [1-9]" "$work/vk.out"; }
check "draws the sphere through the installed ppom::vk" draws_with_vulkan
no_driver_is_named() {
  ! VK_ICD_FILENAMES="$work/no-such-icd.json" VK_DRIVER_FILES="$work/no-such-icd.json" \
    "$work/vk/consumer" "$work/vk/cooked/sphere.glb" >/dev/null 2>"$work/vk.err" && grep -q "Vulkan" "$work/vk.err"
}
check "no Vulkan driver: a clear error, no crash" no_driver_is_named

IFS=. read -r major minor _ <<<"$version"
if [ "$minor" -gt 0 ]; then
  previous="$major.$((minor - 1))"
  check "ppom $previous is refused (same minor only)" fails_to_configure "$work/old" -DPPOM_VERSION="$previous"
  check "as an incompatible version" grep -q "requested version \"$previous\"" "$work/old.log"
fi

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
