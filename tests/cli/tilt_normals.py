#!/usr/bin/env python3
"""Writes a copy of a GLB with every float VEC3 NORMAL tilted tangentially by up to ANGLE radians, as a
smooth function of the vertex position (so copies of one position along a UV seam tilt alike and stay
welded). Neighbouring extrusion directions then differ in tilt, which twists every slab of the shell.
Usage: tilt_normals.py IN.glb OUT.glb ANGLE"""
import math
import os
import struct
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import ppom_glb  # noqa: E402

src, dst, angle = sys.argv[1], sys.argv[2], float(sys.argv[3])
try:
    doc, binary = ppom_glb.read(src)
except ppom_glb.GlbError as e:
    sys.exit("tilt_normals.py: %s: %s" % (src, e))
if binary is None:
    sys.exit("tilt_normals.py: %s: not a GLB file with a BIN chunk" % src)
data = bytearray(binary)


def vec3s(accessor_index):
    """Byte offsets in the BIN chunk of every element of a float VEC3 accessor."""
    a = doc["accessors"][accessor_index]
    if a["componentType"] != 5126 or a["type"] != "VEC3":
        sys.exit("tilt_normals.py: %s: accessor %d is not float VEC3" % (src, accessor_index))
    view = doc["bufferViews"][a["bufferView"]]
    stride = view.get("byteStride", 12)
    base = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    return [base + i * stride for i in range(a["count"])]


def tilted(n, p):
    # A tangential direction varying smoothly over the surface: the cross product of the normal with a
    # position-dependent field, scaled so the tilt reaches ANGLE where the field is perpendicular.
    field = (math.sin(37 * p[0] + 11 * p[2]), math.cos(23 * p[2] - 13 * p[0]), math.sin(17 * p[1] + 5 * p[0]))
    t = (n[1] * field[2] - n[2] * field[1], n[2] * field[0] - n[0] * field[2], n[0] * field[1] - n[1] * field[0])
    d = [n[k] + math.tan(angle) * t[k] / math.sqrt(3) for k in range(3)]
    length = math.sqrt(sum(c * c for c in d))
    return [c / length for c in d]


for mesh in doc["meshes"]:
    for prim in mesh["primitives"]:
        attributes = prim["attributes"]
        if "NORMAL" not in attributes:
            continue
        for pos_at, nrm_at in zip(vec3s(attributes["POSITION"]), vec3s(attributes["NORMAL"])):
            p = struct.unpack_from("<3f", data, pos_at)
            n = struct.unpack_from("<3f", data, nrm_at)
            struct.pack_into("<3f", data, nrm_at, *tilted(n, p))
ppom_glb.write(dst, doc, data)
