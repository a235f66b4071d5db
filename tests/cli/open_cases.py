"""open_cases - the open shells of the watertightness work, built from numbers.

  patch.glb:    a flat 16 x 16-quad square on y = 0 (x, z in -0.5..0.5, UV 0..1, normals +y): four
                open edges, seen edge-on.
  cylinder.glb: an open tube (no caps) of radius 0.5 along y from -1 to 1, 48 slices x 16 stacks,
                normals outward, u around and v along it: seen through its rim.
  noise.png:    smooth value noise (8 x 8 cells), for outward relief (heights 0 to the scale).
  brick.png:    running-bond bricks with 3-texel mortar lines, for mid-level relief (offset -scale / 2).
  lines.png:    1-texel ridges every 16 texels along u and v (the thin features a march can miss).

Usage: open_cases.py FOLDER
"""
import math
import os
import random
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import asset_cases  # noqa: E402


def noise(size=64, cells=8, seed=7):
    rnd = random.Random(seed)
    g = [[rnd.random() for _ in range(cells + 1)] for _ in range(cells + 1)]

    def value(x, y):
        fx, fy = x * cells / size, y * cells / size
        i, j = int(fx), int(fy)
        u, v = fx - i, fy - j
        u, v = u * u * (3 - 2 * u), v * v * (3 - 2 * v)
        a = g[j][i] * (1 - u) + g[j][i + 1] * u
        b = g[j + 1][i] * (1 - u) + g[j + 1][i + 1] * u
        return int(255 * (a * (1 - v) + b * v))
    return asset_cases.png(size, size, value)


def bricks(size=64):
    def value(x, y):
        shift = size // 8 if (y * 4 // size) % 2 else 0
        mortar = y % (size // 4) < 3 or (x + shift) % (size // 2) < 3
        return 30 if mortar else 220
    return asset_cases.png(size, size, value)


def lines(size=128, every=16):
    return asset_cases.png(size, size, lambda x, y: 255 if x % every == 0 or y % every == 0 else 0)


def cylinder(slices=48, stacks=16, radius=0.5, half_height=1.0):
    positions, normals, uvs = [], [], []
    for j in range(stacks + 1):
        y = -half_height + 2 * half_height * j / stacks
        for i in range(slices + 1):
            phi = 2 * math.pi * (i % slices) / slices  # the seam column repeats column 0 exactly
            n = (math.cos(phi), 0.0, -math.sin(phi))
            positions.append((radius * n[0], y, radius * n[2]))
            normals.append(n)
            uvs.append((i / slices, j / stacks))
    return positions, normals, uvs, asset_cases.grid_triangles(slices, stacks, lambda a, b, c, d: [a, d, c, a, c, b])


def write(folder):
    os.makedirs(folder, exist_ok=True)
    for name, data in (("noise", noise()), ("brick", bricks()), ("lines", lines())):
        with open(os.path.join(folder, name + ".png"), "wb") as f:
            f.write(data)
    for name, mesh in (("patch", asset_cases.plane(16)), ("cylinder", cylinder())):
        b = asset_cases.Builder()
        b.scene([b.primitive(mesh)])
        asset_cases.write_glb(folder, name, b)


if __name__ == "__main__":
    write(sys.argv[1])
