#!/usr/bin/env bash
# Regenerates docs/speed-vs-error.md and docs/images/speed-vs-error.png (after scripts/build.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The many-object section (bench/many_objects.cpp, measured by hand) and the cost breakdown
# (bench/cost_breakdown.sh) come after the generated table: kept as they are.
doc="$root/docs/speed-vs-error.md"
sed -n '/^## Many objects/,$p' "$doc" >"$work/kept.md" 2>/dev/null || true
"$root/build/bin/speed_error" "$doc" "$work/data.dat"
if [ -s "$work/kept.md" ]; then { echo; cat "$work/kept.md"; } >>"$doc"; fi
mkdir -p "$root/docs/images"
# One panel per scene: coverage mismatch per silhouette pixel against cost, one curve per method.
gnuplot <<GP
set terminal pngcairo size 1800,1000 font ",11" noenhanced
set output "$root/docs/images/speed-vs-error.png"
set multiplot layout 2,3 title "error against cost (256x256, llvmpipe): lower left is better"
set logscale xy
set xlabel "frame cost, x base mesh"
set ylabel "coverage mismatch per silhouette pixel"
set key top right
do for [scene in "sphere-bricks cylinder-thin torus-noise lowpoly-sphere-tall torus-bricks-thick plane-spikes"] {
  set title scene
  plot for [method in "ppom-exact ppom-march ppom-v1 pom tessellation ppom-shadows ppom-ao4 ppom-ao8"] \
    "< grep '^".scene." ".method." ' $work/data.dat" using 3:(\$4 > 0 ? \$4 : 0.001) with linespoints title method
}
unset multiplot
GP
echo "wrote docs/speed-vs-error.md and docs/images/speed-vs-error.png"
