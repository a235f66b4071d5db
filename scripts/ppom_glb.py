"""ppom_glb - a glTF file as (JSON document, binary chunk), read and written back.

The one GLB reader and writer of the project's Python scripts and tests. Import it relative to the
importing file, so it works from any working directory:

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
    import ppom_glb

read() takes a .glb (JSON chunk and the first BIN chunk) or a .gltf (JSON only, binary None),
told apart by the GLB magic rather than the file name. Every malformed container raises GlbError
with a message naming the problem; the caller adds the file name.
"""
import json
import struct

MAGIC = b"glTF"
VERSION = 2
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
HEADER = struct.Struct("<4sII")  # magic, version, total length
CHUNK_HEADER = struct.Struct("<II")  # length, type


class GlbError(Exception):
    pass


def parse(data):
    """(document, binary chunk bytes or None) of a file's bytes."""
    if data[:4] != MAGIC:
        try:
            return json.loads(data.decode("utf-8")), None
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            raise GlbError(f"not a glTF JSON file: {e}")
    if len(data) < HEADER.size + CHUNK_HEADER.size:
        raise GlbError("GLB shorter than its header")
    _, version, length = HEADER.unpack_from(data, 0)
    if version != VERSION:
        raise GlbError(f"GLB container version {version}, expected {VERSION}")
    if length != len(data):
        raise GlbError(f"GLB header length {length} differs from the file size {len(data)}")
    doc, binary, offset = None, None, HEADER.size
    while offset + CHUNK_HEADER.size <= len(data):
        chunk_length, chunk_type = CHUNK_HEADER.unpack_from(data, offset)
        body = data[offset + CHUNK_HEADER.size:offset + CHUNK_HEADER.size + chunk_length]
        if len(body) != chunk_length:
            raise GlbError(f"GLB chunk at byte {offset} runs past the end of the file")
        if doc is None:
            if chunk_type != CHUNK_JSON:
                raise GlbError("first GLB chunk is not JSON")
            try:
                doc = json.loads(body.decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError) as e:
                raise GlbError(f"GLB JSON chunk does not parse: {e}")
        elif chunk_type == CHUNK_BIN and binary is None:
            binary = bytes(body)
        offset += CHUNK_HEADER.size + chunk_length
    if doc is None:
        raise GlbError("GLB has no JSON chunk")
    return doc, binary


def read(path):
    with open(path, "rb") as f:
        return parse(f.read())


def pack_json_text(text, binary=None):
    """A GLB around JSON given as bytes (so a test can write JSON no serializer would produce)."""
    text = bytes(text) + b" " * (-len(text) % 4)  # chunks are 4-byte aligned; JSON pads with spaces
    body = CHUNK_HEADER.pack(len(text), CHUNK_JSON) + text
    if binary:
        padded = bytes(binary) + b"\0" * (-len(binary) % 4)
        body += CHUNK_HEADER.pack(len(padded), CHUNK_BIN) + padded
    return HEADER.pack(MAGIC, VERSION, HEADER.size + len(body)) + body


def pack(doc, binary=None):
    """GLB bytes of a document and its binary chunk (none when binary is empty or None)."""
    return pack_json_text(json.dumps(doc, separators=(",", ":")).encode("utf-8"), binary)


def write(path, doc, binary=None):
    with open(path, "wb") as f:
        f.write(pack(doc, binary))
