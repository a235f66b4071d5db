#!/usr/bin/env bash
# Cooks the built-in sample and a .gltf variant, then runs the Khronos glTF-Validator (0 errors,
# 0 warnings required) and the extension's JSON Schema check on every output.
# Usage: validate_outputs.sh PPOM_COOK SOURCE_DIR
set -eu
cook=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cook" -o "$work"
"$cook" -i "$work/sphere.source.glb" -o "$work/sphere.gltf" --height "$work/bricks.png" --height-scale 0.1 --height-offset -0.05
"$cook" -i "$work/cylinder.source.glb" -o "$work/cylinder-embedded.gltf" --embed --height "$work/thin.png" --height-scale 0.05
"$cook" -i "$work/cylinder.source.glb" -o "$work/cylinder-draco.glb" --draco --height "$work/thin.png" --height-scale 0.05
# The textured sample (issue 12): its three material maps embedded in the GLB; and cooked with
# Draco, whose decoder must give the material's streams too (the runtime loads it, ppom-validate).
"$cook" -i "$work/textured.source.glb" -o "$work/textured-draco.glb" --draco --height "$work/textured_height.png" --height-scale 0.06
files=("$work/sphere.glb" "$work/cylinder.glb" "$work/sphere.gltf" "$work/cylinder-embedded.gltf" "$work/cylinder-draco.glb"
       "$work/textured.glb" "$work/textured-draco.glb")
node "$src/scripts/validate-gltf.mjs" "${files[@]}"
# Debian's python3-jsonschema (scripts/install-deps.sh) belongs to /usr/bin/python3, whatever python3 is first on PATH.
/usr/bin/python3 "$src/scripts/check-extension-schema.py" --data "${files[@]}"
