#!/usr/bin/env python3
"""make_cases.py SAMPLE_DIR CASES_DIR - the malformed-input corpus, generated from the cooked sample.

SAMPLE_DIR is the output of `ppom-cook -o SAMPLE_DIR` (sphere.source.glb, bricks.png). Every case
is a folder CASES_DIR/CLASS/NAME/ holding its input files; CASES_DIR/cases.tsv lists one case per
line:  CLASS  NAME  INPUT  EXPECTED_RC  EXPECTED_REGEX  ARGS...
where ARGS are extra ppom-cook arguments (paths made absolute, no spaces) and EXPECTED_REGEX must
match ppom-cook's stderr (an extended regular expression). run_corpus.sh runs them. Nothing binary
is committed: every file is derived here from the sample or written byte by byte.
"""
import base64
import json
import os
import struct
import sys
import zlib

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import ppom_glb  # noqa: E402

LOAD, UNSUPPORTED, USAGE = 2, 3, 1

sample, root = sys.argv[1], sys.argv[2]
SOURCE = open(os.path.join(sample, "sphere.source.glb"), "rb").read()
BRICKS = os.path.join(sample, "bricks.png")
cases = []


# ---- GLB helpers ---------------------------------------------------------------------------------

DOC, BIN = ppom_glb.parse(SOURCE)
BIN = bytearray(BIN)


def fresh():
    return json.loads(json.dumps(DOC)), bytearray(BIN)


def case_dir(cls, name):
    d = os.path.join(root, cls, name)
    os.makedirs(d, exist_ok=True)
    return d


def add(cls, name, files, rc, regex, args=(), input_name=None):
    """files: {relative path: bytes}; the first one is the input unless input_name says otherwise."""
    d = case_dir(cls, name)
    for rel, data in files.items():
        path = os.path.join(d, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(data)
    inp = os.path.join(d, input_name or next(iter(files)))
    args = list(args)
    if "--height" not in args:
        args = ["--height", BRICKS] + args
    cases.append([cls, name, inp, str(rc), regex] + [a.replace("@", d + "/") for a in args])


def glb_case(cls, name, edit, rc, regex, args=()):
    doc, b = fresh()
    edit(doc, b)
    add(cls, name, {"in.glb": ppom_glb.pack(doc, b)}, rc, regex, args)


def gltf_files(doc, b, bin_name="in.bin"):
    doc = json.loads(json.dumps(doc))
    doc["buffers"][0]["uri"] = bin_name
    return {"in.gltf": json.dumps(doc).encode(), bin_name: bytes(b)}


def gltf_case(cls, name, edit, rc, regex, args=()):
    doc, b = fresh()
    doc["buffers"][0]["uri"] = "in.bin"
    edit(doc, b)
    add(cls, name, {"in.gltf": json.dumps(doc).encode(), "in.bin": bytes(b)}, rc, regex, args)


def u32(b, offset, value):
    struct.pack_into("<I", b, offset, value)


def index_offset(doc, element):
    acc = doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"]]
    view = doc["bufferViews"][acc["bufferView"]]
    return view.get("byteOffset", 0) + acc.get("byteOffset", 0) + 4 * element


# ---- PNG helpers ---------------------------------------------------------------------------------

def png_chunk(kind, payload):
    return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload) & 0xFFFFFFFF)


def png(width, height, bit_depth=8, color=0, rows=None):
    """A greyscale PNG; rows=None writes real zero pixels, rows=b'' an empty IDAT."""
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color, 0, 0, 0)
    if rows is None:
        row = b"\0" + b"\0" * (width * bit_depth // 8)
        rows = zlib.compress(row * height, 9)
    return b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", rows) + png_chunk(b"IEND", b"")


# ---- truncated -----------------------------------------------------------------------------------
n = len(SOURCE)
json_end = 20 + struct.unpack_from("<I", SOURCE, 12)[0]
for size in (0, 4, 11, 19):
    add("truncated", f"glb-{size}-bytes", {"in.glb": SOURCE[:size]}, LOAD,
        "in.glb: (GLB shorter than its header|.*parse error|.*parse_error)")
for size in (20, 64, json_end, json_end + 8, n // 2, n - 4, n - 1):
    add("truncated", f"glb-{size}-bytes", {"in.glb": SOURCE[:size]}, LOAD, "in.glb: GLB length field does not match")
for size in (json_end + 4, json_end + 100, n - 4):
    cut = bytearray(SOURCE[:size])
    u32(cut, 8, size)  # a consistent header over a truncated BIN chunk
    add("truncated", f"glb-{size}-bytes-length-fixed", {"in.glb": bytes(cut)}, LOAD, "in.glb: .*(BIN [Cc]hunk|Chunk1|chunk header)")
doc, b = fresh()
text = gltf_files(doc, b)
add("truncated", "gltf-json-half", {"in.gltf": text["in.gltf"][: len(text["in.gltf"]) // 2], "in.bin": bytes(b)},
    LOAD, "in.gltf: .*parse")
add("truncated", "gltf-bin-half", {"in.gltf": text["in.gltf"], "in.bin": bytes(b[: len(b) // 2])}, LOAD,
    "in.gltf: .*(size|in.bin)")
add("truncated", "gltf-bin-empty", {"in.gltf": text["in.gltf"], "in.bin": b""}, LOAD, "in.gltf: .*in.bin")

# ---- magic ---------------------------------------------------------------------------------------
bad = bytearray(SOURCE); bad[0:4] = b"glTG"
add("magic", "wrong-magic", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*parse")
bad = bytearray(SOURCE); u32(bad, 4, 1)
add("magic", "glb-version-1", {"in.glb": bytes(bad)}, LOAD, "in.glb: GLB version is not 2")
bad = bytearray(SOURCE); u32(bad, 4, 0xFFFFFFFF)
add("magic", "glb-version-max", {"in.glb": bytes(bad)}, LOAD, "in.glb: GLB version is not 2")
bad = bytearray(SOURCE); bad[16:20] = b"BIN\0"
add("magic", "first-chunk-bin", {"in.glb": bytes(bad)}, LOAD, "in.glb: first GLB chunk is not JSON")
bad = bytearray(SOURCE); bad[json_end + 4:json_end + 8] = b"JSON"
add("magic", "second-chunk-json", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*(chunk1|Chunk1|BIN)")
bad = bytearray(SOURCE); bad[20:28] = b"\x00\xff\x13\x37\x00\x00\x00\x00"
add("magic", "json-chunk-binary", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*parse")
add("magic", "json-not-object", {"in.gltf": b"[1, 2, 3]"}, LOAD, "in.gltf: the JSON is not an object")
add("magic", "png-named-glb", {"in.glb": open(BRICKS, "rb").read()}, LOAD, "in.glb: .*parse")
add("magic", "text-file", {"in.gltf": b"this is not a glTF file\n"}, LOAD, "in.gltf: .*parse")
glb = bytearray(ppom_glb.pack({"asset": {"version": "2.0"}}, b""))
add("magic", "utf16-json", {"in.gltf": '{"asset": {"version": "2.0"}}'.encode("utf-16")}, LOAD, "in.gltf: .*parse")

# ---- chunk lengths -------------------------------------------------------------------------------
bad = bytearray(SOURCE); u32(bad, 12, 0xFFFFFFF0)
add("chunks", "json-length-huge", {"in.glb": bytes(bad)}, LOAD, "in.glb: GLB JSON chunk runs past the end")
bad = bytearray(SOURCE); u32(bad, 12, n)
add("chunks", "json-length-file-size", {"in.glb": bytes(bad)}, LOAD, "in.glb: GLB JSON chunk runs past the end")
bad = bytearray(SOURCE); u32(bad, 12, 1000)
add("chunks", "json-length-short", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*(parse|chunk)")
bad = bytearray(SOURCE); u32(bad, 12, 0)
add("chunks", "json-length-zero", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*(parse|chunk)")
bad = bytearray(SOURCE); u32(bad, 8, n + 4)
add("chunks", "total-length-long", {"in.glb": bytes(bad)}, LOAD, "in.glb: GLB length field does not match")
bad = bytearray(SOURCE); u32(bad, 8, 0)
add("chunks", "total-length-zero", {"in.glb": bytes(bad)}, LOAD, "in.glb: GLB length field does not match")
# The BIN chunk's length counted without its 8-byte header: ends 8 bytes past the file.
bad = bytearray(SOURCE); u32(bad, json_end, n - json_end)
add("chunks", "bin-length-past-end-by-8", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*BIN [Cc]hunk")
doc, b = fresh(); doc["buffers"][0]["byteLength"] = len(b) + 8
glb = bytearray(ppom_glb.pack(doc, b)); u32(glb, 20 + struct.unpack_from("<I", glb, 12)[0], len(b) + 8)
add("chunks", "bin-length-and-buffer-past-end", {"in.glb": bytes(glb)}, LOAD, "in.glb: .*BIN [Cc]hunk")
bad = bytearray(SOURCE); u32(bad, json_end, 0xFFFFFFF0)
add("chunks", "bin-length-huge", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*BIN [Cc]hunk")
bad = bytearray(SOURCE); u32(bad, json_end, 15982)
add("chunks", "bin-length-unaligned", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*BIN [Cc]hunk")
bad = bytearray(SOURCE); u32(bad, json_end, 0)
add("chunks", "bin-length-zero", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*(BIN|Chunk1)")
bad = bytearray(SOURCE); bad[json_end + 4:json_end + 8] = b"XYZW"
add("chunks", "bin-type-unknown", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*(chunk1|Chunk1|BIN)")
glb_case("chunks", "buffer-longer-than-bin",
         lambda d, b: d["buffers"][0].update(byteLength=len(b) + 4), LOAD, "in.glb: .*byteLength")
bad = SOURCE[:json_end + 4]  # a chunk header cut in half
bad = bytearray(bad); u32(bad, 8, len(bad))
add("chunks", "bin-header-cut", {"in.glb": bytes(bad)}, LOAD, "in.glb: .*chunk header after the JSON chunk is cut off")

# ---- accessors and buffer views out of range ---------------------------------------------------------
R = "range"
glb_case(R, "view-offset-past-buffer", lambda d, b: d["bufferViews"][0].update(byteOffset=len(b) + 4), LOAD,
         "in.glb: .*bufferView 0 lies outside its buffer")
glb_case(R, "view-length-past-buffer", lambda d, b: d["bufferViews"][3].update(byteLength=len(b)), LOAD,
         "in.glb: .*bufferView 3 lies outside its buffer")
glb_case(R, "view-offset-2-64", lambda d, b: d["bufferViews"][0].update(byteOffset=2**64 - 8), LOAD, "in.glb: ")
glb_case(R, "view-offset-negative", lambda d, b: d["bufferViews"][0].update(byteOffset=-4), LOAD, "in.glb: ")
glb_case(R, "view-buffer-index", lambda d, b: d["bufferViews"][1].update(buffer=3), LOAD,
         "in.glb: .*buffer out of range")
glb_case(R, "accessor-index", lambda d, b: d["meshes"][0]["primitives"][0]["attributes"].update(POSITION=99), LOAD,
         "in.glb: .*accessors index 99 out of range")
glb_case(R, "accessor-index-negative", lambda d, b: d["meshes"][0]["primitives"][0]["attributes"].update(NORMAL=-1),
         LOAD, "in.glb: ")
glb_case(R, "accessor-view-index", lambda d, b: d["accessors"][0].update(bufferView=17), LOAD,
         "in.glb: .*bufferViews index 17 out of range")
glb_case(R, "accessor-count-past-view", lambda d, b: d["accessors"][0].update(count=313), LOAD,
         "in.glb: .*past the end of its bufferView")
glb_case(R, "accessor-offset-past-view", lambda d, b: d["accessors"][2].update(byteOffset=8), LOAD,
         "in.glb: .*past the end of its bufferView")
glb_case(R, "accessor-offset-huge", lambda d, b: d["accessors"][2].update(byteOffset=2**62), LOAD,
         "in.glb: .*past the end of its bufferView")
glb_case(R, "accessor-count-negative", lambda d, b: d["accessors"][1].update(count=-3), LOAD,
         "in.glb: .*non-negative")
glb_case(R, "accessor-stride-small", lambda d, b: d["bufferViews"][0].update(byteStride=4), LOAD,
         "in.glb: .*byteStride")
glb_case(R, "accessor-stride-odd", lambda d, b: d["bufferViews"][0].update(byteStride=13), LOAD,
         "in.glb: .*byteStride")
glb_case(R, "accessor-stride-past-view", lambda d, b: d["bufferViews"][0].update(byteStride=24), LOAD,
         "in.glb: .*past the end of its bufferView")
glb_case(R, "accessor-component-type", lambda d, b: d["accessors"][0].update(componentType=5130), LOAD,
         "in.glb: .*invalid componentType")
glb_case(R, "accessor-type", lambda d, b: d["accessors"][0].update(type="VEC2"), LOAD,
         "in.glb: .*expected 3")
glb_case(R, "accessor-type-unknown", lambda d, b: d["accessors"][2].update(type="VEC7"), LOAD,
         "in.glb: .*expected 2")
glb_case(R, "material-index", lambda d, b: d["meshes"][0]["primitives"][0].update(material=4), LOAD,
         "in.glb: .*material index out of range")
glb_case(R, "accessor-count-string", lambda d, b: d["accessors"][0].update(count="312"), LOAD,
         "in.glb: .*non-negative")
# An embedded image whose bufferView lies outside the buffer (tinygltf does not check it).
def image_outside(d, b):
    d["bufferViews"].append({"buffer": 0, "byteOffset": len(b) - 4, "byteLength": 4096})
    d["images"] = [{"bufferView": len(d["bufferViews"]) - 1, "mimeType": "image/png"}]
glb_case(R, "image-view-outside-buffer", image_outside, LOAD, "in.glb: .*(image 0|bufferView 4)")
def image_offset(d, b):
    d["bufferViews"].append({"buffer": 0, "byteOffset": 2**40, "byteLength": 16})
    d["images"] = [{"bufferView": len(d["bufferViews"]) - 1, "mimeType": "image/png"}]
glb_case(R, "image-view-offset-huge", image_offset, LOAD, "in.glb: .*(image 0|bufferView 4)")
def image_view_index(d, b):
    d["images"] = [{"bufferView": 40, "mimeType": "image/png"}]
glb_case(R, "image-view-index", image_view_index, LOAD, "in.glb: .*(image|bufferView)")

# ---- indices out of range ------------------------------------------------------------------------
I = "indices"
doc, b = fresh(); u32(b, index_offset(doc, 7), 312)
add(I, "index-equals-vertex-count", {"in.glb": ppom_glb.pack(doc, b)}, LOAD, "in.glb: .*index 312 .*out of range \\(312 vertices\\)")
doc, b = fresh(); u32(b, index_offset(doc, 1499), 0xFFFFFFFF)
add(I, "index-max-uint", {"in.glb": ppom_glb.pack(doc, b)}, LOAD, "in.glb: .*index 4294967295 .*out of range")
# Valid glTF (the validator warns, a GPU drops the last index): passed through with a warning since
# issue 12, a control case now.
glb_case(I, "index-count-not-multiple-of-3", lambda d, b: d["accessors"][3].update(count=1499), 0, "^$")
glb_case(I, "indices-accessor-out-of-range", lambda d, b: d["meshes"][0]["primitives"][0].update(indices=12), LOAD,
         "in.glb: .*accessors index 12")
glb_case(I, "indices-as-vec3", lambda d, b: d["accessors"][3].update(type="VEC3", count=500), LOAD,
         "in.glb: .*expected 1")
# Indices stored as floats / signed bytes: -1.0 and 1e10 do not convert to an unsigned index.
doc, b = fresh()
doc["accessors"][3]["componentType"] = 5126
struct.pack_into("<f", b, index_offset(doc, 4), -1.0)
add(I, "indices-float-negative", {"in.glb": ppom_glb.pack(doc, b)}, LOAD, "in.glb: .*indices accessor 3 is not UNSIGNED")
doc, b = fresh()
doc["accessors"][3]["componentType"] = 5126
struct.pack_into("<f", b, index_offset(doc, 4), 1e10)
add(I, "indices-float-huge", {"in.glb": ppom_glb.pack(doc, b)}, LOAD, "in.glb: .*indices accessor 3 is not UNSIGNED")
glb_case(I, "indices-signed-byte", lambda d, b: d["accessors"][3].update(componentType=5120, count=300), LOAD,
         "in.glb: .*indices accessor 3 is not UNSIGNED")
glb_case(I, "indices-normalized", lambda d, b: d["accessors"][3].update(componentType=5121, count=300, normalized=True),
         LOAD, "in.glb: .*indices accessor 3 is not UNSIGNED")

# ---- sparse accessors ----------------------------------------------------------------------------
S = "sparse"
def append(d, b, data):
    """Appends bytes to the buffer (4-aligned), adds a bufferView for them, returns its index."""
    b += b"\0" * (-len(b) % 4)
    d["bufferViews"].append({"buffer": 0, "byteOffset": len(b), "byteLength": len(data)})
    b += data
    d["buffers"][0]["byteLength"] = len(b)
    return len(d["bufferViews"]) - 1
def sparse(count=1, index_view=None, index_type=5125, value_view=None, index_offset_=0, value_offset=0, drop=None,
           indices=(0, 1)):
    def edit(d, b):
        iv = append(d, b, struct.pack(f"<{len(indices)}I", *indices))
        vv = append(d, b, bytes(b[0:12 * len(indices)]))  # positions 0 and 1: the same values again
        s = {"count": count,
             "indices": {"bufferView": iv if index_view is None else index_view, "componentType": index_type,
                         "byteOffset": index_offset_},
             "values": {"bufferView": vv if value_view is None else value_view, "byteOffset": value_offset}}
        if drop:
            del s[drop]
        d["accessors"][0]["sparse"] = s
    return edit
glb_case(S, "control-valid-sparse", sparse(2), 0, "^$")
glb_case(S, "count-over-accessor-count", sparse(313), LOAD, "in.glb: .*sparse count exceeds accessor count")
glb_case(S, "indices-past-their-view", sparse(3), LOAD, "in.glb: .*past the end of its bufferView")
glb_case(S, "indices-offset-past-view", sparse(1, index_offset_=8), LOAD, "in.glb: .*past the end of its bufferView")
glb_case(S, "values-offset-past-view", sparse(2, value_offset=16), LOAD, "in.glb: .*past the end of its bufferView")
glb_case(S, "indices-view-index", sparse(1, index_view=99), LOAD, "in.glb: .*bufferViews index 99 out of range")
glb_case(S, "values-view-index", sparse(1, value_view=-1), LOAD, "in.glb: .*non-negative")
glb_case(S, "indices-float-type", sparse(1, index_type=5126), LOAD, "in.glb: .*sparse indices componentType invalid")
glb_case(S, "no-indices", sparse(1, drop="indices"), LOAD, "in.glb: .*indices")
glb_case(S, "no-values", sparse(1, drop="values"), LOAD, "in.glb: .*values")
# A sparse index that points past the accessor (index 312 of 312 elements) and a huge one.
glb_case(S, "index-equals-count", sparse(2, indices=(0, 312)), LOAD, "in.glb: .*sparse index out of range")
glb_case(S, "index-max-uint", sparse(2, indices=(0xFFFFFFFF, 1)), LOAD, "in.glb: .*sparse index out of range")
def sparse_only(count, sparse_count):
    def edit(d, b):
        sparse(1)(d, b)
        a = d["accessors"][0]
        del a["bufferView"]
        a["count"], a["sparse"]["count"] = count, sparse_count
    return edit
glb_case(S, "no-view-count-over-budget", sparse_only(10**9, 1), LOAD, "in.glb: .*memory budget", ["--memory-budget", "64"])

# ---- nesting: JSON deeper than the loader's limit (copies and dumps of it recursed per level) ----
def nested(doc, depth):
    return (json.dumps(doc)[:-1] + ', "extras": ' + "[" * depth + "]" * depth + "}").encode()
for name, depth in (("extras-100000-deep", 100000), ("extras-257-deep", 257)):
    doc, b = fresh()
    add("nesting", name + "-glb", {"in.glb": ppom_glb.pack_json_text(nested(doc, depth), b)}, LOAD,
        "in.glb: JSON nested deeper than 256 levels")
    doc["buffers"][0]["uri"] = "in.bin"
    add("nesting", name, {"in.gltf": nested(doc, depth), "in.bin": bytes(b)}, LOAD, "in.gltf: JSON nested deeper than 256 levels")
doc, b = fresh()
add("nesting", "control-extras-200-deep-glb", {"in.glb": ppom_glb.pack_json_text(nested(doc, 200), b)}, 0, "^$")

# ---- memory budget (--memory-budget, MiB) ----------------------------------------------------------
B = "budget"
add(B, "file-over-budget", {"in.glb": SOURCE}, LOAD, "in.glb: .*over the memory budget", ["--memory-budget", "0.01"])
doc, b = fresh()
add(B, "external-bin-over-budget", gltf_files(doc, b), LOAD, "in.bin.*over the memory budget",
    ["--memory-budget", "0.01"])
def no_view(count, kind="VEC3"):
    def edit(d, b):
        a = d["accessors"][0]
        del a["bufferView"]
        a["count"], a["type"] = count, kind
    return edit
glb_case(B, "accessor-without-view-100M", no_view(100_000_000), LOAD, "in.glb: .*over the memory budget",
         ["--memory-budget", "64"])
glb_case(B, "accessor-count-2-61-overflows-size", no_view(2**61, "VEC3"), LOAD, "in.glb: .*over the memory budget")
glb_case(B, "accessor-count-2-62", no_view(2**62), LOAD, "in.glb: .*over the memory budget")
glb_case(B, "accessor-count-int64-max", no_view(2**63 - 1), LOAD, "in.glb: .*over the memory budget")
glb_case(B, "accessor-count-with-view-huge", lambda d, b: d["accessors"][1].update(count=2**40), LOAD,
         "in.glb: .*over the memory budget")
glb_case(B, "buffer-byte-length-huge", lambda d, b: d["buffers"][0].update(byteLength=2**40), LOAD, "in.glb: .*byteLength")
add(B, "height-map-over-budget", {"in.glb": SOURCE, "big.png": png(2048, 2048, 16)}, LOAD,
    "big.png: 2048x2048 height map exceeds the memory budget", ["--height", "@big.png", "--memory-budget", "16"])

# ---- data URIs that are not base64 -----------------------------------------------------------------
D = "datauri"
def data_uri(uri, length=None):
    def edit(d, b):
        d["buffers"][0]["uri"] = uri
        if length is not None:
            d["buffers"][0]["byteLength"] = length
    return edit
payload = base64.b64encode(bytes(BIN)).decode()
def text_case(name, uri, regex, length=None, rc=LOAD):
    doc, b = fresh()
    data_uri(uri, length)(doc, b)
    add(D, name, {"in.gltf": json.dumps(doc).encode()}, rc, regex)
text_case("control-valid", "data:application/octet-stream;base64," + payload, "^$", rc=0)
text_case("not-base64", "data:application/octet-stream;base64,!!!!not*base64%%%%", "in.gltf: .*(Failed to decode|data)")
text_case("base64-truncated", "data:application/octet-stream;base64," + payload[: len(payload) // 2],
          "in.gltf: .*Failed to decode")
text_case("base64-one-char-short", "data:application/octet-stream;base64," + payload[:-1], "in.gltf: .*Failed to decode")
text_case("base64-with-garbage-inside", "data:application/octet-stream;base64," + payload[:100] + "\u00e9\u00e9" + payload[100:],
          "in.gltf: .*Failed to decode")
text_case("base64-empty", "data:application/octet-stream;base64,", "in.gltf: .*(Failed to decode|data)")
text_case("no-base64-marker", "data:application/octet-stream," + payload[:64], "in.gltf: ")
text_case("unknown-mime", "data:application/zip;base64," + payload, "in.gltf: .*(File not found|data)")
text_case("length-mismatch", "data:application/octet-stream;base64," + payload, "in.gltf: .*Failed to decode",
          length=len(BIN) - 4)
def image_uri(uri):
    def edit(d, b):
        d["images"] = [{"uri": uri}]
    return edit
glb_case(D, "image-not-base64", image_uri("data:image/png;base64,@@@@"), LOAD, "in.glb: .*image")
glb_case(D, "image-text-not-png", image_uri("data:image/png;base64," + base64.b64encode(b"hello world, not a png").decode()),
         LOAD, "in.glb: .*image 0 is not a PNG")
glb_case(D, "image-empty", image_uri("data:image/png;base64,"), LOAD, "in.glb: .*image")

# ---- external URIs that leave the input's folder ----------------------------------------------------
E = "escape"
def escape(name, uri, rc=LOAD, args=(), regex="leaves the input's folder", extra=None):
    doc, b = fresh()
    doc["buffers"][0]["uri"] = uri
    files = {"sub/in.gltf": json.dumps(doc).encode(), "in.bin": bytes(b), "sub/in.bin": bytes(b)}
    files.update(extra or {})
    add(E, name, files, rc, regex, args, input_name="sub/in.gltf")
escape("control-inside", "in.bin", rc=0, regex="^$")
escape("parent", "../in.bin")
escape("parent-allowed", "../in.bin", rc=0, args=["--allow-external-uris"], regex="^$")
escape("dot-dot-inside-path", "./x/../../in.bin", extra={"sub/x/keep": b""})
escape("percent-encoded", "%2E%2E/in.bin")
# tinygltf joins an absolute URI to the input's folder, so these are never found (a glTF URI
# reference is relative or a scheme anyway); refused either way.
escape("absolute", os.path.abspath(os.path.join(root, E, "absolute", "in.bin")), regex="(leaves the input's folder|File not found)")
escape("absolute-system-file", "/etc/passwd", regex="(leaves the input's folder|File not found)")
escape("file-scheme", "file:///etc/passwd", regex="in.gltf: ")
escape("deep-parent", "../" * 40 + "etc/passwd")
def image_escape(d, b):
    d["images"] = [{"uri": "../tex.png"}]
doc, b = fresh(); image_escape(doc, b); doc["buffers"][0]["uri"] = "in.bin"
add(E, "image-parent", {"sub/in.gltf": json.dumps(doc).encode(), "sub/in.bin": bytes(b), "tex.png": open(BRICKS, "rb").read()},
    LOAD, "leaves the input's folder", input_name="sub/in.gltf")
glb_case(E, "image-missing", lambda d, b: d.update(images=[{"uri": "missing.png"}]), LOAD, "in.glb: image 0: cannot read 'missing.png'")
# A symbolic link inside the folder that points outside it.
d = case_dir(E, "symlink-out")
doc, b = fresh(); doc["buffers"][0]["uri"] = "link.bin"
os.makedirs(os.path.join(d, "sub"), exist_ok=True)
open(os.path.join(d, "sub", "in.gltf"), "w").write(json.dumps(doc))
open(os.path.join(d, "in.bin"), "wb").write(bytes(b))
if os.path.lexists(os.path.join(d, "sub", "link.bin")):
    os.remove(os.path.join(d, "sub", "link.bin"))
os.symlink("../in.bin", os.path.join(d, "sub", "link.bin"))
cases.append([E, "symlink-out", os.path.join(d, "sub", "in.gltf"), str(LOAD), "leaves the input's folder", "--height", BRICKS])

# ---- images (height maps and glTF images) of zero or absurd size -------------------------------------
M = "images"
def height_case(name, data, rc, regex, filename="h.png", args=()):
    add(M, name, {"in.glb": SOURCE, filename: data}, rc, regex, ["--height", "@" + filename] + list(args))
height_case("zero-width", png(0, 16), LOAD, "h.png: (cannot read height map|height map has zero size)")
height_case("zero-height", png(16, 0), LOAD, "h.png: (cannot read height map|height map has zero size)")
height_case("zero-by-zero", png(0, 0), LOAD, "h.png: (cannot read height map|height map has zero size)")
height_case("65536-squared", png(65536, 65536, 16, rows=b""), LOAD, "h.png: .*(exceeds the memory budget|cannot)")
height_case("width-2-31", png(2**31 - 1, 1, rows=b""), LOAD, "h.png: .*(exceeds the memory budget|cannot)")
height_case("width-2-32-minus-1", png(2**32 - 1, 2**32 - 1, rows=b""), LOAD, "h.png: .*(exceeds the memory budget|cannot)")
height_case("1000000x1000", png(1000000, 1000, rows=b""), LOAD, "h.png: .*(exceeds the memory budget|cannot)")
height_case("channel-missing", png(4, 4), USAGE, "h.png: height channel 3 does not exist", args=["--height-channel", "3"])
# An OpenEXR file whose data window claims 2^30 x 2^30 pixels.
exr = bytearray(open(os.path.join(sample, "thin.exr"), "rb").read()) if os.path.exists(os.path.join(sample, "thin.exr")) else None
if exr:
    at = exr.find(b"dataWindow\0box2i\0")
    if at >= 0:
        struct.pack_into("<iiii", exr, at + len(b"dataWindow\0box2i\0") + 4, 0, 0, 2**30, 2**30)
        height_case("exr-data-window-2-30", bytes(exr), LOAD, "h.exr: ", filename="h.exr")
# OpenEXR headers whose attributes claim more bytes than the file holds (OpenEXR 3.1 allocated
# them before reading: 2 GB for a 100-byte file), with the .exr name and disguised as .png.
def exr_header(attribute_size):
    head = b"\x76\x2f\x31\x01" + struct.pack("<I", 2)
    head += b"comments\0string\0" + struct.pack("<i", attribute_size) + b"x" * 64
    return head
height_case("exr-attribute-2-gib", exr_header(0x7FFFFFF0), LOAD, "h.exr: malformed OpenEXR header: attribute 'comments' claims",
            filename="h.exr")
height_case("exr-attribute-negative", exr_header(-8), LOAD, "h.exr: malformed OpenEXR header", filename="h.exr")
height_case("exr-attribute-2-gib-named-png", exr_header(0x7FFFFFF0), LOAD, "h.png: malformed OpenEXR header")
def image_size(byte_length):
    def edit(d, b):
        d["bufferViews"].append({"buffer": 0, "byteOffset": 0, "byteLength": byte_length})
        d["images"] = [{"bufferView": len(d["bufferViews"]) - 1, "mimeType": "image/png"}]
    return edit
glb_case(M, "gltf-image-zero-bytes", image_size(0), LOAD, "in.glb: .*image")
# Valid glTF (the validator warns IMAGE_UNRECOGNIZED_FORMAT): images are never decoded, so since
# issue 12 it passes through with a warning, a control case now. A data URI of the same bytes is an
# invalid URI to the validator and stays refused (datauri/image-text-not-png).
glb_case(M, "gltf-image-not-png", image_size(64), 0, "^$")

# ---- height maps that are not images ---------------------------------------------------------------
N = "notimage"
def not_image(name, data, regex="cannot (read|decode) height map", filename="h.png", rc=LOAD):
    add(N, name, {"in.glb": SOURCE, filename: data}, rc, filename + ": " + regex, ["--height", "@" + filename])
not_image("text-as-png", b"this is not an image\n")
not_image("empty-png", b"")
not_image("empty-exr", b"", filename="h.exr")
not_image("random-exr", bytes((i * 7919) % 251 for i in range(4096)), filename="h.exr")
not_image("glb-as-png", SOURCE)
not_image("png-signature-only", b"\x89PNG\r\n\x1a\n")
bricks = open(BRICKS, "rb").read()
not_image("png-truncated-header", bricks[:40])
not_image("png-truncated-pixels", bricks[: len(bricks) // 3])
corrupt = bytearray(bricks)
for i in range(200, len(corrupt) - 200, 97):
    corrupt[i] ^= 0x5A
not_image("png-corrupt-pixels", bytes(corrupt))
not_image("png-empty-idat", png(16, 16, rows=b""))
not_image("png-bad-deflate", png(16, 16, rows=b"\x78\x9c\xff\xff\xff\xff"))
not_image("exr-magic-only", b"\x76\x2f\x31\x01\x02\x00\x00\x00", filename="h.exr", regex="malformed OpenEXR header")
add(N, "missing-file", {"in.glb": SOURCE}, LOAD, "nope.png: cannot read height map", ["--height", "@nope.png"])
os.makedirs(os.path.join(root, N, "directory", "dir.png"), exist_ok=True)
add(N, "directory", {"in.glb": SOURCE}, LOAD, "dir.png: cannot read height map", ["--height", "@dir.png"])

with open(os.path.join(root, "cases.tsv"), "w") as f:
    for c in cases:
        f.write("\t".join(c) + "\n")
print(f"make_cases: {len(cases)} cases in {root}")
