#!/usr/bin/env bash
# Bytes per object and load time: today's cook (R16 levels), the R8 cook of an 8-bit source, the
# --meshopt cook, and python zlib level 9 of today's and of the --meshopt file as the yardstick.
# Objects: the built-in samples (16-bit height maps), the same samples with their height maps
# quantized to 8 bits, and a 1,000,000-triangle sphere with an 8-bit 4096^2 bricks map
# (make_bench_inputs, as bench/cook_bench.sh). "Today" for an 8-bit source is the cook of a 16-bit
# PNG copy holding v * 257 (stored R16, renders identically). Load time: bench/load_time.cpp on
# every file in one interleaved run, as ratios to today's load.
# Usage: bench/bytes.sh BIN_DIR [OUT.md [WORK_FOLDER]]   (OUT.md '-' or absent: stdout)
# Needs oiiotool (8-bit copies) and python3; about a minute of CPU and 300 MB in WORK_FOLDER. Run it
# under the build lock on a shared machine (flock /tmp/ppom-build.lock bench/bytes.sh build/bin OUT.md).
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: bench/bytes.sh BIN_DIR [OUT.md [WORK_FOLDER]]" >&2; exit 1; }
bin=$(cd "$1" && pwd)
out=${2:--}
work=${3:-${TMPDIR:-/tmp}/ppom-bytes}
runs=${PPOM_LOAD_RUNS:-9}
mkdir -p "$work"
rows=$work/rows.tsv  # object, source bits, variant, file
: > "$rows"
cook() { "$bin/ppom-cook" "$@" >/dev/null; }

# 1. The built-in samples as they are (16-bit sources: R16 today and after; no R8 cook).
rm -rf "$work/samples" "$work/samples-meshopt"
cook -o "$work/samples"
cook -o "$work/samples-meshopt" --meshopt
for name in sphere cylinder textured; do
  printf '%s\t16\ttoday\t%s\n' "$name" "$work/samples/$name.glb" >> "$rows"
  printf '%s\t16\tmeshopt\t%s\n' "$name" "$work/samples-meshopt/$name.glb" >> "$rows"
done

# An 8-bit source and its 16-bit v * 257 copy; the copy must convert back to the same 8 bits.
eight_bit() {  # SRC.png STEM -> STEM-8.png, STEM-16.png
  oiiotool "$1" -d uint8 -o "$2-8.png"
  oiiotool "$2-8.png" -d uint16 -o "$2-16.png"
  oiiotool "$2-16.png" -d uint8 -o "$2-back.png"
  oiiotool --diff "$2-8.png" "$2-back.png" >/dev/null || { echo "Error: $2-16.png is not v * 257 of $2-8.png" >&2; exit 1; }
}
cook_three() {  # OBJECT STEM INPUT.glb HEIGHT_FLAGS...: today (16-bit copy), R8, --meshopt (of the 8-bit source)
  local object=$1 stem=$2 input=$3; shift 3
  cook -i "$input" -o "$stem.today.glb" --height "$stem-16.png" "$@"
  cook -i "$input" -o "$stem.r8.glb" --height "$stem-8.png" "$@"
  cook -i "$input" -o "$stem.meshopt.glb" --height "$stem-8.png" --meshopt "$@"
  for variant in today r8 meshopt; do printf '%s\t8\t%s\t%s\n' "$object" "$variant" "$stem.$variant.glb" >> "$rows"; done
}

# 2. The samples with 8-bit height maps (the samples' own height scale and offset).
mkdir -p "$work/eight"
s=$work/samples
eight_bit "$s/bricks.png" "$work/eight/bricks"
eight_bit "$s/thin.png" "$work/eight/thin"
eight_bit "$s/textured_height.png" "$work/eight/textured"
cook_three sphere "$work/eight/bricks" "$s/sphere.source.glb" --height-scale 0.08 --height-offset=-0.04
cook_three cylinder "$work/eight/thin" "$s/cylinder.source.glb" --height-scale 0.05
cook_three textured "$work/eight/textured" "$s/textured.source.glb" --height-scale 0.06

# 3. 1,000,000 triangles, 4096^2 8-bit map (make_bench_inputs also writes an 8192^2 map, unused).
big=$work/big
[ -f "$big/sphere-1m.glb" ] && [ -f "$big/bricks-4096.png" ] || "$bin/make_bench_inputs" "$big" >/dev/null
eight_bit "$big/bricks-4096.png" "$big/bricks"
cook_three sphere-1m "$big/bricks" "$big/sphere-1m.glb" --height-scale 0.01

# Load times: every file in one interleaved run.
cut -f4 "$rows" | xargs "$bin/load_time" -n "$runs" > "$work/load.tsv"

python3 - "$rows" "$work/load.tsv" "$out" "$runs" <<'EOF'
import os, platform, sys, zlib
rows_path, load_path, out, runs = sys.argv[1:]
rows = [line.rstrip('\n').split('\t') for line in open(rows_path)]
load = {}
for line in open(load_path).read().splitlines()[1:]:
    f, med, mn, _ = line.split('\t')
    load[f] = (float(med), float(mn))
objects = {}  # (object, bits) -> {variant: file}, in row order
for obj, bits, variant, f in rows:
    objects.setdefault((obj, bits), {})[variant] = f
size = lambda f: os.path.getsize(f)
zsize = lambda f: len(zlib.compress(open(f, 'rb').read(), 9))
def cell(n, base):
    return f'{n:,} ({n / base:.2f})'
lines = []
w = lines.append
w('| object | height source | today (R16) | R8 | --meshopt | zlib 9 of today | zlib 9 of --meshopt |')
w('|---|---|---|---|---|---|---|')
for (obj, bits), v in objects.items():
    t = size(v['today'])
    r8 = cell(size(v['r8']), t) if 'r8' in v else '(16-bit source: R16)'
    w(f'| {obj} | {bits}-bit | {t:,} (1.00) | {r8} | {cell(size(v["meshopt"]), t)} | '
      f'{cell(zsize(v["today"]), t)} | {cell(zsize(v["meshopt"]), t)} |')
w('')
w(f'Load time (ppom::loadCookedScene, median and min of {runs} interleaved loads in one run, ms; in brackets the median over today\'s median):')
w('')
w('| object | height source | today | R8 | --meshopt |')
w('|---|---|---|---|---|')
for (obj, bits), v in objects.items():
    tm = load[v['today']][0]
    def lc(variant):
        if variant not in v: return '-'
        med, mn = load[v[variant]]
        return f'{med:.2f} / {mn:.2f} ({med / tm:.2f})'
    w(f'| {obj} | {bits}-bit | {lc("today")} | {lc("r8")} | {lc("meshopt")} |')
text = '\n'.join(lines) + '\n'
if out == '-': sys.stdout.write(text)
else: open(out, 'w').write(text)
EOF
