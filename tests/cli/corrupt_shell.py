#!/usr/bin/env python3
"""Writes a copy of a cooked GLB with edits to the first primitive's PPOM_prism_shell streams, to make
files that ppom-validate must reject.
Usage: corrupt_shell.py IN.glb OUT.glb EDIT...
  STREAM.count=N        sets the stream accessor's count (its bufferView stays as it is)
  STREAM[I]=VALUE       sets component I of the stream (flat: element * components + component)"""
import os
import re
import struct
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import ppom_glb  # noqa: E402

COMPONENT_FORMAT = {5121: "<B", 5123: "<H", 5125: "<I", 5126: "<f"}

src, dst, edits = sys.argv[1], sys.argv[2], sys.argv[3:]
doc, binary = ppom_glb.read(src)
data = bytearray(binary)
ext = doc["meshes"][0]["primitives"][0]["extensions"]["PPOM_prism_shell"]
for edit in edits:
    m = re.fullmatch(r"(\w+)(?:\.count=(\d+)|\[(\d+)\]=(\w+))", edit)
    if not m or m.group(1) not in ext:
        sys.exit(f"corrupt_shell.py: bad edit '{edit}'")
    accessor = doc["accessors"][ext[m.group(1)]]
    if m.group(2) is not None:
        accessor["count"] = int(m.group(2))
        continue
    view = doc["bufferViews"][accessor["bufferView"]]
    fmt = COMPONENT_FORMAT[accessor["componentType"]]
    at = view.get("byteOffset", 0) + accessor.get("byteOffset", 0) + int(m.group(3)) * struct.calcsize(fmt)
    struct.pack_into(fmt, data, at, int(m.group(4), 0))
ppom_glb.write(dst, doc, data)
