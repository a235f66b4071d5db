#!/usr/bin/env python3
"""gl_equivalence.py SOURCE_DIR - the cross-compiled HLSL programs behave like the GLSL ones in Mesa.

Cross-compiles the HLSL entry points with scripts/hlsl-to-glsl.sh, then in an OSMesa (llvmpipe)
OpenGL 4.5 core context, for each program the renderer builds:
links the native GLSL program (includes resolved like runtime/src/shader_sources.cpp) and the
cross-compiled one, compares their active interfaces (uniform block and storage block bindings and
sizes, block member offsets, matrix strides and layouts, sampler units), renders a small scene with
both and compares colour, depth and the counters bit for bit. The programs are the variants of
shaders/ppom_variants.txt, with and without PPOM_USE_COUNTERS.

Prints one line per program and exits 1 on any difference, 77 (skip) without libOSMesa.
Needs glslangValidator and spirv-cross (through the script); no C++ build.
"""
import ctypes as C
import math
import os
import re
import struct
import subprocess
import sys
import tempfile

W = H = 64


class GL:
    """The few GL 4.5 entry points used, through OSMesaGetProcAddress."""

    def __init__(self):
        osm = C.CDLL("libOSMesa.so.8")
        osm.OSMesaCreateContextAttribs.restype = C.c_void_p
        osm.OSMesaCreateContextAttribs.argtypes = [C.POINTER(C.c_int), C.c_void_p]
        osm.OSMesaMakeCurrent.argtypes = [C.c_void_p, C.c_void_p, C.c_uint, C.c_int, C.c_int]
        osm.OSMesaGetProcAddress.restype = C.c_void_p
        osm.OSMesaGetProcAddress.argtypes = [C.c_char_p]
        # format RGBA, 24 depth bits, core profile 4.5
        attrs = (C.c_int * 11)(0x22, 0x1908, 0x30, 24, 0x33, 0x34, 0x36, 4, 0x37, 5, 0)
        self.ctx = osm.OSMesaCreateContextAttribs(attrs, None)
        if not self.ctx:
            raise RuntimeError("no OpenGL 4.5 core context from OSMesa")
        self.colour = C.create_string_buffer(W * H * 4)
        if not osm.OSMesaMakeCurrent(self.ctx, self.colour, 0x1401, W, H):
            raise RuntimeError("OSMesaMakeCurrent failed")
        u, i, p, f = C.c_uint, C.c_int, C.c_void_p, C.c_float
        pu, pi = C.POINTER(u), C.POINTER(i)
        sigs = {
            "glGetString": (C.c_char_p, u), "glGetError": (u,),
            "glCreateShader": (u, u), "glShaderSource": (None, u, i, C.POINTER(C.c_char_p), p),
            "glCompileShader": (None, u), "glGetShaderiv": (None, u, u, pi),
            "glGetShaderInfoLog": (None, u, i, p, C.c_char_p), "glCreateProgram": (u,),
            "glAttachShader": (None, u, u), "glLinkProgram": (None, u), "glGetProgramiv": (None, u, u, pi),
            "glGetProgramInfoLog": (None, u, i, p, C.c_char_p),
            "glGetProgramInterfaceiv": (None, u, u, u, pi),
            "glGetProgramResourceName": (None, u, u, u, i, p, C.c_char_p),
            "glGetProgramResourceiv": (None, u, u, u, i, pu, i, p, pi), "glGetUniformiv": (None, u, i, pi),
            "glCreateBuffers": (None, i, pu), "glNamedBufferStorage": (None, u, C.c_ssize_t, p, u),
            "glNamedBufferSubData": (None, u, C.c_ssize_t, C.c_ssize_t, p),
            "glGetNamedBufferSubData": (None, u, C.c_ssize_t, C.c_ssize_t, p),
            "glBindBufferBase": (None, u, u, u), "glCreateTextures": (None, u, i, pu),
            "glTextureStorage2D": (None, u, i, u, i, i),
            "glTextureSubImage2D": (None, u, i, i, i, i, i, u, u, p), "glTextureParameteri": (None, u, u, i),
            "glBindTextureUnit": (None, u, u), "glCreateVertexArrays": (None, i, pu),
            "glBindVertexArray": (None, u), "glUseProgram": (None, u), "glViewport": (None, i, i, i, i),
            "glClearColor": (None, f, f, f, f), "glClear": (None, u), "glEnable": (None, u),
            "glDrawArrays": (None, u, i, i), "glFinish": (None,), "glReadPixels": (None, i, i, i, i, u, u, p),
        }
        for name, (res, *args) in sigs.items():
            addr = osm.OSMesaGetProcAddress(name.encode())
            if not addr:
                raise RuntimeError("no " + name)
            setattr(self, name[2:], C.CFUNCTYPE(res, *args)(addr))

    def shader(self, kind, src):
        s = self.CreateShader(kind)
        self.ShaderSource(s, 1, (C.c_char_p * 1)(src.encode()), None)
        self.CompileShader(s)
        ok = C.c_int()
        self.GetShaderiv(s, 0x8B81, C.byref(ok))
        if not ok.value:
            log = C.create_string_buffer(1 << 16)
            self.GetShaderInfoLog(s, 1 << 16, None, log)
            raise RuntimeError("compile: " + log.value.decode())
        return s

    def program(self, vs, fs):
        pr = self.CreateProgram()
        self.AttachShader(pr, self.shader(0x8B31, vs))
        self.AttachShader(pr, self.shader(0x8B30, fs))
        self.LinkProgram(pr)
        ok = C.c_int()
        self.GetProgramiv(pr, 0x8B82, C.byref(ok))
        if not ok.value:
            log = C.create_string_buffer(1 << 16)
            self.GetProgramInfoLog(pr, 1 << 16, None, log)
            raise RuntimeError("link: " + log.value.decode())
        return pr

    def interface(self, pr):
        """Active resources of a program as comparable lines (names of blocks left out: they differ)."""
        def count(iface):
            n = C.c_int()
            self.GetProgramInterfaceiv(pr, iface, 0x92F5, C.byref(n))
            return n.value

        def props(iface, k, ps):
            arr, out = (C.c_uint * len(ps))(*ps), (C.c_int * len(ps))()
            self.GetProgramResourceiv(pr, iface, k, len(ps), arr, len(ps), None, out)
            return list(out)

        def name(iface, k):
            b = C.create_string_buffer(256)
            self.GetProgramResourceName(pr, iface, k, 256, None, b)
            return b.value.decode()

        lines = []
        for k in range(count(0x92E2)):  # GL_UNIFORM_BLOCK: binding, data size
            lines.append("uniform block binding %d size %d" % tuple(props(0x92E2, k, [0x9302, 0x9303])))
        samplers = []
        for k in range(count(0x92E1)):  # GL_UNIFORM: type, offset, block, matrix stride, row major, location
            typ, off, blk, mstride, rowm, loc = props(0x92E1, k, [0x92FA, 0x92FC, 0x92FD, 0x92FF, 0x9300, 0x930E])
            if blk >= 0:
                lines.append("  uniform %s type 0x%x offset %d matrix_stride %d row_major %d" % (
                    name(0x92E1, k).split(".")[-1], typ, off, mstride, rowm))
            else:
                unit = C.c_int()
                self.GetUniformiv(pr, loc, C.byref(unit))
                samplers.append("sampler type 0x%x unit %d" % (typ, unit.value))
        lines += sorted(set(samplers))  # SPIRV-Cross adds a second sampler2D (Load's), same unit
        for k in range(count(0x92E6)):  # GL_SHADER_STORAGE_BLOCK
            lines.append("storage block binding %d size %d" % tuple(props(0x92E6, k, [0x9302, 0x9303])))
        return sorted(lines), len(samplers)


def resolve(path, defines=()):
    """The GLSL with includes inlined, as runtime/src/shader_sources.cpp does (without its #line)."""
    out = []
    for line in open(path):
        t = line.strip()
        if t.startswith("#extension GL_GOOGLE_include_directive"):
            continue
        m = re.match(r'#include "(.*)"', t)
        if m:
            out.append(resolve(os.path.normpath(os.path.join(os.path.dirname(path), m.group(1)))))
            continue
        out.append(line)
        if t.startswith("#version"):
            out.extend("#define %s 1\n" % d for d in defines)
    return "".join(out)


def listed_programs(root):
    """(label, program, defines) for every variant of shaders/ppom_variants.txt, with and without
    the counters."""
    out = []
    for line in open(os.path.join(root, "shaders/ppom_variants.txt")):
        if not line[:1].isalpha():
            continue
        program, feature = line.split()[:2]
        for counters in (True, False):
            defines = ([] if feature == "-" else feature.split("+")) + (["PPOM_USE_COUNTERS"] if counters else [])
            out.append((" ".join([program] + ["-D" + d for d in defines]), program, defines))
    return out


def normalize(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def matmul(a, b):  # column-major 4x4
    return [sum(a[r + 4 * k] * b[k + 4 * c] for k in range(4)) for c in range(4) for r in range(4)]


class Scene:
    """Two prisms over a quad with slanted extrusion directions, a 64x64 height map with its max-mip
    chain, shadows, AO and max-mip skipping on, a translated model matrix (a transposed matrix
    upload would show)."""

    def __init__(self, gl):
        self.gl = gl
        self.buffers = {}
        n = 64
        levels = [[int(65535 * (0.5 + 0.5 * math.sin(x * 0.4) * math.cos(y * 0.3))) for y in range(n) for x in range(n)]]
        while n > 1:
            prev, m = levels[-1], n // 2
            levels.append([max(prev[(2 * y + dy) * n + 2 * x + dx] for dx in (0, 1) for dy in (0, 1))
                           for y in range(m) for x in range(m)])
            n = m
        lo, hi = min(levels[0]), max(levels[0])
        data = {
            1: ([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0], "f"),                             # positions
            2: ([-0.1, -0.1, 1, 0.1, -0.1, 1, 0.1, 0.1, 1, -0.1, 0.1, 1], "f"),             # extrusion
            3: ([0, 0, 1, 0, 1, 1, 0, 1], "f"),                                             # uvs
            4: ([0, 1, 2, 0, 2, 3], "I"), 5: ([0, 1], "I"), 6: ([lo | hi << 16] * 2, "I"),  # indices, prisms, bounds
            7: ([0b101, 0b010], "I"), 8: ([0, 0, 0, 0], "I"), 9: ([0, 1], "I"),             # diagonals, counters, list
            13: (self.HIT_DEPTH_CLEAR, "I"),  # the culling variants' hit depths (1.0f) and hull-fragment counts
        }
        for binding, (values, fmt) in data.items():
            self.buffers[binding] = self.buffer(struct.pack("<%d%s" % (len(values), fmt), *values))
            gl.BindBufferBase(0x90D2, binding, self.buffers[binding])
        tex = C.c_uint()
        gl.CreateTextures(0x0DE1, 1, C.byref(tex))
        gl.TextureStorage2D(tex.value, len(levels), 0x822A, 64, 64)  # GL_R16
        for k, level in enumerate(levels):
            s = 64 >> k
            gl.TextureSubImage2D(tex.value, k, 0, 0, s, s, 0x1903, 0x1403, struct.pack("<%dH" % len(level), *level))
        gl.TextureParameteri(tex.value, 0x2801, 0x2701)  # LINEAR_MIPMAP_NEAREST
        gl.TextureParameteri(tex.value, 0x2800, 0x2601)  # LINEAR
        gl.BindTextureUnit(0, tex.value)
        self.levels = len(levels)
        self.frame_buffer = self.buffer(self.frame(self.OUTSIDE, self.levels))
        gl.BindBufferBase(0x8A11, 0, self.frame_buffer)
        vao = C.c_uint()
        gl.CreateVertexArrays(1, C.byref(vao))
        gl.BindVertexArray(vao.value)
        gl.Viewport(0, 0, W, H)
        gl.Enable(0x0B71)  # depth test

    HIT_DEPTH_CLEAR = [0x3F800000] * (W * H) + [0] * (W * H)
    OUTSIDE = [0.9, -2.2, 1.3]
    # Inside prism 0 (object (0.4, -0.4) at w = 0.12, above the surface there): the inside pass.
    INSIDE = [0.5, -0.45, 0.12]

    def look_from(self, eye):
        raw = self.frame(eye, self.levels)
        self.gl.NamedBufferSubData(self.frame_buffer, 0, len(raw), raw)

    def buffer(self, raw):
        b = C.c_uint()
        self.gl.CreateBuffers(1, C.byref(b))
        self.gl.NamedBufferStorage(b.value, len(raw), raw, 0x0100)  # dynamic storage
        return b.value

    @staticmethod
    def frame(eye, levels):
        target = [0, 0, 0.05]
        fwd = normalize([target[j] - eye[j] for j in range(3)])
        side = normalize(cross(fwd, [0, 0, 1]))
        up = cross(side, fwd)
        view = [side[0], up[0], -fwd[0], 0, side[1], up[1], -fwd[1], 0, side[2], up[2], -fwd[2], 0,
                -sum(side[j] * eye[j] for j in range(3)), -sum(up[j] * eye[j] for j in range(3)),
                sum(fwd[j] * eye[j] for j in range(3)), 1]
        fy, near, far = 1 / math.tan(math.radians(20)), 0.05, 50.0
        proj = [fy, 0, 0, 0, 0, fy, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, 2 * far * near / (near - far), 0]
        model = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, -0.05, 0, 1]
        camera_obj = [eye[0] - 0.1, eye[1] + 0.05, eye[2], 1]
        floats = (model + matmul(proj, view) + camera_obj + normalize([0.4, 0.8, 0.45]) + [0] + [0.8, 0.7, 0.6, 1] +
                  [0.15, 0.0, 64, 64] + [0.1, 0.05, 0.3, 0] + [1.0, 1.0, 0, 0])
        ints = [8, 64, 5, levels, 1, 1, 4, H]  # steps: min, max, refine, levels; switches: shadows, AO, dirs, target height
        tuning = [1.0, 0.0, 0.1, 6.0]
        return struct.pack("<56f8i4f4i", *(floats + ints + tuning + [0, 2, W, 0]))  # wrap: repeat, mirror; target width

    def draw(self, program, vertices):
        gl = self.gl
        gl.NamedBufferSubData(self.buffers[8], 0, 16, b"\0" * 16)
        clear = struct.pack("<%dI" % len(self.HIT_DEPTH_CLEAR), *self.HIT_DEPTH_CLEAR)
        gl.NamedBufferSubData(self.buffers[13], 0, len(clear), clear)
        gl.ClearColor(0.1, 0.2, 0.3, 1)
        gl.Clear(0x4100)
        gl.UseProgram(program)
        gl.DrawArrays(4, 0, vertices)
        gl.Finish()
        colour, depth, counters = (C.create_string_buffer(W * H * 4), C.create_string_buffer(W * H * 4),
                                   C.create_string_buffer(16))
        gl.ReadPixels(0, 0, W, H, 0x1908, 0x1401, colour)
        gl.ReadPixels(0, 0, W, H, 0x1902, 0x1406, depth)
        gl.GetNamedBufferSubData(self.buffers[8], 0, 16, counters)
        if gl.GetError():
            raise RuntimeError("GL error while drawing")
        return colour.raw, depth.raw, struct.unpack("<4I", counters.raw)[:3]


def main(argv):
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    root = os.path.abspath(argv[0])
    try:
        gl = GL()
    except OSError as e:
        print("gl_equivalence: skipped, no OSMesa (%s)" % e)
        return 77
    print("gl_equivalence: %s | %s" % (gl.GetString(0x1F02).decode(), gl.GetString(0x1F01).decode()))
    failed = 0
    with tempfile.TemporaryDirectory(prefix="gl_equivalence.") as tmp:
        scene = Scene(gl)
        for label, program, defines in listed_programs(root):
            vertices = 2 * 24 if program == "prism" else 6  # two prisms, or two base triangles
            eye = Scene.INSIDE if "PPOM_USE_INSIDE_PASS" in defines else Scene.OUTSIDE
            try:
                cross_src = []
                for stage in ("vert", "frag"):
                    out = os.path.join(tmp, "%s.%s.glsl" % (label.replace(" ", ""), stage))
                    cmd = ["bash", os.path.join(root, "scripts/hlsl-to-glsl.sh"),
                           os.path.join(root, "shaders/hlsl", "%s.%s.hlsl" % (program, stage)), stage, out]
                    cmd += ["-D" + d for d in defines]
                    r = subprocess.run(cmd, capture_output=True, text=True)
                    if r.returncode:
                        raise RuntimeError(r.stderr.strip())
                    cross_src.append(open(out).read())
                glsl = os.path.join(root, "shaders/glsl")
                native = gl.program(resolve(os.path.join(glsl, program + ".vert"), defines),
                                    resolve(os.path.join(glsl, program + ".frag"), defines))
                hlsl = gl.program(*cross_src)
                (ni, _), (hi, hsamplers) = gl.interface(native), gl.interface(hlsl)
                scene.look_from(eye)
                a, b = scene.draw(native, vertices), scene.draw(hlsl, vertices)
            except RuntimeError as e:
                print("FAIL %s: %s" % (label, e))
                failed += 1
                continue
            covered = sum(1 for k in range(0, W * H * 4, 4) if a[0][k:k + 3] != bytes([26, 51, 76]))
            colour = sum(1 for k in range(0, W * H * 4, 4) if a[0][k:k + 4] != b[0][k:k + 4])
            depth = sum(1 for k in range(0, W * H * 4, 4) if a[1][k:k + 4] != b[1][k:k + 4])
            same = ni == hi and a == b
            if program == "resolve":  # it writes depth only: the colour of a fragment it keeps is undefined
                covered = sum(1 for k in range(0, W * H * 4, 4) if a[1][k:k + 4] != b"\0\0\x80\x3f")
                colour = 0
                same = ni == hi and a[1:] == b[1:]
            failed += not same
            print("%s %s: interface %s (%d sampler uniforms in HLSL's), %d px covered, %d colour / %d depth px "
                  "differ, counters native %s hlsl %s" % ("PASS" if same else "FAIL", label,
                                                         "same" if ni == hi else "DIFFERS", hsamplers, covered,
                                                         colour, depth, a[2], b[2]))
            if ni != hi:
                for line in sorted(set(ni) ^ set(hi)):
                    print("    %s %s" % ("native:" if line in ni else "hlsl:  ", line))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
