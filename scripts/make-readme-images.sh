#!/usr/bin/env bash
# Regenerates docs/images/: the built-in sample (sphere, cylinder, textured wall) rendered with prism
# POM, classic POM and the plain base mesh from the same camera, side by side (after scripts/build.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$root/docs/images"
"$bin/ppom-cook" -o "$work/sample"
for scene in sphere cylinder textured; do
  args=(--size 384x384 --orbit-yaw 30 --orbit-pitch 12 --orbit-distance 0.75 --shadows --ao)
  # The textured brick wall (base colour, normal and ORM maps authored with its height map) is
  # flat: seen from higher up, so the bricks' relief and the edge's silhouette both show.
  if [ "$scene" = textured ]; then args=(--size 384x384 --orbit-yaw 30 --orbit-pitch 35 --orbit-distance 0.8 --shadows --ao); fi
  for method in ppom pom base; do
    "$bin/ppom-render" -i "$work/sample/$scene.glb" -o "$work/$scene-$method.png" --method "$method" "${args[@]}" \
      | sed "s/^/$scene $method: /" | grep -E "invocations|march|frame"
  done
  # Left to right: prism POM, classic POM, base mesh; on white.
  oiiotool "$work/$scene-ppom.png" "$work/$scene-pom.png" "$work/$scene-base.png" --mosaic 3x1 -o "$work/mosaic.png"
  oiiotool "$work/mosaic.png" --pattern constant:color=1,1,1,1 1152x384 4 --over --ch R,G,B -d uint8 \
    -o "$root/docs/images/compare-$scene.png"
done
echo "wrote docs/images/compare-sphere.png, compare-cylinder.png and compare-textured.png"
