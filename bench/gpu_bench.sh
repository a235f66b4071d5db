#!/usr/bin/env bash
# GPU benchmark for any machine with an NVIDIA GPU and its driver (headless: EGL device platform).
# Builds ppom (Release), cooks the paper's two scenes, renders them at 1920x1080 with prism POM,
# classic POM and tessellated displacement (the displaced micro-mesh at 4 texels per edge, drawn
# as geometry) on OpenGL and on Vulkan (the driver's own ICD; rows left out where ppom-render
# --api vulkan cannot start), and writes frames per second and counters to docs/gpu-<name>.md.
# One command, under 5 minutes including the build: bench/gpu_bench.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
command -v nvidia-smi >/dev/null || { echo "no NVIDIA driver (nvidia-smi) on this machine" >&2; exit 1; }
gpu=$(nvidia-smi --query-gpu=name --format=csv,noheader | head -1)
[ -x build/bin/ppom-render ] || { scripts/install-deps.sh >/dev/null; cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPPOM_BUILD_TESTS=OFF -DPPOM_BUILD_SAMPLES=OFF >/dev/null; cmake --build build --parallel "$(nproc)" >/dev/null; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build/bin/ppom-cook -o "$work" >/dev/null
out="docs/gpu-$(echo "$gpu" | tr ' /' '__').md"
{
  echo "# GPU benchmark: $gpu"
  echo
  echo "\`bench/gpu_bench.sh\` on $(date -u +%Y-%m-%d), 1920x1080, orbit camera, median of 20 frames (wall time to the frame's finish: glFinish, or the Vulkan fence)."
  echo
  echo "| API | scene | method | fps | frame ms | fragment invocations | march steps |"
  echo "|---|---|---|---|---|---|---|"
  apis=(gl)
  if build/bin/ppom-render -i "$work/sphere.glb" -o "$work/probe.png" --size 8x8 --api vulkan >/dev/null 2>&1; then apis+=(vulkan); fi
  for api in "${apis[@]}"; do
  for scene in sphere cylinder; do
    build/bin/ppom-bake -i "$work/$scene.glb" -o "$work/$scene-tess.glb" --texels-per-edge 4 >/dev/null
    for run in "ppom|$work/$scene.glb|--method ppom" "pom|$work/$scene.glb|--method pom" "ppom+shadows+ao|$work/$scene.glb|--method ppom --shadows --ao" \
               "tessellation 4 texels|$work/$scene-tess.glb|--method base" "base|$work/$scene.glb|--method base"; do
      IFS='|' read -r name file opts <<<"$run"
      r=$(build/bin/ppom-render -i "$file" $opts --api "$api" --size 1920x1080 --frames 20)
      ms=$(sed -n 's/^frame time: \([0-9.]*\) ms.*/\1/p' <<<"$r")
      inv=$(sed -n 's/^fragment shader invocations: \([0-9]*\).*/\1/p' <<<"$r")
      steps=$(sed -n 's/^march steps: \([0-9]*\).*/\1/p' <<<"$r")
      fps=$(awk -v ms="$ms" 'BEGIN { printf "%.1f", ms > 0 ? 1000 / ms : 0 }')
      echo "| $api | $scene | $name | $fps | $ms | $inv | $steps |"
    done
  done
  done
  echo
  echo "The paper: 79 fps (500-triangle sphere) and 59 fps (7K-triangle cylinder) on a Radeon X1950 in 2006."
} | tee "$out"
echo "wrote $out"
