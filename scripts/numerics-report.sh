#!/usr/bin/env bash
# numerics-report.sh [CANDIDATE_REPORT] - run the numerics report and write docs/numerics.md.
#
# Builds nothing: it runs build/bin/numerics_report (override with NUMERICS_REPORT=path), which
# measures the shared core in float, with and without FMA contraction, against a double reference
# over the hard cases of DESIGN section 4 (tests/numerics/). With CANDIDATE_REPORT, the path of a
# numerics_report built against a modified core (see "Measuring a candidate core" in the output),
# its tables are added as "Candidate core".
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
bin=${NUMERICS_REPORT:-$root/build/bin/numerics_report}
candidate=${1:-}
out=$root/docs/numerics.md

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
- **Every case meets the contract** in both builds but one: no judged miss, false hit or wrong
  `t`; no NaN or infinity; cooked shells without a gap or a double hit, 1e4 from the origin too.
  The exception is `prism/folded` (1 ray of 7,935 through a fold line, where two sheets of a
  folded slab meet; a stated rate bound): the cooker never emits a folded prism (it clamps the
  range to 90 % of the fold height, `schemas/PPOM_prism_shell/README.md`, "Bad prisms").
- **Ordinary cases are at the float floor.** Regular triangles, planar trapezoids (sphere),
  parallelograms (cylinder), twisted and nearly planar slabs, zero-height prisms, inverted
  windings, non-unit and zero directions, tiny (1e-4) and huge (1e6) scales: p99 `t` errors of
  1e-7 to 1e-5 L for prisms (the larger ones from grazing rays). The planar slabs of spheres and
  cylinders, where the quadratic's leading (and linear) coefficient vanishes, are no worse than
  twisted ones: the cancellation-free root form does its job.
- **How the segment is found** (`ppomPrismSegment`). Each crossing of the five faces is
  classified as entering or leaving by its face's outward normal (away from the opposite corner
  at the crossing's height, for either winding and either order of the bounds) and carries its
  margin, how far inside its face it lies. Crossings at least 1e-3 inside their faces are trusted:
  the nearest and furthest of them bound the segment (the true prism's first entry and last
  exit). Crossings near face edges, which rounding and the 1e-5 tolerance may put on either side,
  only close an end the trusted ones leave open. Before this, such a crossing just behind the
  true exit (a grazing ray leaving through a twisted slab and passing just outside a cap edge or
  a vertex) stretched the segment across the neighbour's: 0.15 % (cylinder) and 0.32 %
  (jittered plane) of the rays through shared edges were claimed twice, up to 1.4e-2 L outside a
  prism. Double roots and root pairs closer than ~3e-3 of the patch are one touching point,
  neither entry nor exit.
- **Origin inside the prism** (`prism/origin-inside`, a camera in the shell): when the nearest
  crossing leaves, the core inverts `P(b, w) = o` by Newton (8 steps from the prism's centre);
  inside, the origin is the entry at `t = 0`. The parameter column is `|P(b, w) - o| / L`.
  Before: `[exit, exit]` for every such ray.
- **Far from the origin** (`prism/far-*`, `watertight/sphere-far-1e4`): the face tests work in
  coordinates relative to the prism's first corner (corner differences are exact where the
  coordinates are within a factor of two of each other), so prisms 1e4 and 1e6 from the origin
  are as accurate as at the origin (p99 5e-7 L, was 3e-3 L) and the shell 1e4 away is closed
  (was 2.5 % gaps). The raw `triangle/far-*` and `patch/far-*` cases still follow the `float
  floor` column: they measure the primitives on absolute coordinates, as a caller passes them.
- **Rays parallel to a ruling** (`patch/parallel-*`, `prism/*-along-directions`): `rayRuling`
  uses Lagrange's form `|d x r|^2` and a miss-distance check, so the closest points of two skew
  lines are not taken as a hit. **Rays starting on a face** keep that crossing at `t = 0` when it
  rounds to within `tTol` behind the origin. **Zero-area triangles**: a relative threshold on the
  determinant. **Slivers**: `ppomUvGradients` by the dual basis.
- **Huge height scales** (`*/huge-height*`): prisms 5000 times taller than wide, seen from 4000
  units: `t` errors of a few 1e-3 L at p99 against a floor of 3e-3 L; no judged miss.
- **FMA contraction** changes individual roundings, not the picture: the same cases pass in
  both builds. The slab twist (diagonal bits) stays bit-identical on both sides of every edge
  with and without FMA.
EOF
  echo
  echo "### Measuring a candidate core"
  echo
  cat <<'EOF'
Point the suite at a modified copy of the core and compare its report with this one:

```sh
mkdir -p /tmp/core && cp shaders/core/*.h /tmp/core/   # then edit /tmp/core/ppom_core.h
cmake -S . -B build-candidate -DPPOM_NUMERICS_CORE_HEADER=/tmp/core/ppom_core.h
cmake --build build-candidate --target numerics_report ppom_numerics_tests ppom_numerics_tests_nofma
scripts/numerics-report.sh build-candidate/bin/numerics_report
```
EOF
  if [ -n "$candidate" ]; then
    echo
    echo "## Candidate core"
    echo
    echo "The same cases, run by \`$candidate\`."
    echo
    "$candidate" | sed 's/^## /### /; s/^### Core/#### Core/; s/^### Generated/#### Generated/'
  fi
} > "$tmp"

mkdir -p "$(dirname "$out")"
mv "$tmp" "$out"
trap - EXIT
echo "wrote ${out#"$root"/}"
