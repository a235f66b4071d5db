#!/usr/bin/env python3
"""Writes a copy of a GLB whose root nodes are moved by a translation (x,y,z), leaving the binary chunk
as it is: the cooked shell stays in mesh-local coordinates and the node puts it far from the origin.
Usage: translate_glb.py IN.glb OUT.glb X,Y,Z"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import ppom_glb  # noqa: E402

src, dst = sys.argv[1], sys.argv[2]
offset = [float(c) for c in sys.argv[3].split(",")]
try:
    doc, binary = ppom_glb.read(src)
except ppom_glb.GlbError as e:
    sys.exit("translate_glb.py: %s: %s" % (src, e))
scene = doc["scenes"][doc.get("scene", 0)]
for n in scene["nodes"]:
    node = doc["nodes"][n]
    if "matrix" in node:
        sys.exit("translate_glb.py: %s: node %d has a matrix; only TRS nodes are moved" % (src, n))
    node["translation"] = [a + b for a, b in zip(node.get("translation", [0, 0, 0]), offset)]
ppom_glb.write(dst, doc, binary)
