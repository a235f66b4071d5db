// render_viewer.mjs - renders .glb files with the Khronos glTF Sample Viewer (@khronosgroup/gltf-viewer)
// in headless Debian Chromium (WebGL2 on SwiftShader), driven by playwright-core, and writes each
// canvas read back as an RGBA PNG (alpha = coverage; the clear colour is transparent).
//
//   node render_viewer.mjs --out DIR --size 256 [--chromium /usr/bin/chromium] [--timeout 200] IN.glb OUT.png ...
//
// It serves, on 127.0.0.1 only and on a port the OS picks, page.html, the viewer's module and libs/,
// a small environment it makes itself (env.hdr, lut_sheen_E.png) and the input files; the server and
// the browser are stopped before it exits, also on failure or when --timeout seconds have passed.
import fs from "node:fs";
import http from "node:http";
import path from "node:path";
import zlib from "node:zlib";
import { createRequire } from "node:module";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(import.meta.url);

function fail(message) {
    console.error(`render_viewer: ${message}`);
    process.exit(2);
}

const args = process.argv.slice(2);
const opts = { size: 256, chromium: "/usr/bin/chromium", timeout: 200, out: null };
const pairs = [];
for (let i = 0; i < args.length; ++i) {
    const a = args[i];
    if (a === "--size") opts.size = Number(args[++i]);
    else if (a === "--chromium") opts.chromium = args[++i];
    else if (a === "--timeout") opts.timeout = Number(args[++i]);
    else if (a === "--out") opts.out = args[++i];
    else pairs.push(a);
}
if (!opts.out || pairs.length === 0 || pairs.length % 2) fail("usage: --out DIR [--size N] IN.glb OUT.png ...");
if (!fs.existsSync(opts.chromium)) fail(`no browser at ${opts.chromium}`);

let viewerDist, playwright, png;
try {
    viewerDist = path.join(path.dirname(require.resolve("@khronosgroup/gltf-viewer/package.json")), "dist");
    playwright = require("playwright-core");
    png = require("fast-png");
} catch (e) {
    fail(`missing npm package (run npm install): ${e.message}`);
}

// --- the environment: a tiny equirectangular Radiance HDR (sky over ground) and a sheen LUT ---
// The viewer prefilters into fixed-size cube maps whatever the input size, so the input is kept
// tiny to keep parsing trivial; the sheen LUT only matters to KHR_materials_sheen (unused here).
function rgbe(r, g, b) {
    const m = Math.max(r, g, b);
    if (m < 1e-32) return [0, 0, 0, 0];
    const e = Math.floor(Math.log2(m)) + 1;
    const s = 256 / 2 ** e;
    return [Math.floor(r * s), Math.floor(g * s), Math.floor(b * s), e + 128];
}
function makeHdr(width, height) {
    const header = Buffer.from(`#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y ${height} +X ${width}\n`, "latin1");
    const pixels = Buffer.alloc(width * height * 4);
    for (let y = 0; y < height; ++y) {
        const t = (y + 0.5) / height;  // 0 at the zenith
        const c = t < 0.5 ? [0.9 - 0.4 * t, 0.95 - 0.3 * t, 1.0] : [0.35, 0.3, 0.25];
        for (let x = 0; x < width; ++x) pixels.set(rgbe(...c), (y * width + x) * 4);
    }
    return Buffer.concat([header, pixels]);
}
const served = new Map();
served.set("/env.hdr", { body: makeHdr(32, 16), type: "application/octet-stream" });
served.set("/lut_sheen_E.png", {
    body: Buffer.from(png.encode({ width: 4, height: 4, channels: 1, depth: 8, data: new Uint8Array(16).fill(255) })),
    type: "image/png",
});
served.set("/favicon.ico", { body: Buffer.alloc(0), type: "image/x-icon" });  // asked for by every page
served.set("/index.html", { file: path.join(here, "page.html"), type: "text/html" });
served.set("/gltf-viewer.module.js", { file: path.join(viewerDist, "gltf-viewer.module.js"), type: "text/javascript" });
for (const lib of fs.readdirSync(path.join(viewerDist, "libs"))) {
    served.set(`/libs/${lib}`, { file: path.join(viewerDist, "libs", lib),
                                 type: lib.endsWith(".wasm") ? "application/wasm" : "text/javascript" });
}
const jobs = [];
for (let i = 0; i < pairs.length; i += 2) {
    const url = `/data/${jobs.length}.glb`;
    served.set(url, { file: path.resolve(pairs[i]), type: "model/gltf-binary" });
    jobs.push({ input: pairs[i], output: path.resolve(opts.out, pairs[i + 1]), url });
}

const server = http.createServer((req, res) => {
    const entry = served.get(new URL(req.url, "http://127.0.0.1").pathname);
    if (!entry || req.method !== "GET") {
        console.error(`  [server] 404 ${req.method} ${req.url}`);
        res.writeHead(404).end();
        return;
    }
    const body = entry.body ?? fs.readFileSync(entry.file);
    res.writeHead(200, { "Content-Type": entry.type, "Content-Length": body.length, "Cache-Control": "no-store" });
    res.end(body);
});

let browser = null;
const watchdog = setTimeout(async () => {
    console.error(`render_viewer: timed out after ${opts.timeout} s`);
    try { if (browser) await browser.close(); } catch {}
    server.close();
    process.exit(3);
}, opts.timeout * 1000);

async function main() {
    await new Promise((resolve, reject) => server.listen(0, "127.0.0.1", resolve).on("error", reject));
    const origin = `http://127.0.0.1:${server.address().port}`;
    const t0 = Date.now();
    browser = await playwright.chromium.launch({
        executablePath: opts.chromium,
        headless: true,
        chromiumSandbox: false,
        args: ["--no-sandbox", "--disable-gpu-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
               "--ignore-gpu-blocklist", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", "--no-first-run", "--disable-quic"],
    });
    const page = await browser.newPage({ viewport: { width: opts.size, height: opts.size }, deviceScaleFactor: 1 });
    page.on("console", (m) => {
        // The viewer always tries to set up a Draco decoder; no file here is Draco-compressed.
        if (m.text().startsWith("Failed to initalize DracoDecoder")) return;
        if (m.type() === "error" || m.type() === "warning") console.error(`  [page ${m.type()}] ${m.text()}`);
    });
    page.on("pageerror", (e) => console.error(`  [page exception] ${e.message}`));
    await page.goto(`${origin}/index.html?size=${opts.size}`);
    await page.waitForFunction(() => window.ppomReady === true, null, { timeout: 60000 });
    const setup = await page.evaluate(() => window.ppomSetup());
    console.log(`viewer: @khronosgroup/gltf-viewer ${require("@khronosgroup/gltf-viewer/package.json").version}, ` +
                `${browser.version()}, WebGL renderer: ${setup.renderer}`);
    console.log(`viewer: environment prefilter ${(setup.environmentMs / 1000).toFixed(1)} s`);
    for (const job of jobs) {
        const r = await page.evaluate((url) => window.ppomRender(url), job.url);
        if (r.error !== 0) throw new Error(`${job.input}: WebGL error 0x${r.error.toString(16)}`);
        const rgba = Buffer.from(r.rgba, "base64");
        if (rgba.length !== opts.size * opts.size * 4) throw new Error(`${job.input}: read back ${rgba.length} bytes`);
        fs.writeFileSync(job.output, png.encode({ width: opts.size, height: opts.size, channels: 4, depth: 8, data: rgba }));
        console.log(`viewer: ${path.basename(job.input)}: ${r.faces} triangles, load ${(r.loadMs / 1000).toFixed(1)} s, ` +
                    `render ${(r.renderMs / 1000).toFixed(2)} s -> ${path.basename(job.output)}`);
    }
    console.log(`viewer: browser time ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

let code = 0;
try {
    await main();
} catch (e) {
    console.error(`render_viewer: ${e.stack || e}`);
    code = 1;
} finally {
    clearTimeout(watchdog);
    try { if (browser) await browser.close(); } catch {}
    server.close();
}
process.exit(code);
