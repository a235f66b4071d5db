#!/usr/bin/env python3
"""Checks the PPOM_prism_shell objects of glTF files against the extension's JSON schemas.

Usage: python3 scripts/check-extension-schema.py [--data] [--schemas DIR] FILE.gltf|FILE.glb...

For every file: validates the root extension object, each material's and each mesh primitive's
PPOM_prism_shell object against schemas/PPOM_prism_shell/schema/*.schema.json (JSON Schema draft
2020-12), then checks what a schema cannot see: indices in range, accessor types and counts, the
height map level chain and its bufferView sizes (2 bytes a texel for R16_UNORM, 1 for R8_UNORM),
the extension's place in extensionsUsed.
--data also reads the binary streams and checks their contents (sorted prism triangles, reciprocal
neighbour links, diagonal bits, height bounds order, unit extrusion directions, max-mip property;
pure Python, so it takes seconds per megatexel of height map).

Prints "FILE: ok (N objects)" or "FILE: K errors" followed by one "  POINTER: message" line per
error. Exits 0 when every file is ok, 1 when any has an error, 2 on a usage error.
Works with jsonschema 4.10 (RefResolver) and with newer releases (the referencing library).

This is deliberately a second, independent implementation of the checks that ppom-validate and the
runtime loader (runtime/src/validate.cpp) make. The cooker and the loader both take the stream
layout from one table (runtime/include/ppom/format.h) and share one glTF library, so a mistake
there would be written by one and accepted by the other without any C++ test noticing. This
checker is written from the specification (schemas/PPOM_prism_shell/README.md) and the JSON
schemas instead: its STREAMS table below is typed in from the spec on purpose, not generated from
format.h. Only the GLB container is read through the shared scripts/ppom_glb.py.
"""
import argparse
import base64
import json
import math
import sys
from array import array
from pathlib import Path
from urllib.parse import unquote

from jsonschema import Draft202012Validator

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))
import ppom_glb  # noqa: E402

EXT = "PPOM_prism_shell"
FORMAT_VERSIONS = (1, 2)  # version 2 adds R8_UNORM levels (the root schema checks which a file may use)
DEFAULT_SCHEMA_DIR = Path(__file__).resolve().parent.parent / "schemas" / EXT / "schema"
ROOT_SCHEMA = "glTF.PPOM_prism_shell.schema.json"
MATERIAL_SCHEMA = "material.PPOM_prism_shell.schema.json"
PRIMITIVE_SCHEMA = "mesh.primitive.PPOM_prism_shell.schema.json"

FLOAT, UNSIGNED_INT, UNSIGNED_SHORT, UNSIGNED_BYTE = 5126, 5125, 5123, 5121
COMPONENT_SIZE = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
COMPONENT_CODE = {5121: "B", 5123: "H", 5125: "I", 5126: "f"}
TYPE_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
COMPONENT_NAME = {FLOAT: "FLOAT", UNSIGNED_INT: "UNSIGNED_INT", UNSIGNED_SHORT: "UNSIGNED_SHORT", UNSIGNED_BYTE: "UNSIGNED_BYTE"}

# Accessor layout of each primitive stream: (type, componentType, per-vertex or per-prism).
STREAMS = {
    "extrusion": ("VEC3", FLOAT, "vertex"),
    "prismTriangles": ("SCALAR", UNSIGNED_INT, "prism"),
    "heightBounds": ("VEC2", UNSIGNED_SHORT, "prism"),
    "neighbors": ("VEC3", UNSIGNED_INT, "prism"),
    "slabDiagonals": ("SCALAR", UNSIGNED_BYTE, "prism"),
}

NEIGHBOR_BOUNDARY = 0xFFFFFFFF
NEIGHBOR_NON_MANIFOLD = 0xFFFFFFFE
NEIGHBOR_FLAT = 0xFFFFFFFD
NEIGHBOR_LINK_LIMIT = 0xFFFFFFFC  # links are below this; 0xFFFFFFFC itself is never written

WRAP_REPEAT, WRAP_CLAMP, WRAP_MIRROR = 10497, 33071, 33648

# Level texel formats: (bytes per texel, array type code). Texel values are compared within one
# map only, so the max-mip check reads them as stored (R8_UNORM v stands for 257 * v elsewhere).
LEVEL_FORMATS = {"R16_UNORM": (2, "H"), "R8_UNORM": (1, "B")}


# ---- schemas ------------------------------------------------------------------------------------

def load_schemas(folder):
    store = {}
    for path in sorted(folder.glob("*.schema.json")):
        schema = json.loads(path.read_text(encoding="utf-8"))
        Draft202012Validator.check_schema(schema)
        store[schema.get("$id", path.name)] = schema
    for name in (ROOT_SCHEMA, MATERIAL_SCHEMA, PRIMITIVE_SCHEMA):
        if name not in store:
            raise SystemExit(f"{folder}: missing {name}")
    return store


def make_validator(schema, store):
    """A Draft 2020-12 validator that resolves relative $refs (file names) from `store`."""
    try:
        from referencing import Registry, Resource
        from referencing.jsonschema import DRAFT202012
    except ImportError:  # jsonschema < 4.18 (Debian's 4.10): the RefResolver interface
        from jsonschema import RefResolver

        resolver = RefResolver(base_uri=schema["$id"], referrer=schema, store=dict(store))
        return Draft202012Validator(schema, resolver=resolver)
    registry = Registry().with_resources(
        (uri, Resource.from_contents(contents, default_specification=DRAFT202012)) for uri, contents in store.items()
    )
    return Draft202012Validator(schema, registry=registry)


# ---- reading files ------------------------------------------------------------------------------

def is_index(value):
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def pointer(*parts):
    return "/" + "/".join(str(p).replace("~", "~0").replace("/", "~1") for p in parts)


# ---- the checks ---------------------------------------------------------------------------------

class Checker:
    def __init__(self, path, doc, binary, validators, check_data):
        self.path = path
        self.doc = doc
        self.binary = binary
        self.validators = validators
        self.check_data = check_data
        self.errors = []
        self.objects = 0
        self.buffers = {}
        self.root_present = False
        self.height_map_count = None  # known when the root's heightMaps is an array, valid or not

    def error(self, where, message):
        self.errors.append((where, message))

    def array(self, name):
        value = self.doc.get(name, [])
        return value if isinstance(value, list) else []

    def validate(self, obj, schema_name, where):
        self.objects += 1
        found = sorted(self.validators[schema_name].iter_errors(obj), key=lambda e: list(map(str, e.absolute_path)))
        for e in found:
            self.error(where + "".join(pointer(p) for p in e.absolute_path), e.message)
        return not found

    # -- binary data (only with --data) --

    def buffer_bytes(self, index):
        if index in self.buffers:
            return self.buffers[index]
        buffers = self.array("buffers")
        data = None
        if index < len(buffers) and isinstance(buffers[index], dict):
            uri = buffers[index].get("uri")
            if uri is None:
                data = self.binary if index == 0 else None
            elif uri.startswith("data:"):
                head, _, payload = uri.partition(",")
                data = base64.b64decode(payload) if head.endswith(";base64") else unquote(payload).encode("latin-1")
            else:
                try:
                    data = (self.path.parent / unquote(uri)).read_bytes()
                except OSError as e:
                    self.error(pointer("buffers", index), f"cannot read buffer '{uri}': {e}")
        self.buffers[index] = data
        return data

    def view_bytes(self, view_index, where):
        view = self.array("bufferViews")[view_index]
        data = self.buffer_bytes(view.get("buffer", -1)) if is_index(view.get("buffer")) else None
        if data is None and "EXT_meshopt_compression" in view.get("extensions", {}):
            # This checker has no meshopt decoder; ppom-validate decodes such views.
            self.error(where, f"bufferView {view_index} is EXT_meshopt_compression-compressed: this checker reads only "
                              "plain views (check the file with ppom-validate, or a copy cooked without --meshopt)")
            return None
        if data is None:
            self.error(where, f"bufferView {view_index}: its buffer's bytes are not available")
            return None
        start, length = view.get("byteOffset", 0), view.get("byteLength", 0)
        if start + length > len(data):
            self.error(where, f"bufferView {view_index} lies outside its buffer ({start} + {length} > {len(data)})")
            return None
        return data[start:start + length]

    def read_accessor(self, index, where):
        """The accessor's components as a flat list (tightly packed, checked beforehand)."""
        accessor = self.array("accessors")[index]
        data = self.view_bytes(accessor["bufferView"], where)
        if data is None:
            return None
        values = array(COMPONENT_CODE[accessor["componentType"]])
        n = accessor["count"] * TYPE_COMPONENTS[accessor["type"]]
        start = accessor.get("byteOffset", 0)
        values.frombytes(data[start:start + n * values.itemsize])
        if sys.byteorder != "little":
            values.byteswap()
        return values

    # -- root --

    def check_root(self):
        root_ext = self.doc.get("extensions", {}).get(EXT) if isinstance(self.doc.get("extensions"), dict) else None
        where = pointer("extensions", EXT)
        self.root_present = root_ext is not None
        if root_ext is None:
            return None
        if isinstance(root_ext, dict) and isinstance(root_ext.get("heightMaps"), list):
            self.height_map_count = len(root_ext["heightMaps"])
        if not self.validate(root_ext, ROOT_SCHEMA, where):
            return None
        views = self.array("bufferViews")
        for i, heightmap in enumerate(root_ext["heightMaps"]):
            hw = where + pointer("heightMaps", i)
            w, h = heightmap["width"], heightmap["height"]
            chain = [(w, h)]
            while chain[-1] != (1, 1):
                cw, ch = chain[-1]
                chain.append((max(1, cw // 2), max(1, ch // 2)))
            levels = heightmap["levels"]
            texel_bytes, texel_code = LEVEL_FORMATS[heightmap["format"]]
            if len(levels) != len(chain):
                self.error(hw + "/levels", f"{len(levels)} levels, expected {len(chain)} for {w} x {h} down to 1 x 1")
            level_data = []
            for k, (level, (lw, lh)) in enumerate(zip(levels, chain)):
                lwhere = hw + pointer("levels", k, "bufferView")
                v = level["bufferView"]
                if v >= len(views) or not isinstance(views[v], dict):
                    self.error(lwhere, f"bufferView {v} out of range ({len(views)} bufferViews)")
                    level_data = None
                    continue
                view = views[v]
                if view.get("byteLength") != lw * lh * texel_bytes:
                    self.error(lwhere, f"bufferView {v} byteLength {view.get('byteLength')}, expected {lw * lh * texel_bytes} "
                                       f"for level {k} of {lw} x {lh} {heightmap['format']} texels")
                    level_data = None
                if "byteStride" in view:
                    self.error(lwhere, f"bufferView {v} has a byteStride; level texels are tightly packed")
                if view.get("byteOffset", 0) % texel_bytes:
                    self.error(lwhere, f"bufferView {v} byteOffset is odd; uint16 texels need 2-byte alignment")
                if self.check_data and level_data is not None:
                    data = self.view_bytes(v, lwhere)
                    if data is None:
                        level_data = None
                        continue
                    texels = array(texel_code)
                    texels.frombytes(data)
                    if sys.byteorder != "little":
                        texels.byteswap()
                    level_data.append((lw, lh, texels))
            if self.check_data and level_data and len(level_data) == len(chain):
                self.check_max_mip(level_data, heightmap["wrapS"], heightmap["wrapT"], hw)
        return root_ext

    def check_max_mip(self, levels, wrap_s, wrap_t, where):
        for k in range(1, len(levels)):
            fw, fh, fine = levels[k - 1]
            cw, ch, coarse = levels[k]
            dilate = k == 1
            cols = [covered_span(x, fw, cw, dilate) for x in range(cw)]
            rows = [covered_span(y, fh, ch, dilate) for y in range(ch)]
            row_max = []
            for y in range(fh):
                line = fine[y * fw:(y + 1) * fw]
                row_max.append([max(line[wrap(i, fw, wrap_s)] for i in range(a, b + 1)) for a, b in cols])
            bad = 0
            for y, (a, b) in enumerate(rows):
                for x in range(cw):
                    need = max(row_max[wrap(j, fh, wrap_t)][x] for j in range(a, b + 1))
                    if coarse[y * cw + x] < need:
                        if bad == 0:
                            self.error(where + pointer("levels", k),
                                       f"texel ({x}, {y}) = {coarse[y * cw + x]} is below {need}, the maximum of the "
                                       f"level-{k - 1} texels {'a bilinear sample in its footprint reads' if dilate else 'it covers'}")
                        bad += 1
            if bad > 1:
                self.error(where + pointer("levels", k), f"{bad} texels in all fall below the texels they cover")

    # -- materials --

    def check_materials(self):
        extended = set()
        for i, material in enumerate(self.array("materials")):
            ext = material.get("extensions", {}).get(EXT) if isinstance(material, dict) and isinstance(material.get("extensions"), dict) else None
            if ext is None:
                continue
            extended.add(i)
            where = pointer("materials", i, "extensions", EXT)
            if not self.validate(ext, MATERIAL_SCHEMA, where):
                continue
            if self.height_map_count is not None and ext["heightMap"] >= self.height_map_count:
                self.error(where + "/heightMap", f"height map {ext['heightMap']} out of range ({self.height_map_count} height maps)")
        return extended

    # -- primitives --

    def accessor_for(self, index, where, name):
        accessors = self.array("accessors")
        if not is_index(index) or index >= len(accessors) or not isinstance(accessors[index], dict):
            self.error(where, f"{name}: accessor {index} out of range ({len(accessors)} accessors)")
            return None
        return accessors[index]

    def check_stream(self, name, index, where):
        """Checks one extension accessor's declaration; returns (count, readable with --data) or None."""
        accessor = self.accessor_for(index, where, name)
        if accessor is None:
            return None
        want_type, want_component, _ = STREAMS[name]
        ok = True
        if accessor.get("type") != want_type or accessor.get("componentType") != want_component:
            self.error(where, f"accessor {index} is {accessor.get('type')} {COMPONENT_NAME.get(accessor.get('componentType'), accessor.get('componentType'))}, "
                              f"expected {want_type} {COMPONENT_NAME[want_component]}")
            ok = False
        if accessor.get("normalized", False):
            self.error(where, f"accessor {index} is normalized; the stream holds plain values")
        if "sparse" in accessor:
            self.error(where, f"accessor {index} is sparse; the stream must be stored in full")
            ok = False
        count = accessor.get("count")
        if not is_index(count) or count < 1:
            self.error(where, f"accessor {index} count {count}: glTF 2.0 requires an integer count >= 1")
            return None
        views = self.array("bufferViews")
        view_index = accessor.get("bufferView")
        if not is_index(view_index) or view_index >= len(views) or not isinstance(views[view_index], dict):
            self.error(where, f"accessor {index}: bufferView {view_index} missing or out of range ({len(views)} bufferViews)")
            return count, False
        view = views[view_index]
        if ok:
            element = TYPE_COMPONENTS[want_type] * COMPONENT_SIZE[want_component]
            stride = view.get("byteStride", element)
            if stride != element:
                self.error(where, f"accessor {index}: bufferView {view_index} byteStride {stride}; streams are tightly packed ({element} bytes)")
            need = accessor.get("byteOffset", 0) + count * element
            if need > view.get("byteLength", 0):
                self.error(where, f"accessor {index} needs {need} bytes, bufferView {view_index} has {view.get('byteLength')}")
            else:
                return count, True
        return count, False

    def check_primitives(self, extended_materials):
        materials = self.array("materials")
        for m, mesh in enumerate(self.array("meshes")):
            primitives = mesh.get("primitives", []) if isinstance(mesh, dict) else []
            for p, primitive in enumerate(primitives):
                exts = primitive.get("extensions") if isinstance(primitive, dict) else None
                ext = exts.get(EXT) if isinstance(exts, dict) else None
                if ext is None:
                    continue
                base = pointer("meshes", m, "primitives", p)
                where = base + pointer("extensions", EXT)
                if not self.validate(ext, PRIMITIVE_SCHEMA, where):
                    continue
                if primitive.get("mode", 4) != 4:
                    self.error(base + "/mode", f"mode {primitive.get('mode')}; a prism shell needs TRIANGLES (4)")
                material_ext = None
                material = primitive.get("material")
                if not is_index(material) or material >= len(materials):
                    self.error(base + "/material", f"material {material} missing or out of range; a prism shell needs a "
                                                   f"material with the extension")
                elif material not in extended_materials:
                    self.error(base + "/material", f"material {material} has no {EXT} extension")
                else:
                    material_ext = materials[material]["extensions"][EXT]
                attributes = primitive.get("attributes", {}) if isinstance(primitive.get("attributes"), dict) else {}
                if isinstance(material_ext, dict) and is_index(material_ext.get("texCoord")):
                    uv = f"TEXCOORD_{material_ext['texCoord']}"
                    if uv not in attributes:
                        self.error(base + "/attributes", f"no {uv}, which the material's height map is sampled with")
                positions = self.accessor_for(attributes.get("POSITION"), base + "/attributes/POSITION", "POSITION")
                counts, readable = {}, {}
                for name in STREAMS:
                    result = self.check_stream(name, ext[name], where + "/" + name)
                    if result is not None:
                        counts[name], readable[name] = result
                if positions is not None and "extrusion" in counts and counts["extrusion"] != positions.get("count"):
                    self.error(where + "/extrusion", f"count {counts['extrusion']} differs from the POSITION count "
                                                     f"{positions.get('count')}")
                prism_counts = {name: counts[name] for name in STREAMS if STREAMS[name][2] == "prism" and name in counts}
                if len(set(prism_counts.values())) > 1:
                    self.error(where, "per-prism streams differ in count: " +
                               ", ".join(f"{n} {c}" for n, c in prism_counts.items()))
                triangles = self.triangle_count(primitive, positions, base)
                prisms = prism_counts.get("prismTriangles")
                if triangles is not None and prisms is not None and prisms > triangles:
                    self.error(where + "/prismTriangles", f"{prisms} prisms but the primitive has {triangles} triangles")
                if self.check_data and len(prism_counts) == 4 and len(set(prism_counts.values())) == 1 and len(readable) == len(STREAMS) \
                        and all(readable.values()):
                    self.check_streams(ext, where, prisms, triangles)

    def triangle_count(self, primitive, positions, base):
        if "indices" in primitive:
            accessor = self.accessor_for(primitive["indices"], base + "/indices", "indices")
            return accessor.get("count", 0) // 3 if accessor else None
        return positions.get("count", 0) // 3 if positions else None

    def check_streams(self, ext, where, prisms, triangles):
        extrusion = self.read_accessor(ext["extrusion"], where + "/extrusion")
        tris = self.read_accessor(ext["prismTriangles"], where + "/prismTriangles")
        bounds = self.read_accessor(ext["heightBounds"], where + "/heightBounds")
        links = self.read_accessor(ext["neighbors"], where + "/neighbors")
        diagonals = self.read_accessor(ext["slabDiagonals"], where + "/slabDiagonals")
        if None in (extrusion, tris, bounds, links, diagonals):
            return
        for v in range(len(extrusion) // 3):
            x, y, z = extrusion[3 * v:3 * v + 3]
            length = math.sqrt(x * x + y * y + z * z) if all(map(math.isfinite, (x, y, z))) else float("nan")
            if not (abs(length - 1.0) <= 1e-5 or length == 0.0):
                self.error(where + "/extrusion", f"vertex {v}: direction of length {length}, expected unit (or zero)")
                break
        for i in range(prisms):
            if i and tris[i] <= tris[i - 1]:
                self.error(where + "/prismTriangles", f"prism {i}: triangle {tris[i]} does not follow {tris[i - 1]} in ascending order")
                break
        if triangles is not None and prisms and tris[prisms - 1] >= triangles:
            self.error(where + "/prismTriangles", f"triangle {tris[prisms - 1]} out of range ({triangles} triangles)")
        for i in range(prisms):
            if bounds[2 * i] > bounds[2 * i + 1]:
                self.error(where + "/heightBounds", f"prism {i}: minimum {bounds[2 * i]} above maximum {bounds[2 * i + 1]}")
                break
        for i in range(prisms):
            if diagonals[i] > 7:
                self.error(where + "/slabDiagonals", f"prism {i}: value {diagonals[i]} has bits above bit 2 set")
                break
        reported = 0
        for i in range(prisms):
            for k in range(3):
                value = links[3 * i + k]
                problem = None
                if value >= NEIGHBOR_LINK_LIMIT:
                    if value not in (NEIGHBOR_BOUNDARY, NEIGHBOR_NON_MANIFOLD, NEIGHBOR_FLAT):
                        problem = f"value {value:#x} is neither a link nor a sentinel"
                else:
                    other, edge = value >> 2, value & 3
                    if other >= prisms or edge > 2:
                        problem = f"link to prism {other} edge {edge} out of range"
                    elif links[3 * other + edge] != (i << 2 | k):
                        problem = f"link to prism {other} edge {edge} is not returned ({links[3 * other + edge]:#x})"
                if problem:
                    if reported < 5:
                        self.error(where + "/neighbors", f"prism {i} edge {k}: {problem}")
                    reported += 1
        if reported > 5:
            self.error(where + "/neighbors", f"{reported} bad neighbour entries in all")

    def run(self):
        self.check_root()
        extended = self.check_materials()
        self.check_primitives(extended)
        used = self.doc.get("extensionsUsed", [])
        required = self.doc.get("extensionsRequired", [])
        if self.objects and (not isinstance(used, list) or EXT not in used):
            self.error("/extensionsUsed", f"{EXT} is used but not listed in extensionsUsed")
        if isinstance(required, list) and EXT in required:
            self.error("/extensionsRequired", f"{EXT} is listed in extensionsRequired; the base mesh is its fallback, "
                                              "so it belongs in extensionsUsed only")
        if self.objects == 0:
            self.error("/", f"no {EXT} objects in the asset")
        elif not self.root_present:
            self.error(pointer("extensions", EXT), "missing: materials or primitives use the extension without the root object")


def covered_span(i, fine, coarse, dilate):
    """Finer-level texel range [first, last] that coarse texel i covers (as the cooker's coveredSpan)."""
    if dilate:  # every texel a bilinear sample of level 0 inside the footprint reads
        return (2 * i * fine - coarse) // (2 * coarse), (2 * (i + 1) * fine - coarse) // (2 * coarse) + 1
    return i * fine // coarse, ((i + 1) * fine + coarse - 1) // coarse - 1


def wrap(i, n, mode):
    if mode == WRAP_CLAMP:
        return min(max(i, 0), n - 1)
    if mode == WRAP_MIRROR:
        m = i % (2 * n)
        return m if m < n else 2 * n - 1 - m
    return i % n


def main():
    parser = argparse.ArgumentParser(description="Validates PPOM_prism_shell objects in glTF/GLB files.")
    parser.add_argument("files", nargs="+", metavar="FILE", help=".gltf or .glb file")
    parser.add_argument("--data", action="store_true", help="also check the contents of the binary streams")
    parser.add_argument("--schemas", type=Path, default=DEFAULT_SCHEMA_DIR, help="schema folder (default: %(default)s)")
    args = parser.parse_args()

    store = load_schemas(args.schemas)
    validators = {name: make_validator(store[name], store) for name in (ROOT_SCHEMA, MATERIAL_SCHEMA, PRIMITIVE_SCHEMA)}
    failed = False
    for name in args.files:
        path = Path(name)
        try:
            doc, binary = ppom_glb.read(path)
        except (OSError, ppom_glb.GlbError) as e:
            print(f"{name}: 1 error\n  /: {e}")
            failed = True
            continue
        if not isinstance(doc, dict):
            print(f"{name}: 1 error\n  /: the glTF JSON is not an object")
            failed = True
            continue
        checker = Checker(path, doc, binary, validators, args.data)
        try:
            checker.run()
        except (KeyError, TypeError, ValueError, IndexError, AttributeError) as e:
            checker.error("/", f"malformed glTF, checking stopped: {type(e).__name__}: {e}")
        if checker.errors:
            failed = True
            print(f"{name}: {len(checker.errors)} error{'s' if len(checker.errors) != 1 else ''}")
            for where, message in checker.errors:
                print(f"  {where}: {message}")
        else:
            print(f"{name}: ok ({checker.objects} object{'s' if checker.objects != 1 else ''})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
