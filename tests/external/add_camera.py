#!/usr/bin/env python3
"""Copies a .glb and adds a perspective camera node matching ppom-render's look-at camera.

usage: add_camera.py --cooked COOKED.glb --eye x,y,z --target x,y,z --fov DEG IN.glb OUT.glb [IN OUT ...]

ppom-render's --eye/--target camera: glm::lookAt(eye, target, up=(0,1,0)), glm::perspective(fov, aspect,
near, far), where near/far stay those of its default orbit camera: range = r / sin(fov/2) with r the
radius of the cooked scene's box (positions pushed out and in along NORMAL by the shell's reach),
near = max(range - 2r, 0.01 range), far = range + 2r. The camera node gets the same eye and
orientation, and the camera yfov, aspectRatio 1, znear and zfar. The BIN chunk is copied unchanged.
"""
import argparse
import math
import os
import struct
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import ppom_glb  # noqa: E402


def read_glb(path):
    try:
        doc, binary = ppom_glb.read(path)
    except ppom_glb.GlbError as e:
        sys.exit(f"add_camera: {path}: {e}")
    if binary is None:
        sys.exit(f"add_camera: {path} is not a .glb with a BIN chunk")
    return doc, binary


def vec3s(doc, binary, accessor_index):
    acc = doc["accessors"][accessor_index]
    if acc["componentType"] != 5126 or acc["type"] != "VEC3" or "sparse" in acc:
        sys.exit("add_camera: only float VEC3 POSITION/NORMAL accessors are supported")
    view = doc["bufferViews"][acc["bufferView"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    stride = view.get("byteStride", 12)
    return [struct.unpack_from("<fff", binary, start + i * stride) for i in range(acc["count"])]


def cooked_bounds(path):
    """The box ppom's loader computes (runtime/src/load.cpp extendBounds) for an untransformed scene."""
    doc, binary = read_glb(path)
    for node in doc.get("nodes", []):
        if any(k in node for k in ("matrix", "translation", "rotation", "scale")):
            sys.exit("add_camera: node transforms are not supported (the sample has none)")
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    for mesh in doc["meshes"]:
        for prim in mesh["primitives"]:
            reach = 0.0
            ext = prim.get("extensions", {}).get("PPOM_prism_shell")
            if ext is not None and "material" in prim:
                m = doc["materials"][prim["material"]].get("extensions", {}).get("PPOM_prism_shell", {})
                scale, off = m.get("heightScale", 1.0), m.get("heightOffset", 0.0)
                reach = max(abs(off), abs(scale + off))
            pos = vec3s(doc, binary, prim["attributes"]["POSITION"])
            nrm = vec3s(doc, binary, prim["attributes"]["NORMAL"])
            for p, n in zip(pos, nrm):
                for sign in (-1.0, 1.0):
                    for c in range(3):
                        w = p[c] + sign * reach * n[c]
                        lo[c], hi[c] = min(lo[c], w), max(hi[c], w)
    return lo, hi


def normalize(v):
    length = math.sqrt(sum(x * x for x in v))
    return [x / length for x in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def look_at_quaternion(eye, target, up=(0.0, 1.0, 0.0)):
    """Rotation taking the camera's -Z to target - eye, with +Y toward up (as glm::lookAt)."""
    z = normalize([e - t for e, t in zip(eye, target)])
    x = normalize(cross(up, z))
    y = cross(z, x)
    m = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]  # columns x, y, z
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 0.5 / math.sqrt(trace + 1.0)
        q = [(m[2][1] - m[1][2]) * s, (m[0][2] - m[2][0]) * s, (m[1][0] - m[0][1]) * s, 0.25 / s]
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2])
        q = [0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]
    elif m[1][1] > m[2][2]:
        s = 2.0 * math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2])
        q = [(m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1])
        q = [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s, (m[1][0] - m[0][1]) / s]
    return normalize(q)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cooked", required=True)
    ap.add_argument("--eye", required=True)
    ap.add_argument("--target", required=True)
    ap.add_argument("--fov", type=float, required=True)
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    if len(args.files) % 2:
        sys.exit("add_camera: files come in IN OUT pairs")
    eye = [float(v) for v in args.eye.split(",")]
    target = [float(v) for v in args.target.split(",")]
    lo, hi = cooked_bounds(args.cooked)
    radius = max(math.sqrt(sum(0.25 * (h - l) ** 2 for l, h in zip(lo, hi))), 1e-3)
    half = 0.5 * math.radians(args.fov)
    rng = radius / math.sin(half)
    znear, zfar = max(rng - 2.0 * radius, rng * 0.01), rng + 2.0 * radius
    rotation = look_at_quaternion(eye, target)
    print(f"camera: eye {eye} target {target} yfov {args.fov} deg, znear {znear:.4f} zfar {zfar:.4f}")
    for src, dst in zip(args.files[0::2], args.files[1::2]):
        doc, binary = read_glb(src)
        cameras = doc.setdefault("cameras", [])
        cameras.append({"type": "perspective", "name": "ppom-render look-at",
                        "perspective": {"yfov": math.radians(args.fov), "aspectRatio": 1.0,
                                        "znear": znear, "zfar": zfar}})
        nodes = doc.setdefault("nodes", [])
        nodes.append({"name": "ppom-render camera", "camera": len(cameras) - 1,
                      "translation": eye, "rotation": rotation})
        scene = doc["scenes"][doc.get("scene", 0)]
        scene.setdefault("nodes", []).append(len(nodes) - 1)
        ppom_glb.write(dst, doc, binary)


if __name__ == "__main__":
    main()
