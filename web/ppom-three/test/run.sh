#!/usr/bin/env bash
# run.sh BIN_DIR - the ppom-three tests (CTest label "web"): the GLSL ES spelling through glslang's
# ES front end; the cooked sphere, cylinder and textured wall rendered through the plugin in
# headless Debian Chromium (WebGL 2 on SwiftShader) at ppom-render's orbit camera, against
# ppom-render on GL (coverage, colour PSNR with tone mapping off), against ppom-reference
# (coverage, within GL's own mismatch plus a margin), three's own base mesh against ppom-render's;
# 8-bit levels drawn as their 16-bit widening; a --meshopt cook (EXT_meshopt_compression) drawn as the
# plain cook, and failing to load without a decoder; damaged files (truncated, corrupt extension data, a
# newer format version): the base mesh, one warning, no
# exception; the tarball of scripts/pack-web.sh installed into a scratch project next to three.
# Exits 77 (a CTest skip) without chromium, node, glslangValidator or the npm packages.
# PPOM_WEB_OUT=DIR keeps the images.
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)
bin=$(cd "${1:?usage: run.sh BIN_DIR}" && pwd)
chromium=${CHROMIUM:-/usr/bin/chromium}
# Bounds, from measurements (web/ppom-three/README.md "Tests"): mismatched pixels per silhouette pixel.
PPOM_BOUND=0.05       # plugin (ppom) vs ppom-render on GL
BASE_BOUND=0.05       # three's base mesh vs ppom-render --method base
REFERENCE_MARGIN=0.05 # plugin vs ppom-reference, above ppom-render's own mismatch to it
PSNR_MIN=30           # dB, plugin vs ppom-render, colour, both covered
SIZE=256

[ -x "$chromium" ] || { echo "SKIP: no chromium at $chromium"; exit 77; }
command -v node >/dev/null || { echo "SKIP: node not installed"; exit 77; }
command -v glslangValidator >/dev/null || { echo "SKIP: glslangValidator not installed"; exit 77; }
for pkg in playwright-core fast-png three; do
  (cd "$src" && node -e "require.resolve('$pkg')" 2>/dev/null) || { echo "SKIP: npm package $pkg missing (npm install in $src)"; exit 77; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=${PPOM_WEB_OUT:-$work/out}
mkdir -p "$out" "$work/data"
passed=0 failed=0
ok() { echo "PASS $*"; passed=$((passed + 1)); }
ko() { echo "FAIL $*"; failed=$((failed + 1)); }
counted() { if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi; }
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit $?; }

# 1. The ES spelling: every variant and stage through glslang's ES 3.00 front end, into the package.
if node "$src/scripts/flatten-gles.mjs" --check --module "$src/web/ppom-three/gen/ppom-gles.js"; then ok "glslang ES 3.00"; else ko "glslang ES 3.00"; finish; fi

# 2. The desktop images: ppom-render on GL (ppom, base) and ppom-reference, default orbit camera.
"$bin/ppom-cook" -o "$work/data" || { ko "ppom-cook"; finish; }
names="sphere cylinder textured"
for n in $names; do
  "$bin/ppom-render" -i "$work/data/$n.glb" -o "$out/$n-gl.png" --size ${SIZE}x$SIZE >/dev/null &&
  "$bin/ppom-render" -i "$work/data/$n.glb" -o "$out/$n-gl-base.png" --method base --size ${SIZE}x$SIZE >/dev/null &&
  "$bin/ppom-reference" -i "$work/data/$n.glb" -o "$out/$n-reference.png" --size ${SIZE}x$SIZE >/dev/null || { ko "desktop renders of $n"; finish; }
done
node "$here/damage.mjs" "$work/data/sphere.glb" "$work/data" >/dev/null || { ko "damaged files"; finish; }
# 8-bit levels (format version 2): the sphere's bricks as an 8-bit PNG, and the same values widened
# to 16 bits (v * 257), cooked into R8_UNORM and R16_UNORM files that must draw the same pixels.
oiiotool "$work/data/bricks.png" -d uint8 -o "$work/bricks8.png" && oiiotool "$work/bricks8.png" -d uint16 -o "$work/bricks8w.png" &&
  for v in 8 8w; do
    "$bin/ppom-cook" -i "$work/data/sphere.source.glb" --height "$work/bricks$v.png" --height-scale 0.08 --height-offset -0.04 \
      -o "$work/data/sphere-r$v.glb" >/dev/null || exit 1
  done || { ko "8-bit cooks"; finish; }
# --meshopt (EXT_meshopt_compression, required): the sphere cooked from its source as sphere.glb is,
# and the same with --meshopt; the decoded file must draw the plain one's pixels.
for m in plain meshopt; do
  "$bin/ppom-cook" -i "$work/data/sphere.source.glb" --height "$work/data/bricks.png" --height-scale 0.08 --height-offset -0.04 \
    $([ $m = meshopt ] && echo --meshopt) -o "$work/data/sphere-$m.glb" >/dev/null || exit 1
done || { ko "--meshopt cooks"; finish; }
damaged="truncated-0 truncated-1 truncated-2 asymmetric-neighbors prism-triangle-range level-size version-3"

# 3. The browser: the plugin and three's base mesh for each file, then the damaged files.
{
  echo "["
  for n in $names; do
    echo "{\"name\":\"$n ppom\",\"file\":\"$n.glb\",\"method\":\"ppom\",\"width\":$SIZE,\"height\":$SIZE,\"png\":\"$n-web.png\"},"
    echo "{\"name\":\"$n three\",\"file\":\"$n.glb\",\"method\":\"three\",\"width\":$SIZE,\"height\":$SIZE,\"png\":\"$n-three.png\"},"
  done
  for v in 8 8w; do echo "{\"name\":\"sphere r$v\",\"file\":\"sphere-r$v.glb\",\"method\":\"ppom\",\"width\":128,\"height\":128,\"png\":\"sphere-r$v.png\"},"; done
  for m in plain meshopt; do echo "{\"name\":\"sphere $m\",\"file\":\"sphere-$m.glb\",\"method\":\"ppom\",\"width\":$SIZE,\"height\":$SIZE,\"png\":\"sphere-$m.png\"},"; done
  echo "{\"name\":\"sphere meshopt three 64\",\"file\":\"sphere-meshopt.glb\",\"method\":\"three\",\"width\":64,\"height\":64,\"png\":\"sphere-meshopt-three-64.png\"},"
  echo "{\"name\":\"sphere meshopt, no decoder\",\"file\":\"sphere-meshopt.glb\",\"method\":\"ppom\",\"meshoptDecoder\":false,\"width\":64,\"height\":64,\"png\":\"sphere-meshopt-no-decoder.png\"},"
  for d in $damaged; do echo "{\"name\":\"$d\",\"file\":\"$d.glb\",\"method\":\"ppom\",\"width\":64,\"height\":64,\"png\":\"$d.png\"},"; done
  # The relief LOD (default on) at orbit distances 12.3 and 40: about 0.22 and 0.07 px of relief.
  for d in 12.3 40; do
    echo "{\"name\":\"sphere lod $d\",\"file\":\"sphere.glb\",\"method\":\"ppom\",\"distance\":$d,\"width\":$SIZE,\"height\":$SIZE,\"png\":\"sphere-lod-$d.png\"},"
    for m in pom base; do
      echo "{\"name\":\"sphere $m $d\",\"file\":\"sphere.glb\",\"method\":\"$m\",\"reliefLod\":false,\"distance\":$d,\"width\":$SIZE,\"height\":$SIZE,\"png\":\"sphere-$m-$d.png\"},"
    done
  done
  # In the prism threshold's fade band: about 0.375 px of relief at orbit distance 7.25 (the band
  # is 0.25 to 0.5 px), so prism POM in about half of the 4x4-pixel blocks and classic POM in the others.
  echo "{\"name\":\"sphere lod fade\",\"file\":\"sphere.glb\",\"method\":\"ppom\",\"distance\":7.25,\"width\":$SIZE,\"height\":$SIZE,\"png\":\"sphere-lod-fade.png\"},"
  for m in ppom pom; do
    echo "{\"name\":\"sphere $m fade\",\"file\":\"sphere.glb\",\"method\":\"$m\",\"reliefLod\":false,\"distance\":7.25,\"width\":$SIZE,\"height\":$SIZE,\"png\":\"sphere-$m-fade.png\"},"
  done
  echo "{\"name\":\"sphere three 64\",\"file\":\"sphere.glb\",\"method\":\"three\",\"width\":64,\"height\":64,\"png\":\"sphere-three-64.png\"}]"
} >"$work/jobs.json"
(cd "$src" && node "$here/browser.mjs" --root "$src" --data "$work/data" --jobs "$work/jobs.json" --out "$out" --timeout 200) ||
  { ko "browser run"; finish; }

compare() { (cd "$src" && node "$src/tests/external/compare.mjs" "$@"); }
for n in $names; do
  counted compare coverage "$n: plugin vs ppom-render (GL)" "$out/$n-web.png" "$out/$n-gl.png" $PPOM_BOUND
  counted compare coverage "$n: three's base mesh vs ppom-render --method base" "$out/$n-three.png" "$out/$n-gl-base.png" $BASE_BOUND
  gl=$(compare coverage "gl" "$out/$n-gl.png" "$out/$n-reference.png" 1000 | sed -n "s/.*XOR\/silhouette \([0-9.]*\).*/\1/p")
  counted compare coverage "$n: plugin vs ppom-reference (GL's own: $gl + $REFERENCE_MARGIN)" "$out/$n-web.png" "$out/$n-reference.png" \
    "$(node -e "console.log($gl + $REFERENCE_MARGIN)")"
  (cd "$src" && counted node "$here/compare.mjs" psnr "$n: colour, plugin vs ppom-render (GL)" "$out/$n-web.png" "$out/$n-gl.png" $PSNR_MIN)
done

counted compare identical "8-bit levels (R8_UNORM, version 2) draw as their 16-bit widening" "$out/sphere-r8.png" "$out/sphere-r8w.png" 0
grep -q '"R8_UNORM"' "$work/data/sphere-r8.glb" && ok "the 8-bit cook stores R8_UNORM" || ko "the 8-bit cook stores R8_UNORM"

# EXT_meshopt_compression: the shell's five streams and its level 0 are compressed views (so the
# plugin reads them decoded through the parser), the plugin draws them without a warning and with the
# plain cook's passes, pixel-identical to the plain cook; three's base mesh likewise; a loader
# without setMeshoptDecoder fails the load with three's error naming it, and draws nothing.
node -e "
  const fs = require('fs'), glb = fs.readFileSync('$work/data/sphere-meshopt.glb'), j = JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)));
  const ext = 'EXT_meshopt_compression', shell = j.meshes[0].primitives[0].extensions.PPOM_prism_shell;
  const views = Object.entries(shell).map(([k, a]) => [k, j.accessors[a].bufferView]).concat([['level 0', j.extensions.PPOM_prism_shell.heightMaps[0].levels[0].bufferView]]);
  const plain = views.filter(([, v]) => !j.bufferViews[v].extensions?.[ext]).map(([k]) => k);
  const bad = !j.extensionsRequired?.includes(ext) || plain.length;
  console.log((bad ? 'FAIL' : 'PASS') + ' the --meshopt cook requires ' + ext + ' and compresses the shell (' + views.map(([k]) => k).join(', ') + ')' + (plain.length ? ': not ' + plain : ''));
  process.exit(bad ? 1 : 0);" && passed=$((passed + 1)) || failed=$((failed + 1))
if node -e "
  const rs = require('$out/results.json'), r = rs.find((x) => x.name === 'sphere meshopt'), p = rs.find((x) => x.name === 'sphere plain');
  const bad = r.loadError || r.pageErrors.length || r.errors.length || r.warnings.length || !(r.passes > 0) || r.passes !== p.passes;
  console.log((bad ? 'FAIL' : 'PASS') + ' --meshopt: loads with the decoder, ' + r.passes + ' passes (plain: ' + p.passes + ')' + (r.loadError ? ', load error ' + r.loadError : '') + (r.warnings.length ? ', ' + r.warnings.join(' | ') : ''));
  process.exit(bad ? 1 : 0);"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
counted compare identical "--meshopt: the plugin draws the plain cook's pixels" "$out/sphere-meshopt.png" "$out/sphere-plain.png" 0
counted compare identical "--meshopt: three's base mesh as three draws the plain cook" "$out/sphere-meshopt-three-64.png" "$out/sphere-three-64.png" 0
if node -e "
  const r = require('$out/results.json').find((x) => x.name === 'sphere meshopt, no decoder');
  const bad = !/setMeshoptDecoder/.test(r.loadError ?? '') || r.pageErrors.length || r.warnings.some((w) => w.startsWith('PPOM_prism_shell'));
  console.log((bad ? 'FAIL' : 'PASS') + ' --meshopt without a decoder: ' + (r.loadError ? 'load error ' + r.loadError : 'loaded, ' + r.passes + ' passes'));
  process.exit(bad ? 1 : 0);" && [ ! -e "$out/sphere-meshopt-no-decoder.png" ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi

# The relief LOD: the sphere's relief spans about 0.22 px at orbit distance 12.3 (classic POM's
# range, 0.2 to 0.25 px between the two fade bands) and 0.07 px at 40 (the base mesh's); each frame
# is the forced method's, pixel for pixel, and the mesh reports the method it took. At distance 1,
# prism POM (the sphere jobs above).
for d in 12.3 40; do
  want=$([ $d = 40 ] && echo base || echo pom)
  if node -e "
    const r = require('$out/results.json').find((x) => x.name === 'sphere lod $d');
    const bad = r.loadError || r.pageErrors.length || r.errors.length || r.warnings.length || String(r.lodMethods) !== '$want';
    console.log((bad ? 'FAIL' : 'PASS') + ' relief LOD at distance $d: ' + r.lodMethods + ' (expected $want)');
    process.exit(bad ? 1 : 0);"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
  counted compare identical "relief LOD at distance $d: the $want image" "$out/sphere-lod-$d.png" "$out/sphere-$want-$d.png" 0
done
if node -e "
  const r = require('$out/results.json').find((x) => x.name === 'sphere ppom');
  console.log((String(r.lodMethods) === 'ppom' ? 'PASS' : 'FAIL') + ' relief LOD at distance 1: ' + r.lodMethods);
  process.exit(String(r.lodMethods) === 'ppom' ? 0 : 1);"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi

# The fade band: at 0.375 px of relief the sphere is drawn by prism POM and classic POM, each in
# its share of the 4x4-pixel blocks. Every pixel of the frame is the forced prism POM frame's or the
# forced classic POM frame's (both RGBA), whole blocks of each; of the pixels where those two
# differ, prism POM's share is the upper share (within 0.2: the blocks are interleaved noise, and
# a block covers either's pixels unevenly).
if (cd "$src" && node -e "
  const fs = require('fs'), png = require('fast-png');
  const rs = require('$out/results.json'), r = rs.find((x) => x.name === 'sphere lod fade');
  const read = (n) => png.decode(fs.readFileSync('$out/' + n));
  const f = read('sphere-lod-fade.png'), a = read('sphere-ppom-fade.png'), b = read('sphere-pom-fade.png');
  const lod = r.lods?.[0] ?? {};
  let fromA = 0, differ = 0, neither = 0, mixedBlocks = 0;
  const same = (x, i) => [0, 1, 2, 3].every((c) => f.data[i * 4 + c] === x.data[i * 4 + c]);
  const blockOf = new Map();
  for (let i = 0; i < f.width * f.height; ++i) {
    const inA = same(a, i), inB = same(b, i);
    if (!inA && !inB) ++neither;
    if (inA === inB) continue;
    ++differ;
    fromA += inA ? 1 : 0;
    const y = f.height - 1 - Math.floor(i / f.width), key = (Math.floor(y / 4) << 16) | Math.floor((i % f.width) / 4);
    const was = blockOf.get(key);
    if (was !== undefined && was !== inA) ++mixedBlocks;
    blockOf.set(key, inA);
  }
  const share = differ ? fromA / differ : 0;
  const bad = r.loadError || r.pageErrors.length || r.errors.length || r.warnings.length || lod.upper !== 'ppom' || lod.lower !== 'pom' ||
    !(lod.upperShare > 0.3 && lod.upperShare < 0.7) || neither || mixedBlocks || differ < 200 || Math.abs(share - lod.upperShare) > 0.2;
  console.log((bad ? 'FAIL' : 'PASS') + ' relief LOD fade band: ' + lod.upper + ' over ' + lod.lower + ' in a share ' + (lod.upperShare ?? 0).toFixed(3) +
    ' of the blocks; of ' + differ + ' px where the two differ, ' + share.toFixed(3) + ' prism POM\'s; ' + neither + ' px neither\'s, ' + mixedBlocks + ' blocks of both');
  process.exit(bad ? 1 : 0);"); then passed=$((passed + 1)); else failed=$((failed + 1)); fi

# 4. Damaged files: no load error, no page exception, exactly one warning naming PPOM_prism_shell,
# no ppom pass, and the base mesh exactly as three draws the file without the plugin.
for d in $damaged; do
  if node -e "
    const r = require('$out/results.json').find((x) => x.name === '$d');
    const bad = r.loadError || r.pageErrors.length || r.errors.length || r.warnings.length !== 1 || !r.warnings[0].startsWith('PPOM_prism_shell') || r.passes !== 0;
    console.log((bad ? 'FAIL' : 'PASS') + ' $d: ' + (r.loadError ? 'load error ' + r.loadError : r.warnings.join(' | ')));
    process.exit(bad ? 1 : 0);"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
  counted compare identical "$d: the base mesh as three draws it" "$out/$d.png" "$out/sphere-three-64.png" 0
done

# 5. The tarball (scripts/pack-web.sh) in a scratch project next to three, as a user installs it.
if "$src/scripts/pack-web.sh" "$work/pack" >/dev/null && mkdir -p "$work/scratch" &&
   (cd "$work/scratch" && echo '{"name":"scratch","private":true,"type":"module"}' >package.json &&
    npm install --no-audit --no-fund --prefer-offline --silent "$work/pack"/ppom-three-*.tgz three@0.187.0 >/dev/null); then
  mkdir -p "$work/scratch/page"
  sed 's#"/web/ppom-three/src/index.js"#"/node_modules/ppom-three/src/index.js"#' "$here/page.html" >"$work/scratch/page/page.html"
  cp "$here/page.js" "$work/scratch/page/"
  echo "[{\"name\":\"tarball sphere\",\"file\":\"sphere.glb\",\"method\":\"ppom\",\"width\":$SIZE,\"height\":$SIZE,\"png\":\"sphere-tarball.png\"},
    {\"name\":\"tarball sphere meshopt\",\"file\":\"sphere-meshopt.glb\",\"method\":\"ppom\",\"width\":$SIZE,\"height\":$SIZE,\"png\":\"sphere-meshopt-tarball.png\"}]" >"$work/jobs2.json"
  if (cd "$src" && node "$here/browser.mjs" --root "$work/scratch" --page /page/page.html --data "$work/data" --jobs "$work/jobs2.json" --out "$work/tar" --timeout 120) &&
     [ -f "$work/scratch/node_modules/ppom-three/gen/ppom-gles.js" ]; then
    counted compare identical "tarball: the installed package draws as the repository's" "$work/tar/sphere-tarball.png" "$out/sphere-web.png" 0
    counted compare identical "tarball: the installed package draws the --meshopt cook as the plain one (three's MeshoptDecoder)" "$work/tar/sphere-meshopt-tarball.png" "$out/sphere-plain.png" 0
  else ko "tarball: render from the installed package"; fi
else ko "tarball: pack and install"; fi
finish
