// The control: without PPOMPrismShell registered, glTF-Transform drops the shell. Shows that the
// round-trip assertions can fail, and is the problem this package exists for.
import assert from 'node:assert/strict';
import { readFileSync, statSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { PPOM_PRISM_SHELL } from '../src/index.js';
import { mentionsExtension, parseGlb, resolvedExtension } from './helpers/glb.js';
import { WITHOUT_PRISM_SHELL, roundTrip } from './helpers/gltf.js';
import { cookedSample } from './helpers/tools.js';

test('without the extension registered the shell is lost', async () => {
  const input = path.join(cookedSample(), 'sphere.glb');
  const { bytes, glb, logger } = await roundTrip(input, [], { extensions: WITHOUT_PRISM_SHELL });
  assert.match(logger.messages.warn.join('\n'), /Missing optional extension, "PPOM_prism_shell"/);
  assert.equal(mentionsExtension(glb), false);
  const original = parseGlb(new Uint8Array(readFileSync(input)));
  assert.notDeepEqual(resolvedExtension(glb), resolvedExtension(original));
  // The height levels alone are 699,050 bytes of the 732,056-byte input.
  assert.ok(bytes.byteLength < statSync(input).size / 10, `${bytes.byteLength} bytes written`);
  assert.ok(!JSON.stringify(glb.json).includes(PPOM_PRISM_SHELL));
});
