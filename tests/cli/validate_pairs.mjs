// Runs the Khronos glTF-Validator on cooked outputs and their inputs and holds each output to issue
// 12's rule: a valid input (no error) gives an output with no error, an invalid one an output with
// no error code the input did not have, and neither an output with a warning code its input did
// not have. Infos and hints are ignored (the cooked extension itself is an UNSUPPORTED_EXTENSION info).
// Usage: node tests/cli/validate_pairs.mjs PAIRS.json   (a JSON array of [input, output] paths)
// Prints one line per output; exits 1 if any output breaks the rule.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

async function validate(file) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 500,
    externalResourceFunction: (uri) =>
      readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const codes = (severity) => new Set(report.issues.messages.filter((m) => m.severity === severity).map((m) => m.code));
  return { report, errors: codes(0), warnings: codes(1) };
}

const pairs = JSON.parse(await readFile(process.argv[2], 'utf8'));
const inputs = new Map();
let failed = 0;
for (const [input, output] of pairs) {
  if (!inputs.has(input)) inputs.set(input, await validate(input));
  const before = inputs.get(input);
  const after = await validate(output);
  const problems = [];
  const newErrors = [...after.errors].filter((c) => !before.errors.has(c));
  if (before.errors.size === 0 && after.errors.size > 0) problems.push(`errors ${[...after.errors].join(', ')} from a valid input`);
  else if (newErrors.length) problems.push(`new errors ${newErrors.join(', ')}`);
  const newWarnings = [...after.warnings].filter((c) => !before.warnings.has(c));
  if (newWarnings.length) problems.push(`new warnings ${newWarnings.join(', ')}`);
  const i = after.report.issues;
  console.log(`${output}: ${i.numErrors} errors, ${i.numWarnings} warnings` +
              ` (input: ${before.report.issues.numErrors} errors, ${before.report.issues.numWarnings} warnings)` +
              (problems.length ? ` FAIL: ${problems.join('; ')}` : ''));
  if (problems.length) {
    failed++;
    for (const m of i.messages.filter((m) => m.severity <= 1)) console.log(`  ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  }
}
console.log(`${pairs.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
