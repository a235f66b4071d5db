// ppom-render draws the same coverage from the cooked file and from its round trip; from a file whose
// shell was dropped it draws the base mesh's, which differs (so the comparison can fail).
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { weld } from '@gltf-transform/functions';
import { decode } from 'fast-png';
import { roundTrip } from './helpers/gltf.js';
import { SAMPLES, cookedSample, makeTempDir, runTool } from './helpers/tools.js';

const outDir = makeTempDir();

function coverage(file) {
  const png = `${file}.coverage.png`;
  const render = runTool('ppom-render', ['-i', file, '--coverage', png, '--size', '128x128']);
  assert.equal(render.status, 0, `ppom-render -i ${file}:\n${render.output}`);
  const image = decode(readFileSync(png));
  return { width: image.width, height: image.height, channels: image.channels, data: Buffer.from(image.data.buffer, image.data.byteOffset, image.data.byteLength) };
}

async function writeRoundTrip(input, name, transforms) {
  const { bytes } = await roundTrip(input, transforms);
  const file = path.join(outDir, name);
  writeFileSync(file, bytes);
  return file;
}

for (const sample of SAMPLES) {
  test(`${sample}: same coverage before and after a round trip`, async () => {
    const input = path.join(cookedSample(), `${sample}.glb`);
    const before = coverage(input);
    const after = coverage(await writeRoundTrip(input, `${sample}.copy.glb`, []));
    assert.deepEqual(after, before);
  });
}

test('control: the coverage of a file whose shell was dropped differs', async () => {
  const input = path.join(cookedSample(), 'sphere.glb');
  const welded = coverage(await writeRoundTrip(input, 'sphere.weld.glb', [weld()]));
  assert.notDeepEqual(welded, coverage(input));
});
