// compare.mjs - coverage and pixel comparisons for tests/external/run_external.sh.
//
//   node compare.mjs coverage NAME A.png B.png MAX_RATIO [DIFF.png]
//     Coverage of A and B (alpha > 0 for RGBA, value > 0 for grey). Prints the areas, the pixels
//     covered by one only (XOR), the silhouette length (boundary pixels: covered pixels with an
//     uncovered 4-neighbour, averaged over A and B) and their ratio XOR / silhouette, and how many
//     XOR pixels lie farther than 1 and 2 pixels from both silhouettes. Passes when ratio <= MAX_RATIO.
//     DIFF.png (optional): white where both cover, red where only A does, cyan where only B does.
//   node compare.mjs coverage-above NAME A.png B.png MIN_RATIO
//     The same measure, passing when ratio > MIN_RATIO: a control that the measure sees a difference.
//   node compare.mjs identical NAME A.png B.png MAX_CHANNEL_DIFF
//     RGBA byte comparison: pixels that differ and the largest channel difference; passes when
//     that difference is <= MAX_CHANNEL_DIFF (0: pixel-identical).
//   node compare.mjs color NAME A.png B.png MIN_R
//     Colour agreement where lighting differs (the viewer lights by an environment and tone-maps,
//     ppom by one directional light, linear): Pearson correlation over the pixels both cover of the
//     chroma R - G (red bricks against grey mortar), which a change of brightness does not move.
//     Passes when r >= MIN_R. color-below: passes when r < MIN_R, with B mirrored left to right
//     (the control: the same images with the texture out of place score low).
//   node compare.mjs binary NAME A.png
//     Passes when every alpha is 0 or 255 (no antialiased edge pixels).
// Prints one "PASS name: ..." or "FAIL name: ..." line; exit 0 on pass, 1 on fail.
import fs from "node:fs";
import { createRequire } from "node:module";
const require = createRequire(import.meta.url);
const png = require("fast-png");

function load(file) {
    const img = png.decode(fs.readFileSync(file));
    if (img.depth !== 8) throw new Error(`${file}: ${img.depth}-bit images are not supported`);
    return img;
}

function coverage(img) {
    const { width, height, channels, data } = img;
    const cov = new Uint8Array(width * height);
    const channel = channels === 4 ? 3 : channels === 2 ? 1 : 0;  // alpha, or the grey value
    for (let i = 0; i < cov.length; ++i) cov[i] = data[i * channels + channel] > 0 ? 1 : 0;
    return cov;
}

function boundary(cov, w, h) {
    const b = new Uint8Array(w * h);
    for (let y = 0; y < h; ++y)
        for (let x = 0; x < w; ++x) {
            const i = y * w + x;
            if (!cov[i]) continue;
            const out = (xx, yy) => xx < 0 || yy < 0 || xx >= w || yy >= h || !cov[yy * w + xx];
            if (out(x - 1, y) || out(x + 1, y) || out(x, y - 1) || out(x, y + 1)) b[i] = 1;
        }
    return b;
}

// Chebyshev distance (in pixels) from each pixel to the nearest marked pixel, up to limit.
function distanceTo(marks, w, h, limit) {
    const d = new Uint8Array(w * h).fill(limit + 1);
    for (let y = 0; y < h; ++y)
        for (let x = 0; x < w; ++x) {
            if (!marks[y * w + x]) continue;
            for (let dy = -limit; dy <= limit; ++dy)
                for (let dx = -limit; dx <= limit; ++dx) {
                    const xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                    const k = yy * w + xx, v = Math.max(Math.abs(dx), Math.abs(dy));
                    if (v < d[k]) d[k] = v;
                }
        }
    return d;
}

const [mode, name, fileA, fileB, limitText, diffPath] = process.argv.slice(2);
let pass = false, line = "";
try {
    const a = load(fileA);
    if (mode === "binary") {
        let partial = 0, covered = 0;
        for (let i = 0; i < a.width * a.height; ++i) {
            const alpha = a.data[i * a.channels + a.channels - 1];
            if (alpha !== 0 && alpha !== 255) ++partial;
            if (alpha > 0) ++covered;
        }
        pass = partial === 0 && covered > 0;
        line = `${covered} covered pixels, ${partial} with partial alpha`;
    } else {
        const b = load(fileB);
        if (a.width !== b.width || a.height !== b.height) throw new Error("image sizes differ");
        const w = a.width, h = a.height, n = w * h;
        const limit = Number(limitText);
        if (mode === "coverage" || mode === "coverage-above") {
            const ca = coverage(a), cb = coverage(b);
            const ba = boundary(ca, w, h), bb = boundary(cb, w, h);
            const da = distanceTo(ba, w, h, 2), db = distanceTo(bb, w, h, 2);
            let areaA = 0, areaB = 0, xor = 0, onlyA = 0, onlyB = 0, lenA = 0, lenB = 0, far1 = 0, far2 = 0;
            const diff = new Uint8Array(n * 3);
            for (let i = 0; i < n; ++i) {
                areaA += ca[i]; areaB += cb[i]; lenA += ba[i]; lenB += bb[i];
                if (ca[i] !== cb[i]) {
                    ++xor;
                    if (ca[i]) ++onlyA; else ++onlyB;
                    const dist = Math.min(da[i], db[i]);
                    if (dist > 1) ++far1;
                    if (dist > 2) ++far2;
                }
                const rgb = ca[i] && cb[i] ? [255, 255, 255] : ca[i] ? [255, 0, 0] : cb[i] ? [0, 255, 255] : [0, 0, 0];
                diff.set(rgb, i * 3);
            }
            const silhouette = (lenA + lenB) / 2;
            const ratio = silhouette > 0 ? xor / silhouette : Infinity;
            const above = mode === "coverage-above";
            pass = areaA > 0 && areaB > 0 && (above ? ratio > limit : ratio <= limit);
            line = `areas ${areaA} / ${areaB} px, XOR ${xor} px (${onlyA} only in A, ${onlyB} only in B), ` +
                   `silhouette ${silhouette.toFixed(0)} px (${lenA} / ${lenB}), XOR/silhouette ${ratio.toFixed(3)} ` +
                   `(${above ? "must exceed" : "bound"} ${limit}), XOR farther than 1 px from both silhouettes: ${far1}, ` +
                   `than 2 px: ${far2}`;
            if (diffPath) fs.writeFileSync(diffPath, png.encode({ width: w, height: h, channels: 3, depth: 8, data: diff }));
        } else if (mode === "color" || mode === "color-below") {
            const mirrored = mode === "color-below";
            const chroma = (img, x, y) => {
                const i = (y * w + x) * img.channels;
                return img.data[i] - img.data[i + 1];
            };
            const alpha = (img, x, y) => img.data[(y * w + x) * img.channels + img.channels - 1];
            let count = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
            for (let y = 0; y < h; ++y)
                for (let x = 0; x < w; ++x) {
                    const xb = mirrored ? w - 1 - x : x;
                    if (!alpha(a, x, y) || !alpha(b, xb, y)) continue;
                    const va = chroma(a, x, y), vb = chroma(b, xb, y);
                    ++count; sa += va; sb += vb; saa += va * va; sbb += vb * vb; sab += va * vb;
                }
            const cov = sab / count - (sa / count) * (sb / count);
            const r = cov / Math.sqrt((saa / count - (sa / count) ** 2) * (sbb / count - (sb / count) ** 2));
            pass = count > 1000 && (mirrored ? r < limit : r >= limit);
            line = `R - G correlation ${r.toFixed(3)} over ${count} pixels both cover${mirrored ? " (B mirrored)" : ""} ` +
                   `(${mirrored ? "must stay below" : "bound"} ${limit})`;
        } else if (mode === "identical") {
            if (a.channels !== b.channels) throw new Error("channel counts differ");
            let differing = 0, maxDiff = 0, covered = 0;
            for (let i = 0; i < n; ++i) {
                let d = 0;
                for (let c = 0; c < a.channels; ++c) d = Math.max(d, Math.abs(a.data[i * a.channels + c] - b.data[i * a.channels + c]));
                if (d > 0) ++differing;
                maxDiff = Math.max(maxDiff, d);
                if (a.data[i * a.channels + a.channels - 1] > 0) ++covered;
            }
            pass = maxDiff <= limit && covered > 0;
            line = `${differing} of ${n} pixels differ, largest channel difference ${maxDiff} (tolerance ${limit}), ` +
                   `${covered} covered pixels`;
        } else {
            throw new Error(`unknown mode ${mode}`);
        }
    }
} catch (e) {
    line = e.message;
    pass = false;
}
console.log(`${pass ? "PASS" : "FAIL"} ${name}: ${line}`);
process.exit(pass ? 0 : 1);
