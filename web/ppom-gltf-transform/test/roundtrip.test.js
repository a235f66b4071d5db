// Cooked sample -> NodeIO with PPOMPrismShell -> copy or dedup -> written: the shell is the same by
// value, laid out as the format asks, and the file passes ppom-validate and the Khronos validator.
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { test } from 'node:test';
import { dedup } from '@gltf-transform/functions';
import { assertShellLayout, parseGlb, resolvedExtension } from './helpers/glb.js';
import { describeIssues, khronosReport, roundTrip } from './helpers/gltf.js';
import { SAMPLES, cookedSample, makeTempDir, repoRoot, runTool } from './helpers/tools.js';

const PASSES = { copy: () => [], dedup: () => [dedup()] };
const outDir = makeTempDir();

const hasJsonSchema = spawnSync('python3', ['-c', 'import jsonschema'], { stdio: 'ignore' }).status === 0;

for (const sample of SAMPLES) {
  for (const [passName, transforms] of Object.entries(PASSES)) {
    test(`${sample}.glb through ${passName} keeps the prism shell`, async (t) => {
      const input = path.join(cookedSample(), `${sample}.glb`);
      const original = parseGlb(new Uint8Array(readFileSync(input)));
      const { bytes, glb, logger } = await roundTrip(input, transforms());
      const output = path.join(outDir, `${sample}.${passName}.glb`);
      writeFileSync(output, bytes);

      assert.deepEqual(logger.messages.warn, [], 'no warnings');
      assert.deepEqual(resolvedExtension(glb), resolvedExtension(original), 'same shell, level bytes and stream bytes');
      assert.deepEqual(glb.json.extensionsUsed, ['PPOM_prism_shell']);
      assert.equal(glb.json.extensionsRequired, undefined, 'never required: the base mesh is the fallback');
      assertShellLayout(glb);

      const validate = runTool('ppom-validate', [output]);
      assert.equal(validate.status, 0, `ppom-validate:\n${validate.output}`);

      const issues = await khronosReport(bytes);
      assert.equal(issues.numErrors, 0, describeIssues(issues));
      assert.equal(issues.numWarnings, 0, describeIssues(issues));

      if (!hasJsonSchema) return t.skip('python3 jsonschema missing: schema check not run');
      const schema = spawnSync('python3', [path.join(repoRoot, 'scripts/check-extension-schema.py'), '--data', output], { encoding: 'utf8' });
      assert.equal(schema.status, 0, `check-extension-schema.py --data:\n${schema.stdout}${schema.stderr}`);
    });
  }
}
