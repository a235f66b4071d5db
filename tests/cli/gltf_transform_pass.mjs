// gltf_transform_pass.mjs IN OUT copy|dedup - one glTF-Transform step of a pipeline, with the
// PPOM_prism_shell extension registered (web/ppom-gltf-transform), and the Draco and meshopt codecs
// glTF-Transform needs for such files. Exit 0 when written; 3 with a line naming why when
// glTF-Transform cannot take the file.
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { dedup } from '@gltf-transform/functions';
import draco3d from 'draco3dgltf';
import { MeshoptDecoder, MeshoptEncoder } from 'meshoptimizer';
import { PPOMPrismShell } from '../../web/ppom-gltf-transform/src/index.js';

const [input, output, pass] = process.argv.slice(2);
const passes = { copy: [], dedup: [dedup()] };
if (!input || !output || !(pass in passes)) {
  console.error('usage: gltf_transform_pass.mjs IN OUT copy|dedup');
  process.exit(2);
}
try {
  await MeshoptDecoder.ready;
  await MeshoptEncoder.ready;
  // Warnings (a dropped shell names its primitive and why) go to stderr for the caller to read.
  const logger = { debug() {}, info() {}, warn: (m) => console.error(`warning: ${m}`), error: (m) => console.error(`error: ${m}`) };
  const io = new NodeIO().setLogger(logger).registerExtensions([...ALL_EXTENSIONS, PPOMPrismShell]).registerDependencies({
    'meshopt.decoder': MeshoptDecoder,
    'meshopt.encoder': MeshoptEncoder,
    'draco3d.decoder': await draco3d.createDecoderModule(),
    'draco3d.encoder': await draco3d.createEncoderModule(),
  });
  const document = await io.read(input);
  document.setLogger(logger);
  await document.transform(...passes[pass]);
  await io.write(output, document);
} catch (error) {
  console.error(`refused: ${input}: ${error.message}`);
  process.exit(3);
}
