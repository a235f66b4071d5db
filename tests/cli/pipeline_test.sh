#!/usr/bin/env bash
# The ppom_cook() CMake function in a consumer project built with Ninja: everything cooks, a
# second build does nothing, touching one height map re-cooks exactly the assets that use it.
# Usage: pipeline_test.sh PPOM_COOK SOURCE_DIR
set -eu
cook=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cook" -o "$work/assets"
cmake -S "$src/samples/cook-pipeline" -B "$work/build" -G Ninja -DPPOM_ASSET_DIR="$work/assets" \
  -DPPOM_COOK_EXECUTABLE="$cook" >/dev/null
ninja -C "$work/build" -j 2 >"$work/first.log"
for f in sphere-bricks.glb sphere-thin.gltf sphere-thin.bin cylinder-thin.glb cylinder-bricks.glb; do
  test -s "$work/build/cooked/$f" || { echo "FAIL: $f not cooked"; exit 1; }
done
cooked=$(grep -c "Cooking" "$work/first.log")
[ "$cooked" = 4 ] || { echo "FAIL: first build cooked $cooked assets, expected 4"; exit 1; }
ninja -C "$work/build" -j 2 >"$work/second.log"
grep -q "no work to do" "$work/second.log" || { echo "FAIL: second build was not a no-op"; cat "$work/second.log"; exit 1; }
sleep 1; touch "$work/assets/thin.png"
ninja -C "$work/build" -j 2 >"$work/third.log"
recooked=$(grep -c "Cooking" "$work/third.log" || true)
[ "$recooked" = 2 ] || { echo "FAIL: touching thin.png re-cooked $recooked assets, expected 2"; cat "$work/third.log"; exit 1; }
echo "1 passed, 0 failed"
