#!/usr/bin/env bash
# Installs everything ppom needs on Debian 12 (bookworm): build tools, libraries, headless OpenGL,
# and the pinned npm tools from package.json. Used by the README and by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."

SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi

packages=(
  build-essential cmake ninja-build pkg-config git nodejs npm python3 python3-jsonschema
  libopenmesh-dev libtinygltf-dev libdraco-dev libopenimageio-dev openimageio-tools
  glslang-dev glslang-tools libglfw3-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev
  libstb-dev libglm-dev libcli11-dev spirv-tools spirv-cross libembree-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev mesa-utils xvfb xauth libepoxy-dev
  libmeshoptimizer-dev  # EXT_meshopt_compression
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers  # Vulkan: headers, lavapipe, the Khronos validation layer
  libimgui-dev chromium
  gnuplot-nox  # bench/speed_error.sh draws docs/images/speed-vs-error.png with it
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# nodejs/npm may come from elsewhere on a developer machine; only install them when absent.
if command -v node >/dev/null && command -v npm >/dev/null; then
  filtered=(); for p in "${missing[@]}"; do [[ "$p" == nodejs || "$p" == npm ]] || filtered+=("$p"); done
  missing=("${filtered[@]}")
fi
if [ "${#missing[@]}" -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
npm install --no-audit --no-fund --silent
