// glTF-Transform I/O with a logger that records warnings, the Khronos glTF-Validator, and the one
// read -> transform -> write step every test makes.
import { createRequire } from 'node:module';
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { PPOMPrismShell } from '../../src/index.js';
import { parseGlb } from './glb.js';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

/** A glTF-Transform logger that keeps every message, by level. */
export function recordingLogger() {
  const messages = { debug: [], info: [], warn: [], error: [] };
  return {
    messages,
    debug: (m) => messages.debug.push(m),
    info: (m) => messages.info.push(m),
    warn: (m) => messages.warn.push(m),
    error: (m) => messages.error.push(m),
  };
}

/** glTF-Transform's own extensions (KHR_mesh_quantization for quantize, ...) and ours. */
export const WITH_PRISM_SHELL = [...ALL_EXTENSIONS, PPOMPrismShell];
export const WITHOUT_PRISM_SHELL = ALL_EXTENSIONS;

/**
 * Reads `file`, applies `transforms`, writes a GLB. `extensions`: the extension classes to register
 * (WITH_PRISM_SHELL by default). `configure(document)` runs before the transforms;
 * `dependencies` go to io.registerDependencies (meshopt.encoder).
 * @returns {{bytes: Uint8Array, glb: {json, bin}, logger, document}}
 */
export async function roundTrip(file, transforms = [], { extensions = WITH_PRISM_SHELL, configure, dependencies = {} } = {}) {
  const logger = recordingLogger();
  const io = new NodeIO().setLogger(logger).registerExtensions(extensions).registerDependencies(dependencies);
  const document = await io.read(file);
  document.setLogger(logger);
  if (configure) configure(document);
  await document.transform(...transforms);
  const bytes = await io.writeBinary(document);
  return { bytes, glb: parseGlb(bytes), logger, document };
}

/** The Khronos glTF-Validator's report of a GLB (severity 0 errors, 1 warnings). */
export async function khronosReport(bytes) {
  const report = await validator.validateBytes(new Uint8Array(bytes), { maxIssues: 200 });
  return report.issues;
}

export function describeIssues(issues) {
  return issues.messages.filter((m) => m.severity <= 1).map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`).join('\n');
}
