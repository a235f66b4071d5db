// compare.mjs psnr NAME A.png B.png MIN_DB - colour PSNR (RGB, 8-bit) over the pixels both images
// cover (alpha > 0); passes when PSNR >= MIN_DB. Prints one PASS/FAIL line.
import fs from 'node:fs';
import { createRequire } from 'node:module';
const png = createRequire(import.meta.url)('fast-png');
const [mode, name, fa, fb, limit] = process.argv.slice(2);
const a = png.decode(fs.readFileSync(fa)), b = png.decode(fs.readFileSync(fb));
if (mode !== 'psnr' || a.width !== b.width || a.height !== b.height) throw new Error('usage: psnr NAME A.png B.png MIN_DB (same sizes)');
let sum = 0, n = 0;
for (let i = 0; i < a.width * a.height; ++i) {
  if (!(a.data[i * a.channels + 3] > 0 && b.data[i * b.channels + 3] > 0)) continue;
  for (let c = 0; c < 3; ++c) sum += (a.data[i * a.channels + c] - b.data[i * b.channels + c]) ** 2;
  n += 3;
}
const psnr = n ? 10 * Math.log10((255 * 255) / Math.max(sum / n, 1e-12)) : 0;
const pass = n > 0 && psnr >= Number(limit);
console.log(`${pass ? 'PASS' : 'FAIL'} ${name}: PSNR ${psnr.toFixed(2)} dB over ${n / 3} pixels (bound >= ${limit})`);
process.exit(pass ? 0 : 1);
