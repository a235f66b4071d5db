#!/usr/bin/env python3
"""Compares shader interfaces of OpenGL SPIR-V modules (glslangValidator -G output).

  compare_interface.py twin NATIVE.spv CROSS.spv
      CROSS (a cross-compiled HLSL entry) must present the interface of NATIVE (its GLSL twin):
      the same uniform blocks and storage buffers at the same bindings, with the same memory
      layout (block size, member order, offsets, strides, matrix layout; a storage block of
      scalars equals a runtime array of them), every sampler of CROSS at a sampler binding of
      NATIVE (SPIRV-Cross only makes combined samplers for the texture/sampler pairs a stage uses,
      so an unused one may be missing), and the same stage inputs and outputs by location (type,
      flat).
  compare_interface.py link VERT.spv FRAG.spv
      Every input of FRAG is an output of VERT at its location, with the same type and flat.
  compare_interface.py dump X.spv
      Prints the normalised interface.

Prints the differences and exits 1 when there are any. Needs spirv-cross (--reflect) and spirv-dis.
"""
import json
import re
import subprocess
import sys


def reflect(path):
    out = subprocess.run(["spirv-cross", path, "--reflect"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def flat_locations(path):
    """{(storage, location)} of Flat-decorated stage variables."""
    dis = subprocess.run(["spirv-dis", "--raw-id", path], check=True, capture_output=True, text=True).stdout
    loc, flat, storage = {}, set(), {}
    for line in dis.splitlines():
        m = re.match(r"\s*OpDecorate %(\d+) Location (\d+)", line)
        if m:
            loc[m.group(1)] = int(m.group(2))
        m = re.match(r"\s*OpDecorate %(\d+) Flat\b", line)
        if m:
            flat.add(m.group(1))
        m = re.match(r"\s*%(\d+) = OpVariable %\d+ (Input|Output)\b", line)
        if m:
            storage[m.group(1)] = m.group(2)
    return {(storage.get(v), loc[v]) for v in flat if v in loc}


def block_layout(types, type_name):
    """Members as (offset, type, array, array_stride, matrix_stride, row_major); a block that is only
    scalars of one type at a constant stride from offset 0 is the same memory as a runtime array of
    them, so both normalise to ('array', type, stride). A block whose one member is a struct at
    offset 0 (GLSL's uniform PpomFrameBlock { PpomFrame ppomFrame; }) is the struct's memory (HLSL's
    ConstantBuffer<PpomFrame>), so it normalises to the struct's layout."""
    members = types[type_name]["members"]
    if (len(members) == 1 and members[0]["type"] in types and members[0].get("offset", 0) == 0
            and not members[0].get("array")):
        return block_layout(types, members[0]["type"])
    rows = [(m.get("offset"), m["type"], tuple(m.get("array", ())), m.get("array_stride"), m.get("matrix_stride"),
             bool(m.get("row_major", False))) for m in members]
    scalars = ("float", "int", "uint")
    if len(rows) == 1 and rows[0][0] == 0 and rows[0][1] in scalars and rows[0][2] == (0,):
        return ("array", rows[0][1], rows[0][3])
    if rows and all(r[1] == rows[0][1] and r[1] in scalars and not r[2] for r in rows):
        stride = 4
        if all(r[0] == i * stride for i, r in enumerate(rows)):
            return ("array", rows[0][1], stride)
    return ("members", tuple((m["name"],) + r for m, r in zip(members, rows)))


def interface(path):
    d = reflect(path)
    types = d.get("types", {})
    res = {}
    for u in d.get("ubos", []):
        res.setdefault(("uniform", u["binding"]), set()).add(
            ("std140 block", u.get("block_size"), block_layout(types, u["type"])))
    for s in d.get("ssbos", []):
        layout = block_layout(types, s["type"])
        res.setdefault(("buffer", s["binding"]), set()).add(
            ("readonly" if s.get("readonly") else "read-write", layout))
    for t in d.get("textures", []):
        res.setdefault(("sampler", t["binding"]), set()).add((t["type"],))
    flat = flat_locations(path)
    io = {}
    for kind, storage in (("inputs", "Input"), ("outputs", "Output")):
        for v in d.get(kind, []):
            if "location" in v:
                io[(storage, v["location"])] = (v["type"], (storage, v["location"]) in flat)
    return res, io


def layout_lines(value):
    """A resource's layouts, one block member a line."""
    lines = []
    for v in sorted(value):
        if isinstance(v[-1], tuple) and v[-1] and v[-1][0] == "members":
            head = " ".join(str(x) for x in v[:-1])
            for m in v[-1][1]:
                name, offset, typ, array, array_stride, matrix_stride, row_major = m
                lines.append("%s: %s %s%s offset %s%s%s%s" % (
                    head, typ, name, "".join("[%s]" % (a or "") for a in array), offset,
                    " array_stride %s" % array_stride if array_stride else "",
                    " matrix_stride %s" % matrix_stride if matrix_stride else "", " row_major" if row_major else ""))
        else:
            lines.append(str(v))
    return lines


def describe(key, value):
    return "%s %s: %s" % (key[0], key[1], sorted(value) if isinstance(value, set) else value)


def twin(native_path, cross_path):
    nres, nio = interface(native_path)
    cres, cio = interface(cross_path)
    problems = []
    for key in sorted(set(nres) | set(cres)):
        if key not in nres:
            problems.append("only in the cross-compiled shader: " + describe(key, cres[key]))
        elif key not in cres:
            if key[0] != "sampler":
                problems.append("missing in the cross-compiled shader: " + describe(key, nres[key]))
        elif cres[key] != nres[key]:
            problems.append("differs at %s %s:" % key)
            problems += ["  native         " + line for line in layout_lines(nres[key])]
            problems += ["  cross-compiled " + line for line in layout_lines(cres[key])]
    for key in sorted(set(nio) | set(cio)):
        if nio.get(key) != cio.get(key):
            problems.append("%s location %d: native %s, cross-compiled %s" % (key[0], key[1], nio.get(key),
                                                                              cio.get(key)))
    return problems


def link(vert_path, frag_path):
    _, vio = interface(vert_path)
    _, fio = interface(frag_path)
    problems = []
    for (storage, location), value in sorted(fio.items()):
        if storage != "Input":
            continue
        out = vio.get(("Output", location))
        if out != value:
            problems.append("fragment input location %d %s, vertex output %s" % (location, value, out))
    return problems


def main(argv):
    if len(argv) == 3 and argv[0] == "twin":
        problems = twin(argv[1], argv[2])
    elif len(argv) == 3 and argv[0] == "link":
        problems = link(argv[1], argv[2])
    elif len(argv) == 2 and argv[0] == "dump":
        res, io = interface(argv[1])
        for key in sorted(res):
            for line in layout_lines(res[key]):
                print("%s %s: %s" % (key[0], key[1], line))
        for key in sorted(io):
            print("%s location %d: %s%s" % (key[0], key[1], io[key][0], " flat" if io[key][1] else ""))
        return 0
    else:
        print(__doc__, file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
