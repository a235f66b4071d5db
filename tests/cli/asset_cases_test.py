#!/usr/bin/env python3
"""asset_cases_test.py PPOM_COOK SOURCE_DIR - issue 12's classes of glTF (asset_cases.py) through ppom-cook.

Every case is cooked three ways: to a .glb, to a .gltf in another folder (images re-pointed) and to an
embedded .gltf. Each cook must exit as the case says, print the warnings it names ("Warning: FILE: ..."),
write a report with the same warnings and the figures the case names (prisms, degenerate triangles,
boundary and non-manifold edges), and pass the case's checks on the output document. A refused cook
(an invalid input, or --strict) must leave no output. The pole sphere is cooked with -j 1 and -j 2 too:
the bytes must be the same. Then tests/cli/validate_pairs.mjs runs the Khronos glTF-Validator on every
output against its input (a valid input gives an output with no error, and no output has a warning
code its input lacks), and scripts/check-extension-schema.py --data checks the cooked extension,
reciprocal neighbour links included. Prints "N passed, M failed".
"""
import base64
import json
import os
import subprocess
import sys
import tempfile
from urllib.parse import unquote

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import asset_cases  # noqa: E402  (beside this file)
import ppom_glb  # noqa: E402  (asset_cases put scripts/ on the path)

cook, source = sys.argv[1], sys.argv[2]
failures = []
passed = 0


def expect(condition, label, detail=""):
    global passed
    if condition:
        passed += 1
    else:
        failures.append(label)
        print("FAIL: %s%s" % (label, ": " + detail if detail else ""))


def run_cook(inp, out, spec, extra):
    report = out + ".report.json"
    args = [cook, "-i", inp, "-o", out, "--height", os.path.join(spec["dir"], "height.png"), "--height-scale", "0.05",
            "--height-offset", "-0.02", "-r", report] + extra + spec.get("args", [])
    p = subprocess.run(args, capture_output=True, text=True)
    with open(report) as f:
        return p, json.load(f)


def check_cook(name, label, p, report, out, spec):
    want = spec.get("exit", 0)
    expect(p.returncode == want, "%s %s: exit code" % (name, label), "%d, expected %d: %s" % (p.returncode, want, p.stderr))
    warnings = [line[len("Warning: "):] for line in p.stderr.splitlines() if line.startswith("Warning: ")]
    for w in spec.get("warnings", []):
        expect(any(w in line and line.startswith(os.path.join(spec["dir"], spec["input"])) for line in warnings),
               "%s %s: warning '%s'" % (name, label, w), p.stderr)
    expect(report["warnings"] == warnings, "%s %s: the report lists the warnings printed" % (name, label))
    for key, field in (("triangles", "triangles"), ("prisms", "prisms"), ("degenerate", "degenerateTriangles"),
                       ("boundary", "boundaryEdges"), ("nonManifold", "nonManifoldEdges")):
        if key in spec:
            expect(report[field] == spec[key], "%s %s: %s" % (name, label, field), "%s, expected %s" % (report[field], spec[key]))
    if want != 0:
        expect(spec["error"] in p.stderr and "Error: " in p.stderr, "%s %s: the error names the problem" % (name, label), p.stderr)
        folder = os.path.dirname(out)
        left = [f for f in os.listdir(folder) if f.startswith(os.path.basename(out)) and not f.endswith(".report.json")]
        expect(not left, "%s %s: nothing written" % (name, label), " ".join(left))
        return False
    return os.path.exists(out)


# ---- checks on output documents -------------------------------------------------------------------

def read_output(path):
    doc, binary = ppom_glb.read(path)
    return doc, binary


def check_no_buffers(doc, binary, out, inp, spec=None):
    return "buffers" not in doc and "bufferViews" not in doc and binary is None


def image_bytes(doc, binary, image, folder):
    if "bufferView" in image:
        view = doc["bufferViews"][image["bufferView"]]
        data = binary if binary is not None else base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
        return data[view.get("byteOffset", 0):view.get("byteOffset", 0) + view["byteLength"]]
    uri = image["uri"]
    if uri.startswith("data:"):
        return base64.b64decode(uri.split(",", 1)[1])
    with open(os.path.join(folder, unquote(uri)), "rb") as f:
        return f.read()


def check_images_carried(doc, binary, out, inp, spec=None):
    """Every image holds the input's bytes; in a GLB each has bufferView + mimeType unless it is of no
    known format (then it keeps a URI to the file); no bufferView object holds image keys."""
    src_doc, src_bin = read_output(inp)
    ok = len(doc.get("images", [])) == len(src_doc.get("images", []))
    for view in doc.get("bufferViews", []):
        ok &= "bufferView" not in view and "mimeType" not in view and "uri" not in view
    for i, image in enumerate(doc.get("images", [])):
        want = image_bytes(src_doc, src_bin, src_doc["images"][i], os.path.dirname(inp))
        ok &= image_bytes(doc, binary, image, os.path.dirname(out)) == want
        known = asset_cases.image_format(want) is not None
        if out.endswith(".glb") and known:
            ok &= "uri" not in image and "bufferView" in image and image.get("mimeType") == asset_cases.image_format(want)
        if out.endswith("-embedded.gltf") and known:
            ok &= image.get("uri", "").startswith("data:") or "bufferView" in image
    return ok


def check_one_buffer(doc, binary, out, inp, spec=None):
    return len(doc.get("buffers", [])) == 1


def check_untouched(doc, binary, out, inp, spec=None):
    src_doc, _ = read_output(inp)
    prims, src = doc["meshes"][0]["primitives"], src_doc["meshes"][0]["primitives"]
    return "extensions" in prims[0] and all(prims[k] == src[k] for k in (1, 2, 3))


def check_dataless_buffer_carried(doc, binary, out, inp, spec):
    """The input's URI-less buffer is in the output as it was (no URI, same byteLength), and every
    view the input had into it still points at it with the same offset and length."""
    src_doc, _ = read_output(inp)
    carried = [i for i, b in enumerate(doc.get("buffers", [])) if b == spec["dataless"]]
    source = [i for i, b in enumerate(src_doc["buffers"]) if "uri" not in b]
    if len(carried) != 1 or len(source) != 1:
        return False
    def views(d, buffer):
        return sorted((v.get("byteOffset", 0), v["byteLength"]) for v in d["bufferViews"] if v["buffer"] == buffer)
    return views(doc, carried[0]) == views(src_doc, source[0])


def check_renders(doc, binary, out, inp, spec):
    """ppom-render (beside ppom-cook) loads the output and draws it: nothing a cooked file carries
    through (an image nothing samples, wherever it points; a primitive whose bytes are not in the
    file) may stop the runtime."""
    render = os.path.join(os.path.dirname(cook), "ppom-render")
    png = out + ".render.png"
    # A .gltf cooked into sub/ points back at the input's images: the runtime follows such URIs
    # only when told to.
    outside = ["--allow-external-uris"] if os.path.basename(os.path.dirname(out)) == "sub" else []
    # Under the sanitizer run (scripts/test.sh) this test is in the LeakSanitizer group, but the
    # GL driver (Mesa's llvmpipe, loaded at run time) keeps allocations LeakSanitizer cannot name;
    # the render tests run ppom-render without leak checks for the same reason.
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":detect_leaks=0"
    p = subprocess.run([render, "-i", out, "-o", png, "--size", "64x64"] + outside, capture_output=True, text=True, env=env)
    ok = p.returncode == 0 and os.path.getsize(png) > 0
    if not ok:
        print("ppom-render: exit %d: %s" % (p.returncode, p.stderr.strip()))
    return ok


CHECKS = {"dataless_buffer_carried": check_dataless_buffer_carried, "renders": check_renders,
          "no_buffers": check_no_buffers, "images_carried": check_images_carried, "one_buffer": check_one_buffer,
          "primitives_1_2_3_untouched": check_untouched}


def main():
    pairs, cooked = [], []
    with tempfile.TemporaryDirectory(prefix="ppom-asset-cases-") as work:
        specs = asset_cases.write_cases(os.path.join(work, "in"))
        for name, spec in specs.items():
            inp = os.path.join(spec["dir"], spec["input"])
            folder = os.path.join(work, "out", name)
            os.makedirs(os.path.join(folder, "sub"))
            for label, out, extra in (("glb", os.path.join(folder, name + ".glb"), []),
                                      ("gltf", os.path.join(folder, "sub", name + ".gltf"), []),
                                      ("embedded", os.path.join(folder, name + "-embedded.gltf"), ["--embed"])):
                p, report = run_cook(inp, out, spec, extra)
                if not check_cook(name, label, p, report, out, spec):
                    continue
                doc, binary = read_output(out)
                for check in spec.get("checks", []):
                    expect(CHECKS[check](doc, binary, out, inp, spec), "%s %s: %s" % (name, label, check))
                pairs.append([inp, out])
                if report["prisms"] > 0:
                    cooked.append(out)
        sphere = specs["pole_sphere"]
        outs = [os.path.join(work, "out", "pole-j%d.glb" % j) for j in (1, 2)]
        for j, out in zip((1, 2), outs):
            run_cook(os.path.join(sphere["dir"], sphere["input"]), out, sphere, ["-j", str(j)])
        with open(outs[0], "rb") as a, open(outs[1], "rb") as b:
            expect(a.read() == b.read(), "pole_sphere: byte-identical for -j 1 and -j 2")

        pairs_file = os.path.join(work, "pairs.json")
        with open(pairs_file, "w") as f:
            json.dump(pairs, f)
        v = subprocess.run(["node", os.path.join(source, "tests", "cli", "validate_pairs.mjs"), pairs_file],
                           capture_output=True, text=True)
        print(v.stdout, end="")
        expect(v.returncode == 0, "glTF-Validator on %d outputs" % len(pairs), v.stderr)
        # Debian's python3-jsonschema belongs to /usr/bin/python3 (scripts/install-deps.sh).
        s = subprocess.run(["/usr/bin/python3", os.path.join(source, "scripts", "check-extension-schema.py"), "--data"] + cooked,
                           capture_output=True, text=True)
        expect(s.returncode == 0, "extension schema and data of %d cooked outputs" % len(cooked), s.stdout + s.stderr)
    print("%d passed, %d failed" % (passed, len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
