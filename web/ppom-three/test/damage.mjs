// damage.mjs IN.glb OUTDIR - damaged copies of a cooked file for the failure tests: the file cut
// inside the extension's bytes (each truncation point after the base mesh's last byte), the
// neighbour links scrambled (not symmetric), a prism triangle out of range, a wrong height-level
// size, format version 3 (newer than the reader). Prints one line per file written.
import fs from 'node:fs';
import path from 'node:path';
const [input, out] = process.argv.slice(2);
const glb = fs.readFileSync(input);
const jsonLength = glb.readUInt32LE(12);
const json = JSON.parse(glb.subarray(20, 20 + jsonLength).toString('utf8'));
const binStart = 20 + jsonLength + 8;
const write = (name, j, bin) => {
  const text = Buffer.from(JSON.stringify(j));
  const padded = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const header = Buffer.alloc(20);
  header.writeUInt32LE(0x46546c67, 0); header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + padded.length + 8 + bin.length, 8);
  header.writeUInt32LE(padded.length, 12); header.writeUInt32LE(0x4e4f534a, 16);
  const binHeader = Buffer.alloc(8);
  binHeader.writeUInt32LE(bin.length, 0); binHeader.writeUInt32LE(0x004e4942, 4);
  fs.writeFileSync(path.join(out, name), Buffer.concat([header, padded, binHeader, bin]));
  console.log(`damage: ${name}`);
};
const bin = glb.subarray(binStart);
const clone = () => JSON.parse(JSON.stringify(json));
const prim = json.meshes[0].primitives[0], ext = prim.extensions.PPOM_prism_shell;
const viewOf = (accessor) => json.bufferViews[json.accessors[accessor].bufferView];
// The extension's bytes: its streams' and levels' buffer views; the base mesh ends before them.
const extViews = new Set([...Object.values(ext).map((a) => json.accessors[a].bufferView),
  ...json.extensions.PPOM_prism_shell.heightMaps.flatMap((m) => m.levels.map((l) => l.bufferView))]);
const baseEnd = Math.max(...json.bufferViews.filter((v, i) => !extViews.has(i)).map((v) => (v.byteOffset ?? 0) + v.byteLength));
const cuts = [0.25, 0.5, 0.9].map((f) => Math.floor(baseEnd + f * (bin.length - baseEnd)) & ~3);
// Truncated: the whole file cut, its header still claiming the full length (as a download cut short).
cuts.forEach((cut, i) => {
  const full = glb.subarray(0, binStart + cut);
  fs.writeFileSync(path.join(out, `truncated-${i}.glb`), full);
  console.log(`damage: truncated-${i}.glb (cut at BIN byte ${cut} of ${bin.length}; base mesh ends at ${baseEnd})`);
});
const edit = (view, f) => {
  const copy = Buffer.from(bin);
  f(new DataView(copy.buffer, copy.byteOffset + (view.byteOffset ?? 0), view.byteLength));
  return copy;
};
write('asymmetric-neighbors.glb', json, edit(viewOf(ext.neighbors), (d) => d.setUint32(0, (d.getUint32(0, true) + 4) >>> 0, true)));
write('prism-triangle-range.glb', json, edit(viewOf(ext.prismTriangles), (d) => d.setUint32(d.byteLength - 4, 0x7fffffff, true)));
const badLevel = clone();
badLevel.extensions.PPOM_prism_shell.heightMaps[0].width += 1;
write('level-size.glb', badLevel, bin);
const v2 = clone();
v2.extensions.PPOM_prism_shell.version = 3; // newer than this reader
write("version-3.glb", v2, bin);
