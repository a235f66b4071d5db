#!/usr/bin/env bash
# figures.sh BIN_DIR - the frame-time and bytes figures of docs/web.md, one run: each cooked sample
# drawn in headless Chromium (SwiftShader) at ppom-render's default orbit view, 256x256, median of
# 5 frames (each to a finished read), by the plugin (ppom, pom, base) and by three's
# MeshStandardMaterial on the base mesh (the file loaded without the plugin) and on the tessellated
# surface (ppom-bake at 1 and 2 texels per edge). Prints a markdown table.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)
bin=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/ppom-cook" -o "$work" >/dev/null
node "$src/scripts/flatten-gles.mjs" --module "$src/web/ppom-three/gen/ppom-gles.js"
jobs="["
for n in sphere cylinder textured; do
  for t in 1 2; do "$bin/ppom-bake" -i "$work/$n.glb" -o "$work/$n.baked$t.glb" --texels-per-edge $t >/dev/null; done
  for m in ppom pom base three; do jobs="$jobs{\"name\":\"$n $m\",\"file\":\"$n.glb\",\"method\":\"$m\",\"width\":256,\"height\":256,\"frames\":5},"; done
  for t in 1 2; do jobs="$jobs{\"name\":\"$n baked$t\",\"file\":\"$n.baked$t.glb\",\"method\":\"three\",\"width\":256,\"height\":256,\"frames\":5},"; done
done
echo "${jobs%,}]" >"$work/jobs.json"
(cd "$src" && node "$here/browser.mjs" --root "$src" --data "$work" --jobs "$work/jobs.json" --out "$work/out" --timeout 500 >&2)
node -e "
const fs = require('fs'), r = require('$work/out/results.json');
const size = (f) => fs.statSync('$work/' + f).size.toLocaleString('en-US');
const ms = (name) => r.find((x) => x.name === name).frameMs.toFixed(1);
console.log('| file | plugin ppom | plugin pom | plugin base | three, base mesh | three, baked 1 texel/edge | three, baked 2 texels/edge |');
console.log('| --- | --- | --- | --- | --- | --- | --- |');
for (const n of ['sphere', 'cylinder', 'textured']) {
  console.log('| ' + n + ' frame ms | ' + ['ppom', 'pom', 'base', 'three', 'baked1', 'baked2'].map((m) => ms(n + ' ' + m)).join(' | ') + ' |');
  console.log('| ' + n + ' bytes loaded | ' + size(n + '.glb') + ' (all three methods) | | | ' + size(n + '.source.glb') + ' uncooked (' + size(n + '.glb') + ' cooked) | ' + size(n + '.baked1.glb') + ' | ' + size(n + '.baked2.glb') + ' |');
}"
