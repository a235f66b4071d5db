#!/usr/bin/env python3
"""Writes a copy of a GLB whose root nodes are moved by a translation (x,y,z), leaving the binary chunk
as it is: the cooked shell stays in mesh-local coordinates and the node puts it far from the origin.
Usage: translate_glb.py IN.glb OUT.glb X,Y,Z"""
import json
import struct
import sys

src, dst = sys.argv[1], sys.argv[2]
offset = [float(c) for c in sys.argv[3].split(",")]
data = open(src, "rb").read()
magic, version, _ = struct.unpack_from("<III", data, 0)
json_length, json_type = struct.unpack_from("<II", data, 12)
if magic != 0x46546C67 or version != 2 or json_type != 0x4E4F534A:
    sys.exit("translate_glb.py: %s: not a GLB 2.0 file with a JSON chunk first" % src)
doc = json.loads(data[20:20 + json_length])
binary_chunks = data[20 + json_length:]
scene = doc["scenes"][doc.get("scene", 0)]
for n in scene["nodes"]:
    node = doc["nodes"][n]
    if "matrix" in node:
        sys.exit("translate_glb.py: %s: node %d has a matrix; only TRS nodes are moved" % (src, n))
    node["translation"] = [a + b for a, b in zip(node.get("translation", [0, 0, 0]), offset)]
text = json.dumps(doc, separators=(",", ":")).encode()
text += b" " * (-len(text) % 4)  # GLB chunks are 4-byte aligned; JSON pads with spaces
total = 12 + 8 + len(text) + len(binary_chunks)
with open(dst, "wb") as out:
    out.write(struct.pack("<III", magic, version, total) + struct.pack("<II", len(text), json_type) + text + binary_chunks)
