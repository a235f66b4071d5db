// The passes matrix of README.md, measured: which glTF-Transform passes keep the shell (the written
// shell is then byte-identical by value to the cooked one) and which drop it (with a warning).
// Run: node --test test/passes.test.js
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import * as F from '@gltf-transform/functions';
import { EXTMeshoptCompression } from '@gltf-transform/extensions';
import { MeshoptEncoder, MeshoptSimplifier } from 'meshoptimizer';
import { PPOM_PRISM_SHELL } from '../src/index.js';
import { mentionsExtension, parseGlb, resolvedExtension } from './helpers/glb.js';
import { describeIssues, khronosReport, roundTrip } from './helpers/gltf.js';
import { cookedSample, makeTempDir, runTool } from './helpers/tools.js';

await MeshoptEncoder.ready;
await MeshoptSimplifier.ready;
// sharp is native (prebuilt libvips); it comes with @gltf-transform/functions' ndarray-pixels. The
// textureCompress rows are skipped where it does not load.
const sharp = await import('sharp').then((m) => m.default).catch(() => null);

/** pass name -> [transforms, expected outcome]; the same on the sphere and on the textured wall. */
export const PASSES = {
  'copy': [() => [], 'kept'],
  'dedup()': [() => [F.dedup()], 'kept'],
  'prune()': [() => [F.prune()], 'kept'],
  'resample()': [() => [F.resample()], 'kept'],
  'flatten()': [() => [F.flatten()], 'kept'],
  'instance()': [() => [F.instance()], 'kept'],
  'palette()': [() => [F.palette()], 'kept'],
  'center()': [() => [F.center()], 'kept'],
  'sparse()': [() => [F.sparse()], 'kept'],
  'dequantize()': [() => [F.dequantize()], 'kept'],
  'metalRough()': [() => [F.metalRough()], 'kept'],
  'textureCompress({encoder: sharp, resize: [256, 256]})': [() => [F.textureCompress({ encoder: sharp, resize: [256, 256] })], 'kept', { needsSharp: true }],
  'textureCompress({encoder: sharp, targetFormat: "webp"})': [() => [F.textureCompress({ encoder: sharp, targetFormat: 'webp' })], 'kept', { needsSharp: true }],
  'weld()': [() => [F.weld()], 'dropped'],
  'unweld()': [() => [F.unweld()], 'dropped'],
  'simplify({simplifier: MeshoptSimplifier, ratio: 0.5})': [() => [F.simplify({ simplifier: MeshoptSimplifier, ratio: 0.5, error: 0.01 })], 'dropped'],
  'reorder({encoder: MeshoptEncoder})': [() => [F.reorder({ encoder: MeshoptEncoder })], 'dropped'],
  'quantize()': [() => [F.quantize()], 'dropped'],
  'join()': [() => [F.join()], 'dropped'],
  'meshopt({encoder: MeshoptEncoder})': [() => [F.meshopt({ encoder: MeshoptEncoder })], 'dropped'],
  'EXT_meshopt_compression alone (no reorder, no quantize)': [() => [(document) => { document.createExtension(EXTMeshoptCompression).setRequired(true); }], 'dropped'],
};

const outDir = makeTempDir();

for (const sample of ['sphere', 'textured']) {
  for (const [name, [transforms, expected, { needsSharp } = {}]] of Object.entries(PASSES)) {
    test(`${sample}: ${name} -> shell ${expected}`, { skip: needsSharp && !sharp ? 'sharp does not load' : false }, async () => {
      const input = path.join(cookedSample(), `${sample}.glb`);
      const { bytes, glb, logger } = await roundTrip(input, transforms(), { dependencies: { 'meshopt.encoder': MeshoptEncoder } });
      const file = path.join(outDir, `${sample}.${Object.keys(PASSES).indexOf(name)}.glb`);
      writeFileSync(file, bytes);
      const shellWarnings = logger.messages.warn.filter((m) => m.includes(PPOM_PRISM_SHELL));

      const issues = await khronosReport(bytes);
      assert.equal(issues.numErrors, 0, describeIssues(issues));
      if (expected === 'kept') {
        assert.deepEqual(shellWarnings, []);
        const original = parseGlb(new Uint8Array(readFileSync(input)));
        assert.deepEqual(resolvedExtension(glb), resolvedExtension(original));
        // Nothing left over: no more unused objects than the cooked file (where the validator, which
        // does not know the extension, already counts the shell's accessors and buffer views).
        const unused = (report) => report.messages.filter((m) => m.code === 'UNUSED_OBJECT').length;
        assert.ok(unused(issues) <= unused(await khronosReport(readFileSync(input))), `${unused(issues)} unused objects`);
        // ppom's loader reads PNG/JPEG images only; a WebP output is checked by the Khronos validator.
        if (name.includes('webp')) return;
      } else {
        assert.equal(shellWarnings.length, 1, logger.messages.warn.join('\n'));
        assert.match(shellWarnings[0], /\(meshes\[0\]\) primitive 0: .*; its prism shell is dropped/);
        assert.equal(mentionsExtension(glb), false);
      }
      const validate = runTool('ppom-validate', [file]);
      assert.equal(validate.status, 0, validate.output);
    });
  }
}
