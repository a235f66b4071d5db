#!/usr/bin/env python3
"""binding-table.py - the shader pack's binding table, from shaders/frame/ppom_bindings.h (where
each resource binds) and ppom_resources.h (what each resource is), checked against SPIR-V modules
and written as JSON.

  binding-table.py SHADER_DIR [--backend-table BINDINGS.h] [--check MODULE.spv ...] [--out TABLE.json]

--backend-table: the C++ table the backends build their layouts from
(runtime/include/ppom/bindings.h): every resource must be there under the same entry and kind,
and its "filledBy" text goes into the JSON.

With --check, every resource of every module (spirv-cross --reflect) must sit at its table entry's
set and binding, with the table's descriptor type, and no two resources of a module may share a
set and binding: the build fails (exit 1) on a colliding or missing binding, naming the module and
the resource. The JSON lists every resource: its name, set, binding, type, the stages whose modules declare it
(what a binding layout's visibility must cover), the OpenGL binding point, the Direct3D 12 register and what fills it.
"""
import argparse
import json
import os
import re
import subprocess
import sys

KINDS = {  # declaration macro -> (table type, reflection section, GL namespace, D3D12 register class)
    "PPOM_UNIFORM_BLOCK": ("uniform-buffer", "ubos", "uniform-buffer binding", "b"),
    "PPOM_BUFFER": ("storage-buffer-read-only", "ssbos", "shader-storage-buffer binding", "t"),
    "PPOM_COUNTER_BUFFER": ("storage-buffer", "ssbos", "shader-storage-buffer binding", "u"),
    "PPOM_TEXTURE2D": ("combined-image-sampler", "textures", "texture unit", "t"),
}


def parse_bindings(path):
    """{R: {set, binding, gl, description}} from the PPOM_SET_R / PPOM_BINDING_R / PPOM_GL_R lines."""
    entries, comment = {}, ""
    for line in open(path, encoding="utf-8"):
        m = re.match(r"#define PPOM_(SET|BINDING|GL)_([A-Z_]+) (\d+)(?:\s*//\s*(.*))?", line)
        if m:
            field, name, value, note = m.group(1).lower(), m.group(2), int(m.group(3)), m.group(4)
            entry = entries.setdefault(name, {"description": comment})
            entry[field] = value
            if note:
                entry["description"] = (entry["description"] + "; " if entry["description"] else "") + note
        elif line.startswith("//") and not line.startswith("// --"):
            comment = line[2:].strip()
        elif not line.strip():
            comment = ""
    return {k: v for k, v in entries.items() if {"set", "binding", "gl"} <= v.keys()}


def parse_resources(path, bindings):
    """The table: one entry per declaration of ppom_resources.h, placed by ppom_bindings.h."""
    text = open(path, encoding="utf-8").read()
    table = []
    for macro, args in re.findall(r"^(PPOM_UNIFORM_BLOCK|PPOM_COUNTER_BUFFER|PPOM_BUFFER|PPOM_TEXTURE2D)\(([^)]*)\)", text, re.M):
        a = [x.strip() for x in args.split(",")]
        if macro == "PPOM_UNIFORM_BLOCK":
            block, slot, name = a[0] + "Block", a[1], a[2]
        elif macro == "PPOM_BUFFER":
            block, slot, name = a[0], a[1], a[3]
        elif macro == "PPOM_COUNTER_BUFFER":
            block, slot, name = a[0], a[1], a[2]
        else:
            block, slot, name = a[0], a[1], a[0]
        if slot not in bindings:
            sys.exit(f"binding-table: {path}: {name} names {slot}, which ppom_bindings.h does not place")
        b = bindings[slot]
        kind, section, gl_namespace, register = KINDS[macro]
        table.append({
            "name": name, "block": block, "entry": slot, "set": b["set"], "binding": b["binding"], "type": kind,
            "stages": [], "gl": {"namespace": gl_namespace, "binding": b["gl"]},
            "d3d12": {"register": f"{register}{b['binding']}", "space": b["set"]}
                     | ({"sampler": f"s{b['binding']}"} if macro == "PPOM_TEXTURE2D" else {}),
            "description": b["description"], "_section": section,
        })
    places = {}
    for e in table:
        other = places.setdefault((e["set"], e["binding"]), e["name"])
        if other != e["name"]:
            sys.exit(f"binding-table: {other} and {e['name']} share set {e['set']} binding {e['binding']}")
    return table


CPP_KINDS = {"UniformBlock": "uniform-buffer", "ReadOnlyBuffer": "storage-buffer-read-only",
             "ReadWriteBuffer": "storage-buffer", "Texture": "combined-image-sampler"}


def add_backend_table(path, table):
    """Problems between the C++ table and the shader declarations; fills each entry's filledBy."""
    rows = {name: (slot, kind, fills) for name, slot, kind, fills in
            re.findall(r'PPOM_RESOURCE\("(\w+)", (\w+), (\w+), "([^"]*)"\)', open(path, encoding="utf-8").read())}
    problems = []
    for e in table:
        row = rows.pop(e["name"], None)
        if row is None:
            problems.append(f"{e['name']} is declared by the shaders but missing from {path}")
        elif row[0] != e["entry"] or CPP_KINDS.get(row[1]) != e["type"]:
            problems.append(f"{e['name']}: {path} has {row[0]} {row[1]}, the shaders {e['entry']} {e['type']}")
        else:
            e["filledBy"] = row[2]
    problems += [f"{name} is in {path} but no shader declares it" for name in rows]
    return problems


def reflect(module):
    out = subprocess.run(["spirv-cross", module, "--reflect"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"binding-table: spirv-cross cannot reflect {module}: {out.stderr.strip()}")
    return json.loads(out.stdout)


def check_module(module, table):
    """The problems of one module, and the table entries it uses."""
    r = reflect(module)
    problems, used, seen = [], [], {}
    by_place = {(e["set"], e["binding"]): e for e in table}
    for section in ("ubos", "ssbos", "textures", "separate_images", "separate_samplers", "images", "push_constants"):
        for res in r.get(section, []):
            name = res.get("name", "?")
            if "set" not in res or "binding" not in res:
                problems.append(f"{name} ({section}) has no set/binding")
                continue
            place = (res["set"], res["binding"])
            if place in seen:
                problems.append(f"{name} ({section}) collides with {seen[place]} at set {place[0]} binding {place[1]}")
                continue
            seen[place] = f"{name} ({section})"
            entry = by_place.get(place)
            if entry is None:
                problems.append(f"{name} ({section}) at set {place[0]} binding {place[1]} is not in the binding table")
            elif section != entry["_section"] or name not in (entry["name"], entry["block"]):
                problems.append(f"{name} ({section}) at set {place[0]} binding {place[1]}: the table has {entry['name']} "
                                f"({entry['type']}) there")
            else:
                used.append(entry)
    return problems, used


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("shader_dir")
    parser.add_argument("--backend-table")
    parser.add_argument("--check", nargs="*", default=[])
    parser.add_argument("--out")
    args = parser.parse_args()
    frame = os.path.join(args.shader_dir, "frame")
    table = parse_resources(os.path.join(frame, "ppom_resources.h"), parse_bindings(os.path.join(frame, "ppom_bindings.h")))
    failed = False
    if args.backend_table:
        for p in add_backend_table(args.backend_table, table):
            print(f"binding-table: {p}", file=sys.stderr)
            failed = True
    for module in args.check:
        problems, used = check_module(module, table)
        for p in problems:
            print(f"binding-table: {module}: {p}", file=sys.stderr)
        failed |= bool(problems)
        # The stages whose modules declare the resource (unoptimised, glslang keeps every declared
        # one): a descriptor set layout's visibility must cover them.
        stage = "vertex" if ".vert" in os.path.basename(module) else "fragment"
        for e in used:
            if stage not in e["stages"]:
                e["stages"].append(stage)
    if failed:
        return 1
    if args.out:
        for e in table:
            del e["_section"]
            e["stages"].sort(key=["vertex", "fragment"].index)
        doc = {"about": "Where the ppom shader pack binds its resources (shaders/frame/ppom_bindings.h). Vulkan: set and "
                        "binding; Direct3D 12: register and space; OpenGL: binding point in its namespace.",
               "sets": {"0": "per draw (an instance of a primitive) and pass", "1": "per primitive"},
               "resources": table}
        tmp = args.out + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            json.dump(doc, f, indent=2)
            f.write("\n")
        os.replace(tmp, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
