#!/usr/bin/env node
// serve.mjs - the web demo (samples/web/index.html) on http://127.0.0.1:PORT, and the static server
// the ppom-three tests use. Serves the repository's files read-only (the page, three from the
// root node_modules, web/ppom-three) plus named mounts; 127.0.0.1 only.
//
//   node samples/web/serve.mjs [--port 8080] [--bin build/bin]
// cooks the built-in samples into out/web-sample with BIN/ppom-cook when they are missing, makes
// the package's shaders (web/ppom-three/gen/, scripts/flatten-gles.mjs), and prints the URL.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
  '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.png': 'image/png', '.bin': 'application/octet-stream' };

/**
 * A server of `mounts` (URL prefix -> folder; '/' the default) on 127.0.0.1 and a port the OS picks
 * (or `port`). Resolves to { server, origin }. Paths never leave their folder.
 */
export async function serve(mounts, port = 0) {
  const entries = Object.entries(mounts).sort((a, b) => b[0].length - a[0].length);
  const server = http.createServer((req, res) => {
    const url = decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname);
    const [prefix, dir] = entries.find(([p]) => url.startsWith(p)) ?? [];
    const file = dir && path.resolve(dir, '.' + url.slice(prefix.length - (prefix.endsWith('/') ? 1 : 0)));
    if (req.method !== 'GET' || !file || !(file === dir || file.startsWith(dir + path.sep)) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    const body = fs.readFileSync(file);
    res.writeHead(200, { 'Content-Type': TYPES[path.extname(file)] ?? 'application/octet-stream', 'Content-Length': body.length, 'Cache-Control': 'no-store' });
    res.end(body);
  });
  await new Promise((resolve, reject) => server.listen(port, '127.0.0.1', resolve).on('error', reject));
  return { server, origin: `http://127.0.0.1:${server.address().port}` };
}

async function main(argv) {
  let port = 8080, bin = path.join(root, 'build/bin');
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--port') port = Number(argv[++i]);
    else if (argv[i] === '--bin') bin = path.resolve(argv[++i]);
    else throw new Error(`unknown argument ${argv[i]} (usage: serve.mjs [--port N] [--bin DIR])`);
  }
  const samples = path.join(root, 'out/web-sample');
  if (!fs.existsSync(path.join(samples, 'textured.glb'))) execFileSync(path.join(bin, 'ppom-cook'), ['-o', samples], { stdio: 'inherit' });
  execFileSync(process.execPath, [path.join(root, 'scripts/flatten-gles.mjs'), '--module', path.join(root, 'web/ppom-three/gen/ppom-gles.js')], { stdio: 'inherit' });
  const { origin } = await serve({ '/': root }, port);
  console.log(`ppom web demo: ${origin}/samples/web/index.html (Ctrl-C stops it)`);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main(process.argv.slice(2)).catch((e) => {
    console.error(`serve: ${e.message}`);
    process.exit(1);
  });
}
