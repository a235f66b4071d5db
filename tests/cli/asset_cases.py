"""asset_cases - small glTF inputs, one per class of valid (and a few invalid) glTF that ppom-cook once
refused or cooked into an invalid file (issue 12, parts 2 and 3). Each case is written into a folder by
write_cases(); asset_cases_test.py cooks them and checks the results.

Every input is built here from numbers (no binary fixtures): a plane grid or a UV sphere whose pole rows
are quads collapsed to triangles, a one-texel PNG writer for images and height maps, and GLB packing
through scripts/ppom_glb.py.
"""
import base64
import json
import math
import os
import struct
import sys
import zlib

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import ppom_glb  # noqa: E402

# The smallest lossless WebP (1x1), as feature-detection code has long used it.
WEBP_1X1 = base64.b64decode("UklGRhoAAABXRUJQVlA4TA0AAAAvAAAAEAcQERGIiP4HAA==")


def image_format(data):
    """The MIME type of an image by its signature, None for no known format."""
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        return "image/png"
    if data[:3] == b"\xff\xd8\xff":
        return "image/jpeg"
    if data[:4] == b"RIFF" and data[8:12] == b"WEBP":
        return "image/webp"
    if data[:8] == b"\xabKTX 20\xbb":
        return "image/ktx2"
    return None


def png(width, height, value):
    """An 8-bit greyscale PNG; value(x, y) gives each pixel (0..255)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    rows = b"".join(b"\0" + bytes(value(x, y) for x in range(width)) for y in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")


def step_height_map(size=64, steps=8):
    """Concentric steps in u, stripes in v: every prism gets height, neighbours differ by a step."""
    return png(size, size, lambda x, y: 40 + 25 * ((x * steps // size + y * steps // size) % 8))


class Builder:
    """A glTF document and its one binary buffer, filled accessor by accessor."""

    def __init__(self):
        self.bin = bytearray()
        self.doc = {"asset": {"version": "2.0"}, "bufferViews": [], "accessors": []}

    def view(self, data, target=None):
        self.bin += b"\0" * (-len(self.bin) % 4)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            view["target"] = target
        self.bin += data
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values, kind, bounds=False):
        width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3}[kind]
        if kind == "SCALAR":
            data, component, target = struct.pack("<%dH" % len(values), *values), 5123, 34963
            count = len(values)
        else:
            flat = [c for v in values for c in v]
            data, component, target = struct.pack("<%df" % len(flat), *flat), 5126, 34962
            count = len(values)
        accessor = {"bufferView": self.view(data, target), "componentType": component, "count": count, "type": kind}
        if bounds:
            # Bounds of the float32 values the file holds, as the validator recomputes them.
            stored = [struct.unpack("<f", struct.pack("<f", c))[0] for c in (flat if kind != "SCALAR" else values)]
            accessor["min"] = [min(stored[i::width]) for i in range(width)]
            accessor["max"] = [max(stored[i::width]) for i in range(width)]
        self.doc["accessors"].append(accessor)
        return len(self.doc["accessors"]) - 1

    def primitive(self, mesh, material=0, uv=True, position=True):
        positions, normals, uvs, indices = mesh
        attributes = {"NORMAL": self.accessor(normals, "VEC3")}
        if position:
            attributes["POSITION"] = self.accessor(positions, "VEC3", bounds=True)
        if uv:
            attributes["TEXCOORD_0"] = self.accessor(uvs, "VEC2")
        prim = {"attributes": attributes, "indices": self.accessor(indices, "SCALAR")}
        if material is not None:
            prim["material"] = material
        return prim

    def scene(self, primitives, materials=1):
        self.doc["meshes"] = [{"primitives": primitives}]
        self.doc["nodes"] = [{"mesh": 0}]
        self.doc["scenes"] = [{"nodes": [0]}]
        self.doc["scene"] = 0
        self.doc["materials"] = [{"name": "m%d" % i} for i in range(materials)]

    def buffer_json(self, uri=None):
        buffer = {"byteLength": len(self.bin)}
        if uri is not None:
            buffer["uri"] = uri
        return buffer


def plane(n=4):
    """An n x n grid of quads on y = 0, normals +y, UV 0..1, two triangles per quad."""
    positions, normals, uvs, indices = [], [], [], []
    for j in range(n + 1):
        for i in range(n + 1):
            positions.append((i / n - 0.5, 0.0, j / n - 0.5))
            normals.append((0.0, 1.0, 0.0))
            uvs.append((i / n, j / n))
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            b, c, d = a + n + 1, a + n + 2, a + 1
            indices += [a, b, c, a, c, d]
    return positions, normals, uvs, indices


def pole_sphere(slices, stacks, radius=1.0, exact=True):
    """A closed UV sphere built from quads only: in the two pole rows one corner pair of every quad
    is the pole, so each of those quads is one real triangle and one collapsed (degenerate) one.
    exact: every pole vertex sits exactly on the pole and the seam column repeats column 0, so the
    welded shell is closed; 2 * slices * stacks triangles, 2 * slices of them degenerate. Not exact:
    every vertex from the formula in double (float32 happens in the writer), as exporters write it;
    each quad's first triangle then starts at its lower row (pole_cases.py says why)."""
    positions, normals, uvs = [], [], []
    for j in range(stacks + 1):
        theta = math.pi * j / stacks
        for i in range(slices + 1):
            phi = 0.0 if exact and i == slices else 2 * math.pi * i / slices
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            if exact and j in (0, stacks):
                n = (0.0, 1.0 if j == 0 else -1.0, 0.0)
            positions.append(tuple(radius * c for c in n))
            normals.append(n)
            uvs.append((i / slices, j / stacks))
    indices = grid_triangles(slices, stacks, (lambda a, b, c, d: [a, b, c, a, c, d]) if exact else (lambda a, b, c, d: [b, c, a, a, c, d]))
    return positions, normals, uvs, indices


def grid_triangles(slices, stacks, quad):
    """Indices of a (slices + 1) x (stacks + 1) vertex grid, row by row: quad(a, b, c, d) gives the
    two triangles of the quad with corners a (row j, column i), b (row j + 1), c (row j + 1, column
    i + 1) and d (row j, column i + 1)."""
    row, indices = slices + 1, []
    for j in range(stacks):
        for i in range(slices):
            a = j * row + i
            indices += quad(a, a + row, a + row + 1, a + 1)
    return indices


# ---- cases ---------------------------------------------------------------------------------------
# Each case: name, the input file (relative to the case folder), the files to write, the extra
# ppom-cook arguments, and what to expect: exit code, warnings that must appear (substrings), report
# figures that must hold, and checks on the output documents (by name, see asset_cases_test.py).

def textured_scene(builder, image_uris, webp=None):
    """Materials whose base colour samples image 0; images listed by URI (or bufferView)."""
    builder.doc["images"] = [{"uri": u} for u in image_uris]
    builder.doc["samplers"] = [{}]
    builder.doc["textures"] = [{"source": 0, "sampler": 0}]
    if webp is not None:
        builder.doc["images"].append({"uri": webp})
        builder.doc["textures"][0]["extensions"] = {"EXT_texture_webp": {"source": len(image_uris)}}
        builder.doc["extensionsUsed"] = ["EXT_texture_webp"]
    builder.doc["materials"][0]["pbrMetallicRoughness"] = {"baseColorTexture": {"index": 0}}


def write_gltf(folder, name, builder, external_bin=True, extra_buffers=()):
    if builder.bin:
        uri = name + ".bin" if external_bin else "data:application/octet-stream;base64," + base64.b64encode(bytes(builder.bin)).decode()
        builder.doc["buffers"] = [builder.buffer_json(uri)] + list(extra_buffers)
        if external_bin:
            with open(os.path.join(folder, name + ".bin"), "wb") as f:
                f.write(builder.bin)
    with open(os.path.join(folder, name + ".gltf"), "w") as f:
        json.dump(builder.doc, f, indent=1)
    return name + ".gltf"


def write_glb(folder, name, builder, extra_buffers=(), data_uri=False):
    if data_uri:
        # No BIN chunk: the buffer is a data URI inside the GLB (valid, the validator warns).
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(builder.bin)).decode()
        builder.doc["buffers"] = [builder.buffer_json(uri)] + list(extra_buffers)
        ppom_glb.write(os.path.join(folder, name + ".glb"), builder.doc, None)
    else:
        builder.doc["buffers"] = [builder.buffer_json()] + list(extra_buffers)
        ppom_glb.write(os.path.join(folder, name + ".glb"), builder.doc, bytes(builder.bin))
    return name + ".glb"


def case_no_binary(folder):
    """Nodes and an empty mesh list only: no buffer, so the output must have none (byteLength 0 is invalid)."""
    doc = {"asset": {"version": "2.0"}, "nodes": [{"name": "empty"}], "scenes": [{"nodes": [0]}], "scene": 0}
    with open(os.path.join(folder, "no_binary.gltf"), "w") as f:
        json.dump(doc, f)
    return {"input": "no_binary.gltf", "warnings": ["no primitive got a prism shell"], "checks": ["no_buffers"]}


def case_images_only(folder):
    """Two external PNGs and no mesh: into a .glb the images are the only binary data. Four top-level
    keys, so adding "bufferViews" grows the document (this once moved the images array under the
    writer's feet: the image's index landed in a bufferView object)."""
    with open(os.path.join(folder, "red.png"), "wb") as f:
        f.write(png(2, 2, lambda x, y: 200))
    with open(os.path.join(folder, "grey.png"), "wb") as f:
        f.write(png(3, 1, lambda x, y: 100))
    doc = {"asset": {"version": "2.0"}, "images": [{"uri": "red.png"}, {"uri": "grey.png"}],
           "textures": [{"source": 0}, {"source": 1}],
           "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}, "emissiveTexture": {"index": 1}}]}
    with open(os.path.join(folder, "images_only.gltf"), "w") as f:
        json.dump(doc, f)
    return {"input": "images_only.gltf", "warnings": ["no primitive got a prism shell"], "checks": ["images_carried"]}


def case_external_images(folder):
    """Two external PNGs (base colour and a second texture): into a .glb each becomes bufferView + mimeType."""
    with open(os.path.join(folder, "colour.png"), "wb") as f:
        f.write(png(4, 4, lambda x, y: 60 * ((x + y) % 4)))
    with open(os.path.join(folder, "occlusion.png"), "wb") as f:
        f.write(png(4, 4, lambda x, y: 255 - 10 * x))
    b = Builder()
    b.scene([b.primitive(plane(4))])
    textured_scene(b, ["colour.png", "occlusion.png"])
    b.doc["textures"].append({"source": 1})
    b.doc["materials"][0]["occlusionTexture"] = {"index": 1}
    return {"input": write_gltf(folder, "external_images", b), "prisms": 32, "checks": ["images_carried"]}


def case_degenerate(folder):
    """A plane plus a triangle with a repeated index and a zero-area one with distinct corners."""
    positions, normals, uvs, indices = plane(4)
    indices += [5, 5, 6]  # a repeated corner
    indices += [0, 2, 1]  # vertices 0, 1, 2 lie on the plane's edge z = -0.5: zero area, distinct corners
    b = Builder()
    b.scene([b.primitive((positions, normals, uvs, indices))])
    return {"input": write_glb(folder, "degenerate", b), "prisms": 32, "degenerate": 2,
            "warnings": ["2 degenerate triangles"]}


def case_pole_sphere(folder, slices=40, stacks=25):
    """2,000 triangles, 80 of them collapsed at the poles: the shell must be closed (issue 12 part 3)."""
    b = Builder()
    b.scene([b.primitive(pole_sphere(slices, stacks))])
    return {"input": write_glb(folder, "pole_sphere", b), "triangles": 2 * slices * stacks,
            "prisms": 2 * slices * (stacks - 1), "degenerate": 2 * slices, "boundary": 0, "nonManifold": 0,
            "warnings": ["degenerate triangles"]}


def case_pass_through(folder):
    """One cooked primitive and three that pass through with a warning: no UV set, no POSITION, lines."""
    b = Builder()
    mesh = plane(2)
    cooked = b.primitive(mesh)
    no_uv = b.primitive(mesh, uv=False)
    no_position = b.primitive(mesh, position=False)
    lines = b.primitive(mesh)
    lines["mode"] = 1
    b.scene([cooked, no_uv, no_position, lines])
    return {"input": write_glb(folder, "pass_through", b), "prisms": 8,
            "warnings": ["primitive 1: has no TEXCOORD_0", "primitive 2: has no POSITION", "primitive 3: not a triangle list"],
            "checks": ["primitives_1_2_3_untouched"]}


def case_index_count(folder):
    """Triangles with an index count that is not a multiple of 3 (the validator warns; GPUs drop the rest)."""
    positions, normals, uvs, indices = plane(2)
    b = Builder()
    b.scene([b.primitive((positions, normals, uvs, indices + [0]))])
    return {"input": write_glb(folder, "index_count", b), "prisms": 0,
            "warnings": ["index count 25 is not a multiple of 3"]}


def case_webp_and_unknown_images(folder):
    """A WebP data URI (EXT_texture_webp beside a PNG fallback) and an image of no known format."""
    with open(os.path.join(folder, "fallback.png"), "wb") as f:
        f.write(png(2, 2, lambda x, y: 90))
    with open(os.path.join(folder, "mystery.img"), "wb") as f:
        f.write(bytes(range(64)))
    b = Builder()
    b.scene([b.primitive(plane(2))])
    textured_scene(b, ["fallback.png"], webp="data:image/webp;base64," + base64.b64encode(WEBP_1X1).decode())
    b.doc["images"].append({"uri": "mystery.img"})
    return {"input": write_gltf(folder, "webp_unknown", b), "prisms": 8,
            "warnings": ["image 2: not a PNG, JPEG, WebP or KTX2 image"], "checks": ["images_carried", "renders"]}


def case_unused_uriless_buffer(folder):
    """A .gltf whose second buffer has no URI and nothing uses it."""
    b = Builder()
    b.scene([b.primitive(plane(2))])
    return {"input": write_gltf(folder, "unused_buffer", b, extra_buffers=[{"byteLength": 16}]), "prisms": 8,
            "checks": ["one_buffer"]}


def case_glb_data_uri_buffer(folder):
    """A GLB without BIN chunk whose only buffer is a data URI (valid; the validator warns)."""
    b = Builder()
    b.scene([b.primitive(plane(2))])
    return {"input": write_glb(folder, "data_uri_buffer", b, data_uri=True), "prisms": 8, "checks": ["one_buffer"]}


def case_glb_placeholder_buffer(folder):
    """A GLB with its BIN chunk and a second URI-less placeholder buffer nothing uses."""
    b = Builder()
    b.scene([b.primitive(plane(2))])
    return {"input": write_glb(folder, "placeholder", b, extra_buffers=[{"byteLength": 4096}]), "prisms": 8,
            "checks": ["one_buffer"]}


def case_glb_placeholders_only(folder):
    """A GLB whose BIN chunk and second, URI-less buffer nothing uses (like the validator's own
    valid_placeholder.glb): neither is read, and the output has no buffer at all."""
    doc = {"asset": {"version": "2.0"}, "nodes": [{"name": "n"}], "scenes": [{"nodes": [0]}],
           "buffers": [{"byteLength": 4}, {"byteLength": 8}]}
    ppom_glb.write(os.path.join(folder, "placeholders_only.glb"), doc, b"\1\2\3\4")
    return {"input": "placeholders_only.glb", "warnings": ["no primitive got a prism shell"], "checks": ["no_buffers"]}


def case_strict(folder):
    """--strict: the degenerate plane's warning is an error; nothing is written."""
    spec = case_degenerate(folder)
    return {"input": spec["input"], "args": ["--strict"], "exit": 3, "error": "--strict"}


def case_used_uriless_buffer(folder):
    """Valid (four of the glTF-Validator's own samples): a .gltf whose second buffer has no URI but is
    used, here by a second primitive. A .gltf has no BIN chunk, so its bytes are not in the file: the
    cooker warns, passes that primitive through untouched, keeps the buffer as it is (no URI, same
    byteLength) and still cooks primitive 0."""
    b = Builder()
    first = b.primitive(plane(2))
    cut = len(b.bin)
    second = b.primitive(plane(2))
    for view in b.doc["bufferViews"]:
        if view["byteOffset"] >= cut:
            view["buffer"], view["byteOffset"] = 1, view["byteOffset"] - cut
    dataless = {"byteLength": len(b.bin) - cut}
    b.bin = b.bin[:cut]
    b.scene([first, second])
    return {"input": write_gltf(folder, "uriless_used", b, extra_buffers=[dataless]), "prisms": 8,
            "warnings": ["buffer 1 has no uri, so its bytes are not in the file",
                         "mesh 0 primitive 1: reads buffer 1, whose bytes are not in the file"],
            "checks": ["dataless_buffer_carried", "renders"], "dataless": dataless}


def case_uriless_buffer_only(folder):
    """Valid, as the validator's accessor/valid.gltf: a .gltf whose only buffer has no URI, read by an
    accessor no mesh uses. Nothing to cook; the output keeps the buffer, views and accessor."""
    doc = {"asset": {"version": "2.0"},
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                          "min": [0.0, 0.0, 0.0], "max": [1.0, 1.0, 1.0]}],
           "bufferViews": [{"buffer": 0, "byteLength": 48}], "buffers": [{"byteLength": 74}]}
    with open(os.path.join(folder, "uriless_only.gltf"), "w") as f:
        json.dump(doc, f)
    return {"input": "uriless_only.gltf", "warnings": ["buffer 0 has no uri", "no primitive got a prism shell"],
            "checks": ["dataless_buffer_carried"], "dataless": {"byteLength": 74}}


def case_glb_trailing_bytes(folder):
    """Valid (the validator's own sample has it): a GLB with bytes after its declared length. Cooked
    from the declared bytes, with a warning that names how many were ignored."""
    b = Builder()
    b.scene([b.primitive(plane(2))])
    name = write_glb(folder, "trailing", b)
    with open(os.path.join(folder, name), "ab") as f:
        f.write(b"\0" * 12)
    return {"input": name, "prisms": 8, "warnings": ["12 bytes after the GLB's declared length"], "checks": ["renders"]}


CASES = {
    "no_binary": case_no_binary,
    "images_only": case_images_only,
    "external_images": case_external_images,
    "degenerate": case_degenerate,
    "pole_sphere": case_pole_sphere,
    "pass_through": case_pass_through,
    "index_count": case_index_count,
    "webp_unknown": case_webp_and_unknown_images,
    "unused_buffer": case_unused_uriless_buffer,
    "data_uri_buffer": case_glb_data_uri_buffer,
    "placeholder": case_glb_placeholder_buffer,
    "placeholders_only": case_glb_placeholders_only,
    "strict": case_strict,
    "uriless_used": case_used_uriless_buffer,
    "uriless_only": case_uriless_buffer_only,
    "trailing": case_glb_trailing_bytes,
}


def write_cases(root):
    """Writes every case into root/NAME/ and returns {name: spec}; spec["dir"] is the folder."""
    specs = {}
    for name, make in CASES.items():
        folder = os.path.join(root, name)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "height.png"), "wb") as f:
            f.write(step_height_map())
        spec = make(folder)
        spec["dir"] = folder
        specs[name] = spec
    return specs


if __name__ == "__main__":
    print(json.dumps(write_cases(sys.argv[1]), indent=1))
