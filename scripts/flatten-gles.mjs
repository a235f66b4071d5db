#!/usr/bin/env node
// flatten-gles.mjs - the shader pack as GLSL ES 3.00 (WebGL 2): the GLSL entry points
// (shaders/glsl/<program>.<stage>) with their includes inlined, compiled under PPOM_GLSL_ES (the
// ES spelling in shaders/core/ppom_lang.h), one source per variant of shaders/ppom_variants.txt
// and stage. No shader is copied by hand: the only rewrites are of entry-point lines ES 3.00 does
// not have, each counted (a rewrite that no longer matches fails the script):
//   #version 450 + GL_GOOGLE_include_directive  -> #version 300 es, PPOM_GLSL_ES, the switches, precision
//   layout(location = N) on varyings             -> dropped (ES 3.00 matches varyings by name)
//   layout(depth_greater) out float gl_FragDepth -> dropped (an optimisation hint; gl_FragDepth stays)
//   #include <...> (C++ branch only)             -> commented out (never active in GLSL)
// and one rewrite of the pack's own code, for WebGL rather than ES 3.00: WebGL (ANGLE's validator)
// refuses ?: on structures, which glslang's ES front end accepts. A statement
// `[if (c)] x = cond ? a : b;` with plain names or members as both branches becomes
// `[if (c)] { if (cond) x = a; else x = b; }` (the same for side-effect-free operands). Four lines
// of ppom_core.h take it; written as if/else there, the rewrite finds none.
//
// Usage: node scripts/flatten-gles.mjs [--module OUT.js] [--out-dir DIR] [--check]
//   --module   a JS module with the flattened bodies and a function that assembles a variant
//              (what the ppom-three package ships; written at pack time)
//   --out-dir  one standalone ES source per variant and stage, <program>.<stage>[.<switches>].glsl
//   --check    every variant and stage through glslang's ES front end (glslangValidator)
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const shaders = join(root, 'shaders');

/** Hidden-fragment culling's variants and its resolve program need storage buffers and atomics,
 * which ES 3.00 lacks: not flattened. */
const needsStorageBuffers = ({ program, features }) => program === 'resolve' || features.some((f) => f.startsWith('PPOM_USE_CULL_'));

/** Variants as ppom_variants.txt lists them, less those ES cannot build: { program, features: [...] }. */
export function readVariants() {
  return readFileSync(join(shaders, 'ppom_variants.txt'), 'utf8')
    .split('\n')
    .map((line) => line.trim())
    .filter((line) => line && !line.startsWith('#'))
    .map((line) => {
      const [program, feature] = line.split(/\s+/);
      return { program, features: feature === '-' ? [] : feature.split('+') };
    })
    .filter((variant) => !needsStorageBuffers(variant));
}

/** `file` with its quoted includes inlined, each file once (they all carry include guards). */
function inline(file, seen) {
  if (seen.has(file)) return '';
  seen.add(file);
  const out = [`// ---- ${relative(root, file)}`];
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    const quoted = line.match(/^\s*#include\s+"([^"]+)"/);
    if (quoted) out.push(inline(resolve(dirname(file), quoted[1]), seen));
    else if (/^\s*#include\s+</.test(line)) out.push(`// (C++ only) ${line.trim()}`);
    else out.push(line);
  }
  return out.join('\n');
}

// Entry-point rewrites: [pattern, replacement, expected count per stage].
const REWRITES = {
  vert: [
    [/^#version 450\n/m, '', 1],
    [/^#extension GL_GOOGLE_include_directive : require\n/m, '', 1],
    [/^layout\(location = \d+\) ((?:flat )?out )/gm, '$1', null],
  ],
  frag: [
    [/^#version 450\n/m, '', 1],
    [/^#extension GL_GOOGLE_include_directive : require\n/m, '', 1],
    [/^layout\(location = \d+\) ((?:flat )?in )/gm, '$1', null],
    [/^layout\(depth_greater\) out float gl_FragDepth;\n/m, '// (layout(depth_greater) dropped: not in ES 3.00)\n', null],
  ],
};

function rewriteEntry(text, stage, file) {
  for (const [pattern, replacement, expected] of REWRITES[stage]) {
    const count = (text.match(new RegExp(pattern.source, pattern.flags.includes('g') ? pattern.flags : pattern.flags + 'g')) || []).length;
    if (expected !== null && count !== expected) throw new Error(`${file}: expected ${expected} match(es) of ${pattern}, found ${count}`);
    text = text.replace(pattern, replacement);
  }
  return text;
}

const STRUCT_TERNARY = /^(\s*)((?:if \([^;]*\) )?)(\w+) = ([^;?]+) \? ([A-Za-z_][\w.]*) : ([A-Za-z_][\w.]*);$/gm;
export let ternariesRewritten = 0;
function rewriteTernaries(text) {
  return text.replace(STRUCT_TERNARY, (_, indent, guard, x, cond, a, b) => {
    ternariesRewritten += 1;
    return `${indent}${guard}{ if (${cond}) ${x} = ${a}; else ${x} = ${b}; }`;
  });
}

/** The flattened bodies (no #version, no switches): each entry point, and the fragment layer alone. */
export function flattenBodies() {
  const bodies = {};
  for (const program of ['prism', 'base'])
    for (const stage of ['vert', 'frag']) {
      const file = join(shaders, 'glsl', `${program}.${stage}`);
      bodies[`${program}.${stage}`] = rewriteTernaries(rewriteEntry(inline(file, new Set()), stage, file));
    }
  // For consumers that write their own fragment main (ppom-three: the scene's lights, tone mapping):
  // the material layer (everything up to ppomShade), then what ppom_fragment.h adds on top, so a
  // consumer can define its own shading between the two.
  const seen = new Set();
  bodies['material-layer'] = rewriteTernaries(inline(join(shaders, 'frame', 'ppom_material.h'), seen));
  bodies['fragment-layer'] = rewriteTernaries(inline(join(shaders, 'frame', 'ppom_fragment.h'), seen));
  return bodies;
}

// The head of a standalone source; a consumer like three.js writes its own version and precision.
export const PRECISION = ['float', 'int', 'sampler2D', 'usampler2D'].map((t) => `precision highp ${t};`).join('\n');

export function header(features) {
  return ['#version 300 es', '#define PPOM_GLSL_ES 1', ...features.map((f) => `#define ${f} 1`), PRECISION, ''].join('\n');
}

const variantName = (program, stage, features) => [program, stage, ...(features.length ? [features.join('+')] : [])].join('.');

function writeModule(out, bodies, variants) {
  const text = `// Generated by scripts/flatten-gles.mjs from shaders/ (the ppom shader pack) - do not edit.
// The GLSL ES 3.00 spelling of the pack (shaders/core/ppom_lang.h, PPOM_GLSL_ES): flattened bodies
// without #version and switches, the variants, and esSource() for a standalone source.
export const BODIES = ${JSON.stringify(bodies, null, 0)};
export const VARIANTS = ${JSON.stringify(variants)};
export const PRECISION = ${JSON.stringify(PRECISION)};
/** A standalone ES 3.00 source: program 'prism' | 'base', stage 'vert' | 'frag', switches. */
export function esSource(program, stage, features = []) {
  return ['#version 300 es', '#define PPOM_GLSL_ES 1', ...features.map((f) => '#define ' + f + ' 1'), PRECISION, ''].join('\\n') +
    BODIES[program + '.' + stage];
}
`;
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, text);
}

/** Every variant and stage through glslang's ES 3.00 front end; throws naming the failures. */
function check(bodies, variants) {
  const dir = mkdtempSync(join(tmpdir(), 'ppom-gles-'));
  const failed = [];
  try {
    // Each variant as it is and with PPOM_GLES_FILTERED_HEIGHTS (what ppom-three compiles).
    for (const { program, features: base } of variants.flatMap((v) => [v, { ...v, features: [...v.features, 'PPOM_GLES_FILTERED_HEIGHTS'] }]))
      for (const stage of ['vert', 'frag']) {
        const features = base;
        const file = join(dir, `${variantName(program, stage, features)}.${stage}`);
        writeFileSync(file, header(features) + bodies[`${program}.${stage}`]);
        try {
          execFileSync('glslangValidator', ['-S', stage, file], { stdio: 'pipe' });
        } catch (e) {
          failed.push(`${variantName(program, stage, features)}:\n${e.stdout}${e.stderr}`);
        }
      }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  if (failed.length) throw new Error(`glslang ES 3.00 refused ${failed.length} source(s):\n${failed.join('\n')}`);
  return variants.length * 4;
}

function main(argv) {
  const opt = { module: null, outDir: null, check: false };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--module') opt.module = argv[++i];
    else if (argv[i] === '--out-dir') opt.outDir = argv[++i];
    else if (argv[i] === '--check') opt.check = true;
    else throw new Error(`unknown argument ${argv[i]}`);
  }
  const bodies = flattenBodies();
  const variants = readVariants();
  if (opt.module) writeModule(opt.module, bodies, variants);
  if (opt.outDir) {
    mkdirSync(opt.outDir, { recursive: true });
    for (const { program, features } of variants)
      for (const stage of ['vert', 'frag'])
        writeFileSync(join(opt.outDir, `${variantName(program, stage, features)}.glsl`), header(features) + bodies[`${program}.${stage}`]);
  }
  if (opt.check) console.log(`flatten-gles: glslang ES 3.00 accepts ${check(bodies, variants)} sources (${variants.length} variants x 2 stages, with and without PPOM_GLES_FILTERED_HEIGHTS)`);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  try {
    main(process.argv.slice(2));
  } catch (e) {
    console.error(`flatten-gles: ${e.message}`);
    process.exit(1);
  }
}
