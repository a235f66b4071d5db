#!/usr/bin/env bash
# Cooker benchmark: a 1,000,000-triangle mesh with 4096^2 and 8192^2 16-bit height maps. Reports
# time per stage, triangles/s and peak memory, and in the same run the peers on the same inputs:
# gltfpack on the same mesh, oiiotool on the same image decode + encode, memcpy for max-mip.
# Usage: bench/cook_bench.sh [WORK_FOLDER]   (after scripts/build.sh)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/bin
work=${1:-$root/out/bench}
mkdir -p "$work"
[ -f "$work/bricks-8192.png" ] || "$bin/make_bench_inputs" "$work"
gltfpack=$root/node_modules/.bin/gltfpack
peak() { /usr/bin/time -f "%e s wall, %M KiB peak" "$@" 2>&1 >/dev/null | tail -1; }

echo "== inputs"; ls -l "$work"/sphere-1m.glb "$work"/bricks-*.png | awk '{print $5, $9}'
for size in 4096 8192; do
  echo "== ppom-cook, 1M triangles, ${size}^2 height map"
  for run in 1 2 3; do
    /usr/bin/time -f "run $run: %e s wall, %M KiB peak" "$bin/ppom-cook" -i "$work/sphere-1m.glb" -o "$work/cooked-$size.glb" \
      --height "$work/bricks-$size.png" --height-scale 0.01 -v -r "$work/report-$size-$run.json" 2>&1 | grep -E "^time:|^run" | tr '\n' ' '
    echo
  done
done
echo "== peers on the same inputs (3 runs each)"
for run in 1 2 3; do echo "gltfpack -noq (mesh load + write): $(peak "$gltfpack" -noq -i "$work/sphere-1m.glb" -o "$work/gltfpack.glb")"; done
for size in 4096 8192; do
  for run in 1 2 3; do
    echo "oiiotool ${size}^2 png -> 16-bit tif (decode + encode): $(peak oiiotool "$work/bricks-$size.png" -d uint16 -o "$work/oiio-$size.tif")"
  done
done
echo "== max-mip against memcpy"
"$bin/maxmip_bench"
