#!/usr/bin/env bash
# Prism POM against classic POM and the base mesh on the built-in sample, side by side in one run:
# counters (deterministic) and frame wall time (median of 5 frames) at 512x512 on this machine's GL.
# Usage: bench/render_compare.sh   (after scripts/build.sh)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/ppom-cook" -o "$work"
printf "| scene | method | options | fragment invocations | shaded | covered px | march steps | frame ms |\n|---|---|---|---|---|---|---|---|\n"
for scene in sphere cylinder; do
  for run in "ppom|" "ppom|--shadows --ao" "ppom|--shadows --ao --ao-directions 8" "ppom|--traverse 4" "ppom|--linear-march" \
             "ppom|--max-steps 16" "pom|" "base|"; do
    method=${run%%|*} opts=${run#*|}
    out=$("$bin/ppom-render" -i "$work/$scene.glb" --method "$method" $opts --frames 5 --size 512x512)
    inv=$(sed -n 's/^fragment shader invocations: \([0-9]*\).*/\1/p' <<<"$out")
    shaded=$(sed -n 's/^shaded fragments: \([0-9]*\), covered pixels: \([0-9]*\)/\1/p' <<<"$out")
    covered=$(sed -n 's/^shaded fragments: [0-9]*, covered pixels: \([0-9]*\)/\1/p' <<<"$out")
    steps=$(sed -n 's/^march steps: \([0-9]*\).*/\1/p' <<<"$out")
    ms=$(sed -n 's/^frame time: \([0-9.]*\) ms.*/\1/p' <<<"$out")
    printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n" "$scene" "$method" "${opts:--}" "$inv" "$shaded" "$covered" "$steps" "$ms"
  done
done
