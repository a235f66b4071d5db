// browser.mjs - runs render jobs through test/page.html in headless Debian Chromium (WebGL 2 on
// SwiftShader), driven by playwright-core, on 127.0.0.1 only; writes each job's RGBA PNG and a
// JSON line per job (warnings, errors, load and frame times). The server and the browser are
// stopped on every path: success, failure, and the --timeout watchdog.
//
//   node browser.mjs --root DIR --data DIR --jobs JOBS.json --out DIR [--timeout S] [--chromium PATH]
// --root is served at / (page.html's import map points into it), --data at /data/. A job:
// { name, file, method: 'ppom'|'pom'|'base'|'three', width, height, yaw, pitch, frames, png?,
// meshoptDecoder? (false: a loader without one) }.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { serve } from '../../../samples/web/serve.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(process.cwd(), 'noop.js'));
const o = { timeout: 200, chromium: '/usr/bin/chromium', page: '/web/ppom-three/test/page.html' };
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; ++i) o[argv[i].replace(/^--/, '')] = argv[++i];
for (const k of ['root', 'data', 'jobs', 'out']) if (!o[k]) { console.error(`browser: --${k} missing`); process.exit(2); }
const playwright = require('playwright-core');
const png = require('fast-png');
const jobs = JSON.parse(fs.readFileSync(o.jobs, 'utf8'));

let browser = null, server = null;
const stop = async () => {
  try { if (browser) await browser.close(); } catch {}
  browser = null;
  if (server) server.close();
  server = null;
};
const watchdog = setTimeout(async () => {
  console.error(`browser: timed out after ${o.timeout} s`);
  await stop();
  process.exit(3);
}, Number(o.timeout) * 1000);

async function main() {
  const mounts = { '/': path.resolve(o.root), '/data/': path.resolve(o.data) };
  ({ server } = await serve(mounts));
  const origin = `http://127.0.0.1:${server.address().port}`;
  browser = await playwright.chromium.launch({
    executablePath: o.chromium, headless: true, chromiumSandbox: false,
    args: ['--no-sandbox', '--disable-gpu-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
  });
  const page = await browser.newPage({ viewport: { width: 64, height: 64 }, deviceScaleFactor: 1 });
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') console.error(`  [page error] ${m.text().slice(0, 2000)}`); });
  await page.goto(`${origin}${o.page}`);
  await page.waitForFunction(() => window.ppomReady === true, null, { timeout: 60000 });
  const info = await page.evaluate(() => window.ppomInfo());
  console.log(`browser: ${browser.version()}, ${info.renderer}, three r${info.three}, OES_texture_float_linear ${info.floatLinear}`);
  fs.mkdirSync(o.out, { recursive: true });
  const results = [];
  for (const job of jobs) {
    const r = await page.evaluate((j) => window.ppomRender(j), { ...job, url: `/data/${job.file}` });
    r.pageErrors = pageErrors.splice(0);
    if (r.rgba && job.png) {
      const data = Buffer.from(r.rgba, 'base64');
      fs.writeFileSync(path.join(o.out, job.png), png.encode({ width: job.width, height: job.height, channels: 4, depth: 8, data }));
    }
    delete r.rgba;
    results.push({ name: job.name, ...r });
    if (r.compileMs) console.log(`browser: ${job.name}: compiled in ${r.compileMs.toFixed(0)} ms`);
    console.log(`browser: ${job.name}: ${r.loadError ? 'load error ' + r.loadError : `frame ${r.frameMs?.toFixed(1)} ms, load ${r.loadMs?.toFixed(0)} ms, ${r.passes} passes`}` +
      `${r.warnings.length ? `, ${r.warnings.length} warning(s): ${r.warnings[0].slice(0, 300)}` : ''}${r.errors.length ? `, ${r.errors.length} error(s)` : ''}`);
  }
  fs.writeFileSync(path.join(o.out, 'results.json'), JSON.stringify(results, null, 1));
}

let code = 0;
try {
  await main();
} catch (e) {
  console.error(`browser: ${e.stack || e}`);
  code = 1;
}
clearTimeout(watchdog);
await stop();
process.exit(code);
