// Passes that change the base mesh leave a shell that indexes the wrong vertices: the extension must
// drop it (with a warning naming the mesh and primitive) or, when asked, refuse to write.
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { NodeIO } from '@gltf-transform/core';
import { meshopt, quantize, weld } from '@gltf-transform/functions';
import { MeshoptEncoder } from 'meshoptimizer';
import { KHRDracoMeshCompression } from '@gltf-transform/extensions';
import { PPOMPrismShell, PPOM_PRISM_SHELL, dropStalePrismShells, shellProblem } from '../src/index.js';
import { mentionsExtension, resolvedExtension, parseGlb } from './helpers/glb.js';
import { describeIssues, khronosReport, roundTrip } from './helpers/gltf.js';
import { cookedSample, makeTempDir, runTool } from './helpers/tools.js';

const outDir = makeTempDir();
const sphere = () => path.join(cookedSample(), 'sphere.glb');

async function assertValidWithoutShell(bytes, name) {
  const file = path.join(outDir, name);
  writeFileSync(file, bytes);
  const glb = parseGlb(bytes);
  assert.equal(mentionsExtension(glb), false, 'no PPOM_prism_shell left anywhere, extensionsUsed included');
  const issues = await khronosReport(bytes);
  assert.equal(issues.numErrors, 0, describeIssues(issues));
  const validate = runTool('ppom-validate', [file]);
  assert.equal(validate.status, 0, validate.output);
}

for (const [name, pass] of [['weld', weld], ['quantize', quantize]]) {
  test(`${name} drops the shell with a warning naming the mesh and primitive`, async () => {
    const { bytes, logger } = await roundTrip(sphere(), [pass()]);
    const warnings = logger.messages.warn.filter((m) => m.includes(PPOM_PRISM_SHELL));
    assert.equal(warnings.length, 1, logger.messages.warn.join('\n'));
    assert.match(warnings[0], /\(meshes\[0\]\) primitive 0: its .*POSITION.* changed since it was read; its prism shell is dropped/);
    await assertValidWithoutShell(bytes, `sphere.${name}.glb`);
  });
}

test('with setRefuseStaleShells(true) a stale shell makes the write fail', async () => {
  const configure = (document) =>
    document.getRoot().listExtensionsUsed().find((e) => e.extensionName === PPOM_PRISM_SHELL).setRefuseStaleShells(true);
  await assert.rejects(roundTrip(sphere(), [weld()], { configure }), /Refusing to write stale prism shells:\n.*meshes\[0\]\) primitive 0/);
});

test('only the changed primitive loses its shell', async () => {
  // A second mesh whose primitive shares the shell but has moved vertices: the clone's shell is
  // stale, the original's is not.
  const configure = (document) => {
    const original = document.getRoot().listMeshes()[0].listPrimitives()[0];
    const moved = original.clone();
    const position = original.getAttribute('POSITION').clone();
    position.setArray(position.getArray().map((v) => v * 2));
    moved.setAttribute('POSITION', position);
    document.createNode('moved').setMesh(document.createMesh('moved').addPrimitive(moved));
    document.getRoot().listScenes()[0].addChild(document.getRoot().listNodes().at(-1));
  };
  const { bytes, glb, logger } = await roundTrip(sphere(), [], { configure });
  assert.equal(logger.messages.warn.length, 1, logger.messages.warn.join('\n'));
  assert.match(logger.messages.warn[0], /mesh "moved" \(meshes\[1\]\) primitive 0: its POSITION changed/);
  const shells = resolvedExtension(glb).primitives;
  assert.equal(shells.length, 2);
  assert.notEqual(shells[0], null, 'the unchanged primitive keeps its shell');
  assert.equal(shells[1], null, 'the moved primitive has none');
  const file = path.join(outDir, 'sphere.partial.glb');
  writeFileSync(file, bytes);
  const validate = runTool('ppom-validate', ['-v', file]);
  assert.equal(validate.status, 0, validate.output);
  assert.match(validate.output, /500 prisms/);
});

test('a primitive whose material lost the material extension loses its shell', async () => {
  const configure = (document) => document.getRoot().listMeshes()[0].listPrimitives()[0].setMaterial(document.createMaterial('plain'));
  const { bytes, logger } = await roundTrip(sphere(), [], { configure });
  assert.match(logger.messages.warn.join('\n'), /primitive 0: its material carries no PPOM_prism_shell object/);
  await assertValidWithoutShell(bytes, 'sphere.material.glb');
});

test('Draco compression is refused by rule (its encoder reorders vertices)', async () => {
  // Not encoded here (that needs draco3dgltf); the rule looks at the extension being in use.
  const io = new NodeIO().registerExtensions([PPOMPrismShell, KHRDracoMeshCompression]);
  const document = await io.read(sphere());
  const primitive = document.getRoot().listMeshes()[0].listPrimitives()[0];
  const shell = primitive.getExtension(PPOM_PRISM_SHELL);
  assert.equal(shellProblem(document, primitive, shell), null);
  document.createExtension(KHRDracoMeshCompression);
  assert.match(shellProblem(document, primitive, shell), /KHR_draco_mesh_compression reorders vertices/);
});

test('dropStalePrismShells() as the last transform leaves no unused streams behind meshopt', async () => {
  await MeshoptEncoder.ready;
  const dependencies = { 'meshopt.encoder': MeshoptEncoder };
  const count = async (transforms) => (await roundTrip(sphere(), transforms, { dependencies })).glb.json.accessors.length;
  const base = 4; // POSITION, NORMAL, TEXCOORD_0, indices
  assert.equal(await count([meshopt({ encoder: MeshoptEncoder }), dropStalePrismShells()]), base);
  // Without it: the five streams and the UVs the shell holds (quantize replaced TEXCOORD_0), unused.
  assert.equal(await count([meshopt({ encoder: MeshoptEncoder })]), base + 6);
});
