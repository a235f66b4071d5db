// The ppom binaries the tests run, and the cooked sample they run on. Binaries come from $PPOM_BIN
// (CTest passes the build's bin folder), by default <repo>/build/bin.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const packageRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const repoRoot = path.resolve(packageRoot, '../..');
export const binDir = path.resolve(process.env.PPOM_BIN ?? path.join(repoRoot, 'build/bin'));

/** Runs `$PPOM_BIN/<tool>` and returns its exit status and output; throws only when it is missing. */
export function runTool(tool, args) {
  const file = path.join(binDir, tool);
  if (!existsSync(file)) throw new Error(`${file} not found (set PPOM_BIN to the build's bin folder)`);
  const result = spawnSync(file, args, { encoding: 'utf8' });
  return { status: result.status, stdout: result.stdout, stderr: result.stderr, output: `${result.stdout}${result.stderr}` };
}

/** A fresh temporary folder, removed when the test process exits. */
export function makeTempDir() {
  const dir = mkdtempSync(path.join(tmpdir(), 'ppom-gltf-transform-'));
  process.on('exit', () => rmSync(dir, { recursive: true, force: true }));
  return dir;
}

let sampleDir = null;

/**
 * Cooks the built-in sample once per test file; returns the folder (sphere.glb, cylinder.glb,
 * textured.glb, and sphere-r8.glb: the sphere with its bricks as an 8-bit PNG, so R8_UNORM levels
 * in a format-version-2 file).
 */
export function cookedSample() {
  if (sampleDir) return sampleDir;
  const dir = makeTempDir();
  const cook = runTool('ppom-cook', ['-o', dir]);
  if (cook.status !== 0) throw new Error(`ppom-cook -o ${dir} failed (${cook.status}):\n${cook.output}`);
  const eightBit = spawnSync('oiiotool', [path.join(dir, 'bricks.png'), '-d', 'uint8', '-o', path.join(dir, 'bricks8.png')], { encoding: 'utf8' });
  if (eightBit.status !== 0) throw new Error(`oiiotool (openimageio-tools) cannot write an 8-bit PNG:\n${eightBit.stderr}`);
  const cook8 = runTool('ppom-cook', ['-i', path.join(dir, 'sphere.source.glb'), '--height', path.join(dir, 'bricks8.png'),
    '--height-scale', '0.08', '--height-offset', '-0.04', '-o', path.join(dir, 'sphere-r8.glb')]);
  if (cook8.status !== 0) throw new Error(`ppom-cook of the 8-bit sphere failed:\n${cook8.output}`);
  sampleDir = dir;
  return dir;
}

export const SAMPLES = ['sphere', 'cylinder', 'textured', 'sphere-r8'];
