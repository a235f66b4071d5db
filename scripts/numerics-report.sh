#!/usr/bin/env bash
# numerics-report.sh [CANDIDATE_REPORT] - run the numerics report and write docs/numerics.md.
#
# Builds nothing: it runs build/bin/numerics_report (override with NUMERICS_REPORT=path), which
# measures the shared core in float, with and without FMA contraction, against a double reference
# over the hard cases of DESIGN section 4 (tests/numerics/). With CANDIDATE_REPORT, the path of a
# numerics_report built against a patched core (see "Measuring a candidate core" in the output),
# its tables are added as "With the recommended patch".
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
bin=${NUMERICS_REPORT:-$root/build/bin/numerics_report}
candidate=${1:-}
out=$root/docs/numerics.md
patch_file=$root/tests/numerics/ppom_core-numerics.patch

if [ ! -x "$bin" ]; then
  echo "numerics-report: $bin not found; build it first: cmake --build build --target numerics_report" >&2
  exit 2
fi
if [ -n "$candidate" ] && [ ! -x "$candidate" ]; then
  echo "numerics-report: candidate $candidate is not an executable" >&2
  exit 2
fi

tmp=$(mktemp "${TMPDIR:-/tmp}/numerics.XXXXXX")
trap 'rm -f "$tmp"' EXIT

cpu=$(grep -m1 '^model name' /proc/cpuinfo 2>/dev/null | sed 's/^model name[[:space:]]*:[[:space:]]*//' || true)
fma=no
grep -qw fma /proc/cpuinfo 2>/dev/null && fma=yes

{
  echo "# Numerical stability of the shared core"
  echo
  echo "Generated on $(date -u +%Y-%m-%d) by \`scripts/numerics-report.sh${candidate:+ $candidate}\`, which ran"
  echo "\`${bin#"$root"/}\`${cpu:+ on $cpu} (FMA: $fma). Regenerate after changing \`shaders/core/\` or"
  echo "\`tests/numerics/\`; the GoogleTest suite \`ppom_numerics_tests\` (FMA) and \`ppom_numerics_tests_nofma\`"
  echo "(\`ctest -L numerics\`) asserts the same cases."
  echo
  echo "## Method"
  echo
  cat <<'EOF'
Each case is a seeded distribution of prisms (or patches, triangles) and rays. The core
(`shaders/core/ppom_core.h`, compiled as C++ through glm in float, once with
`-ffp-contract=fast -mfma` and once with `-ffp-contract=off`) answers every query; a reference
written independently in double answers the same query on the same float inputs:
ray/triangle by Pluecker coordinates, ray/bilinear patch by projecting the patch along the ray
and subdividing the parameter square (pruned by the convex hull of the projected corners) down
to Newton / Levenberg-Marquardt on `(u, v)`, the prism as every crossing of its five faces (first
entry to last exit, as the core defines the segment), and an inverse of `P(b, w)` by Newton for
depths.

A query is *judged* only when its answer does not depend on rounding: the reference puts the
crossing inside its face by more than `r - 1e-5` or outside by more than `1e-5 + r`, where `1e-5`
is the core's parameter tolerance and `r = 16 * 2^-24 * S / L / sin(angle)` a generous bound of
its rounding (`S` the largest coordinate or camera distance, `L` the feature size). Near-tangent
roots, roots on collapsed rulings, tiny chords and rays nearly tangent to the face they start on
are ambiguous. A *miss*: the reference hits, the core does not. A *false hit*: the core claims a
point more than `1e-4 L` (plus rounding) off the ray. *Wrong*: both hit but `t` differs by more
than `1e-2 L` and more than 64 roundings over the sine of the crossing angle. For cooked shells
(`ppom::cook::buildShell` over `ppom::samples` meshes, random bounds per triangle) dense rays go
through every shared slab, edge and vertex ruling, including the cap edges; a *gap* is a stretch
of the reference's union of prism segments that no core segment covers and that reaches more than
`1e-4 L` (or 16 roundings, far from the origin) into its prism; a *double hit* is a stretch two core
segments share beyond their reference segments that lies that far outside one of the two prisms.
EOF
  echo
  "$bin"
  echo "## Reading"
  echo
  cat <<'EOF'
- **Ordinary cases are at the float floor.** Regular triangles, planar trapezoids (sphere),
  parallelograms (cylinder), twisted and nearly planar slabs, zero-height prisms, inverted
  windings, non-unit and zero directions, tiny (1e-4) and huge (1e6) scales: no judged miss,
  p99 `t` errors of 1e-6 to 2e-4 L (the larger ones from grazing rays). The planar slabs of spheres and cylinders, where the
  quadratic's leading (and linear) coefficient vanishes, are no worse than twisted ones: the
  cancellation-free root form does its job. No case produces NaN or infinity.
- **Rays parallel to a ruling** (`patch/parallel-*`, `prism/*-along-directions`,
  `prism/nearly-planar`, `prism/twisted`): where these show false hits and `t` errors of about
  one prism, the cause is `rayRuling`: `|d|^2 |r|^2 - (d.r)^2` cancels to rounding noise when the
  ray is parallel to the ruling at a spurious root of the quadratic (a ray parallel to ruling `u`
  always makes `u` a root), the noise passes the `1e-12` test, and the closest points of the two
  skew lines are taken as a hit. Looking straight down the extrusion direction is the common
  case. Patch part 1.
- **Shared edges and vertices** (`watertight/*`): gaps, where shown, are prisms that lose their
  entry: at camera distance `D` the roots of a ray through a shared edge or vertex ruling are off
  by ~`2^-24 D / L`, beyond the `1e-5` slop, so both faces that meet there reject it and the
  segment collapses to its exit (a pinhole that the shader's neighbour fallback does not catch,
  since the prism is not missed entirely). Patch part 2 moves the origin next to the prism first.
- **Rays starting on a face** (`prism/start-on-slab`): the crossing at `t ~ 0` lands behind the
  origin half the time and is dropped. Patch part 3.
- **Zero-area triangles and slivers**: `rayTriangle` tests `det == 0` only (patch part 4; the
  cooker never emits zero-area triangles, it refuses or skips them), and `ppomUvGradients` loses
  all digits below a height/edge ratio of ~1e-3 (patch part 5; the cooker flags such slivers).
- **Not fixed by the patch**: a camera *inside* a prism (`prism/origin-inside`: the core returns
  `[exit, exit]`; the entry would need the inverse of `P`, and the renderer only rasterizes front
  faces anyway); *corner touches* (`watertight/cylinder`, `watertight/plane-twisted`: after a
  ray leaves a twisted prism, a touch within the slop of its own corner extends its segment
  across the neighbour, at most ~1e-2 L outside); and coordinates far from the origin
  (`*/far-*`, `watertight/sphere-far-1e4`): errors follow the `float floor` column, and at 1e4
  with 0.45-unit edges the 1e-5 slop cannot close the shell. Keep mesh-local coordinates near the
  origin, or scale the slop with `2^-24 |v| / L`.
- **Huge height scales** (`*/huge-height*`): prisms 5000 times taller than wide, seen from 4000
  units: `t` errors of ~1e-1 L at p99 (5e-3 to 8e-3 L with the patch's origin move), against a
  floor of 3e-3 L; no judged miss.
- **FMA contraction** changes individual roundings, not the picture: the same failure classes
  appear in both builds, with different counts (most visibly zero-area triangles, whose
  determinant is pure rounding); the generated summary lists the differences. The slab twist
  (diagonal bits) stays bit-identical on both sides of every edge with and without FMA.
EOF
  echo
  echo "## Recommended core patch"
  echo
  echo "The numerics suite may not edit \`shaders/\`; this patch (\`${patch_file#"$root"/}\`) is the"
  echo "fix the figures above call for. Parts: 1 \`rayRuling\` in Lagrange form with a miss-distance check;"
  echo "2 origin moved next to the prism in \`ppomPrismSegment\`; 3 \`ppomTakeHit\` keeps a crossing"
  echo "within \`tTol\` behind the origin at \`t = 0\`; 4 relative \`det\` threshold in \`rayTriangle\`;"
  echo "5 \`ppomUvGradients\` by the dual basis. It compiles for every GLSL and HLSL entry point"
  echo "(\`tests/shaders/compile_shaders.sh\`)."
  echo
  echo '```diff'
  cat "$patch_file"
  echo '```'
  echo
  echo "### Measuring a candidate core"
  echo
  cat <<'EOF'
```sh
mkdir -p /tmp/core && cp shaders/core/*.h /tmp/core/ && patch -d /tmp/core -p3 < tests/numerics/ppom_core-numerics.patch
cmake -S . -B build-candidate -DPPOM_NUMERICS_CORE_HEADER=/tmp/core/ppom_core.h
cmake --build build-candidate --target numerics_report ppom_numerics_tests ppom_numerics_tests_nofma
scripts/numerics-report.sh build-candidate/bin/numerics_report
```
EOF
  if [ -n "$candidate" ]; then
    echo
    echo "## With the recommended patch"
    echo
    echo "The same cases, run by \`$candidate\` (the core with the patch above)."
    echo
    "$candidate" | sed 's/^## /### /; s/^### Core/#### Core/; s/^### Generated/#### Generated/'
  fi
} > "$tmp"

mkdir -p "$(dirname "$out")"
mv "$tmp" "$out"
trap - EXIT
echo "wrote ${out#"$root"/}"
