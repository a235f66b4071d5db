"""pole_cases - the UV spheres of issue 21 (item 3 and the near-degenerate pole fans), built from numbers.

  exact:  asset_cases' pole sphere (every pole vertex exactly on its pole, the seam column a copy of
          column 0, the pole rows quads collapsed to triangles).
  double: the same grid computed in double and stored in float, as exporters write it: sin(pi) =
          1.2e-16, so the south pole's vertices lie on a circle of radius ~1e-16 (its row of quads
          keeps one sliver triangle each), and the seam column (phi = 2 pi, sin = -2.4e-16) is 1e-16
          off column 0. Closed to 1e-16: the cooker's tolerance weld must close it. Under an exact
          weld it has issue 21's figures: 44 sliver prisms, 88 boundary edges (44 at the pole, 44 at
          the seam).

Usage: pole_cases.py FOLDER  writes FOLDER/{exact,double}_sphere.glb and FOLDER/height.png (the step map).
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import asset_cases  # noqa: E402

SLICES, STACKS = 44, 22


def double_sphere(slices=SLICES, stacks=STACKS, radius=1.0):
    """Every vertex from the formula (no pole or seam special case); float32 happens in the writer.
    Each quad's first triangle starts at its lower row: in the south pole row that corner is a pole
    vertex, so the sliver's float area is not exactly 0 and it stays a prism under an exact weld
    (from the other corner the 1e-16 edge rounds away)."""
    return asset_cases.pole_sphere(slices, stacks, radius, exact=False)


def write(folder):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "height.png"), "wb") as f:
        f.write(asset_cases.step_height_map())
    for name, mesh in (("exact_sphere", asset_cases.pole_sphere(SLICES, STACKS)), ("double_sphere", double_sphere())):
        b = asset_cases.Builder()
        b.scene([b.primitive(mesh)])
        asset_cases.write_glb(folder, name, b)


if __name__ == "__main__":
    write(sys.argv[1])
