#!/usr/bin/env bash
# Seed corpora for the fuzz targets, generated (the committed inputs are in fuzz/regressions and
# fuzz/corpus): from the cooker's built-in sample for fuzz_gltf and fuzz_heightmap, and from every
# sample and test scene (ppom_fuzz_seeds, fuzz/make_seeds.cpp) for fuzz_cook and fuzz_load. Small
# seeds keep libFuzzer fast: 32x32 and smaller height maps.
# Usage: fuzz/make-corpus.sh PPOM_COOK PPOM_FUZZ_SEEDS OUT_DIR   (writes OUT_DIR/{gltf,heightmap,cook,load}/)
set -euo pipefail
cook=$1 scene_seeds=$2 out=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cook" -o "$work/sample" >/dev/null
rm -rf "$out"
mkdir -p "$out/gltf" "$out/heightmap" "$out/load"
"$scene_seeds" "$out"  # OUT_DIR/cook and more of OUT_DIR/load

# Height maps: 16- and 8-bit PNG, float and half EXR, a non-square map, the sample's thin.png.
oiiotool "$work/sample/bricks.png" --resize 32x32 -d uint16 -o "$work/h16.png"
oiiotool "$work/sample/bricks.png" --resize 16x16 -d uint8 -o "$work/h8.png"
oiiotool "$work/sample/bricks.png" --resize 16x8 -d float -o "$work/hf.exr"
oiiotool "$work/sample/bricks.png" --resize 8x8 -d half -o "$work/hh.exr"
oiiotool "$work/sample/bricks.png" --resize 7x3 -d uint16 -o "$work/odd.png"
oiiotool --pattern constant:color=0 4x4 1 -d uint16 -o "$work/flat.png"
cp "$work/h16.png" "$work/h8.png" "$work/hf.exr" "$work/hh.exr" "$work/odd.png" "$work/sample/thin.png" "$out/heightmap/"

# Cooked scenes (the runtime's input) in every output form, plus an uncooked one.
src="$work/sample/sphere.source.glb"
common=(--height "$work/h16.png" --height-scale 0.08 --height-offset -0.04)
"$cook" -i "$src" -o "$work/cooked.glb" "${common[@]}"
"$cook" -i "$src" -o "$work/cooked-embedded.gltf" --embed "${common[@]}"
"$cook" -i "$src" -o "$work/cooked-draco.glb" --draco "${common[@]}"
"$cook" -i "$src" -o "$work/cooked-odd.glb" --height "$work/odd.png" --wrap mirror --height-scale 0.05
cp "$work/cooked.glb" "$work/cooked-embedded.gltf" "$work/cooked-draco.glb" "$work/cooked-odd.glb" "$src" "$out/load/"

# glTF inputs (the cooker's input): the source GLB, the same mesh as JSON with a data URI (a flat
# map gives no prisms, so the output is the input re-written), Draco, and a small hand-made file
# with the accessor features the sample lacks (sparse, normalized and quantized components, MAT4,
# byteStride, a primitive without indices).
"$cook" -i "$src" -o "$work/plain-embedded.gltf" --embed --height "$work/flat.png" 2>/dev/null
"$cook" -i "$src" -o "$work/plain-draco.glb" --draco --height "$work/flat.png" 2>/dev/null
cp "$src" "$work/plain-embedded.gltf" "$work/plain-draco.glb" "$work/cooked.glb" "$out/gltf/"
python3 - "$out/gltf/features.gltf" <<'PY'
import base64, json, struct, sys
b = bytearray()
def view(data, stride=None):
    global b
    while len(b) % 4: b.append(0)
    v = {"buffer": 0, "byteOffset": len(b), "byteLength": len(data)}
    if stride: v["byteStride"] = stride
    b += data
    views.append(v)
    return len(views) - 1
views = []
pos = struct.pack("<9h", 0, 0, 0, 32767, 0, 0, 0, 32767, 0)                  # SHORT positions
uv = struct.pack("<6B2x", 0, 0, 255, 0, 0, 255)                              # normalized UBYTE
nrm = b"".join(struct.pack("<3bx", 0, 0, 127) for _ in range(3))             # BYTE, stride 4
idx = struct.pack("<3H", 0, 1, 2)
sparse_i = struct.pack("<B", 1)
sparse_v = struct.pack("<3h", 16384, 16384, 0)                              # same type as the accessor
sparse_f = struct.pack("<6f", 1.0, 0.0, 0.0, 0.0, 1.0, 0.0)
mat = struct.pack("<16f", *[1 if i % 5 == 0 else 0 for i in range(16)])
doc = {
    "asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_mesh_quantization", "KHR_texture_transform"], "extensionsRequired": ["KHR_mesh_quantization"],
    "bufferViews": [], "accessors": [
        {"bufferView": view(pos), "componentType": 5122, "normalized": True, "count": 3, "type": "VEC3",
         "sparse": {"count": 1, "indices": {"bufferView": view(sparse_i), "componentType": 5121},
                    "values": {"bufferView": view(sparse_v)}}},
        {"bufferView": view(uv), "componentType": 5121, "normalized": True, "count": 3, "type": "VEC2"},
        {"bufferView": view(nrm, 4), "componentType": 5120, "normalized": True, "count": 3, "type": "VEC3"},
        {"bufferView": view(idx), "componentType": 5123, "count": 3, "type": "SCALAR"},
        {"bufferView": view(mat), "componentType": 5126, "count": 1, "type": "MAT4"},
        {"componentType": 5126, "count": 3, "type": "VEC3",
         "sparse": {"count": 2, "indices": {"bufferView": view(struct.pack("<2H", 1, 2)), "componentType": 5123},
                    "values": {"bufferView": view(sparse_f)}}},
    ],
    "meshes": [{"primitives": [
        {"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "NORMAL": 2}, "indices": 3, "material": 0},
        {"attributes": {"POSITION": 5, "TEXCOORD_1": 1}, "mode": 4, "material": 1}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 0}}},
                  {"name": "transformed", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 0,
                   "extensions": {"KHR_texture_transform": {"offset": [0.5, 0], "scale": [2, 2], "rotation": 0.3, "texCoord": 1}}}}}],
    "nodes": [{"mesh": 0, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}], "scenes": [{"nodes": [0]}], "scene": 0,
}
doc["bufferViews"] = views
doc["buffers"] = [{"byteLength": len(b), "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(b)).decode()}]
open(sys.argv[1], "w").write(json.dumps(doc))
PY
cp "$out/gltf/features.gltf" "$out/load/"
du -sh "$out"/* | sed 's/^/make-corpus: /'
