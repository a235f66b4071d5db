// What the C++ side packs for the shaders, in JavaScript: the max-mip buffer, the material
// streams and block, the triangle lists and the shell's box (runtime/src/frame_block.cpp and
// draw_lists.cpp), and the data textures that stand for storage buffers in the ES spelling
// (shaders/core/ppom_lang.h, PPOM_GLSL_ES: element i at texel (i % 2048, i / 2048)).
import { DataTexture, FloatType, NearestFilter, RedFormat, RedIntegerFormat, RGBAFormat, UnsignedByteType, UnsignedIntType, Vector4 } from 'three';
import { openShell } from './plan.js';

export const DATA_WIDTH = 2048; // PPOM_GLES_DATA_WIDTH

/** A Float32Array or Uint32Array as the data texture PPOM_LOAD reads (a 1x1 zero when empty). */
export function dataTexture(values) {
  const float = values instanceof Float32Array;
  const n = Math.max(values.length, 1);
  const width = Math.min(n, DATA_WIDTH), height = Math.ceil(n / DATA_WIDTH);
  const data = float ? new Float32Array(width * height) : new Uint32Array(width * height);
  data.set(values);
  const t = new DataTexture(data, width, height, float ? RedFormat : RedIntegerFormat, float ? FloatType : UnsignedIntType);
  t.internalFormat = float ? 'R32F' : 'R32UI';
  t.minFilter = t.magFilter = NearestFilter;
  t.generateMipmaps = false;
  t.needsUpdate = true;
  return t;
}

/** 1x1 white RGBA8: the texture an absent material slot binds (as the GL backend does). */
export function whiteTexture() {
  const t = new DataTexture(new Uint8Array([255, 255, 255, 255]), 1, 1, RGBAFormat, UnsignedByteType);
  t.needsUpdate = true;
  return t;
}

/**
 * The height map as R32F with its mip levels = the max-mip chain: texel t as t / 65535, the value
 * GL's R16 unorm texture returns (ppom_lang.h, PPOM_GLSL_ES). Nearest filters: the shader fetches and
 * filters itself, so no float filtering is needed; `filtered` (OES_texture_float_linear present)
 * sets GL's LINEAR / LINEAR_MIPMAP_NEAREST and wrap modes for PPOM_GLES_FILTERED_HEIGHTS.
 */
export function heightTexture(map, filtered) {
  const toFloat = (level) => Float32Array.from(level, (t) => t / 65535);
  const [w, h] = [map.width, map.height];
  const t = new DataTexture(toFloat(map.levels[0]), w, h, RedFormat, FloatType);
  t.internalFormat = 'R32F';
  t.mipmaps = map.levels.map((level, k) => ({ data: toFloat(level), width: Math.max(1, w >> k), height: Math.max(1, h >> k) }));
  t.generateMipmaps = false;
  if (filtered) {
    const wrap = [1000, 1001, 1002]; // THREE.RepeatWrapping, ClampToEdgeWrapping, MirroredRepeatWrapping
    t.magFilter = 1006; // LinearFilter
    t.minFilter = 1007; // LinearMipmapNearestFilter
    t.wrapS = wrap[map.wrapS];
    t.wrapT = wrap[map.wrapT];
  } else {
    t.minFilter = 1004; // NearestMipmapNearestFilter: complete with every level given
    t.magFilter = NearestFilter;
  }
  t.needsUpdate = true;
  return t;
}

/** packMaxMip (frame_block.cpp): words 0..31 level offsets, 32..63 sizes, then levels >= 1 two texels a word. */
export function packMaxMip(map) {
  const header = 64, slots = 32;
  const offsets = new Array(slots).fill(0);
  let texels = 0;
  for (let k = 1; k < map.levels.length && k < slots; ++k) {
    offsets[k] = texels;
    texels += map.levels[k].length;
  }
  const out = new Uint32Array(header + ((texels + 1) >> 1));
  for (let k = 0; k < map.levels.length && k < slots; ++k) {
    out[k] = offsets[k];
    out[slots + k] = ((Math.max(1, map.width >> k) & 0xffff) | ((Math.max(1, map.height >> k) & 0xffff) << 16)) >>> 0;
  }
  for (let k = 1; k < map.levels.length && k < slots; ++k)
    map.levels[k].forEach((t, i) => {
      const at = offsets[k] + i;
      out[header + (at >> 1)] |= t << (16 * (at & 1));
    });
  return out;
}

// glTF's material slots in PPOM_MATERIAL_SLOTS order, and three's names for the decoded textures.
export const SLOTS = [
  { info: (m) => m.pbrMetallicRoughness?.baseColorTexture, three: 'map' },
  { info: (m) => m.pbrMetallicRoughness?.metallicRoughnessTexture, three: 'metalnessMap' },
  { info: (m) => m.normalTexture, three: 'normalMap' },
  { info: (m) => m.occlusionTexture, three: 'aoMap' },
  { info: (m) => m.emissiveTexture, three: 'emissiveMap' },
];

const texCoordOf = (info) => info.extensions?.KHR_texture_transform?.texCoord ?? info.texCoord ?? 0;
const uvAttribute = (set) => (set === 0 ? 'uv' : `uv${set}`); // GLTFLoader's names for TEXCOORD_n

function floats(attribute, components, fill) {
  const out = new Float32Array(attribute.count * components);
  for (let i = 0; i < attribute.count; ++i)
    for (let c = 0; c < components; ++c) out[i * components + c] = c < attribute.itemSize ? attribute.getComponent(i, c) : fill;
  return out;
}

/** packMaterialStreams (frame_block.cpp): the slots' UV sets (each set once), COLOR_0, TANGENT. */
export function packMaterialStreams(geometry, material) {
  const parts = [];
  let size = 0;
  const append = (values) => {
    parts.push(values);
    size += values.length;
    return size - values.length;
  };
  const setOffset = new Map();
  const slotOffset = SLOTS.map((slot) => {
    const info = material && slot.info(material);
    if (!info) return -1;
    const set = texCoordOf(info), attribute = geometry.getAttribute(uvAttribute(set));
    if (!attribute) return -1; // UV 0
    if (!setOffset.has(set)) setOffset.set(set, append(floats(attribute, 2, 0)));
    return setOffset.get(set);
  });
  const color = geometry.getAttribute('color');
  const colorOffset = color ? append(floats(color, 4, 1)) : -1;
  const tangent = geometry.getAttribute('tangent');
  const tangentOffset = tangent && material?.normalTexture ? append(floats(tangent, 4, 1)) : -1;
  const values = new Float32Array(size);
  let at = 0;
  for (const p of parts) {
    values.set(p, at);
    at += p.length;
  }
  return { values, slotOffset, colorOffset, tangentOffset };
}

/** makeMaterialBlock (frame_block.cpp): the PpomMaterial uniform for glTF material `m` (null: the default). */
export function materialBlock(m, streams) {
  m = m || {};
  const pbr = m.pbrMetallicRoughness || {};
  const mode = { OPAQUE: 0, MASK: 1, BLEND: 2 }[m.alphaMode ?? 'OPAQUE'] ?? 0;
  const e = m.emissiveFactor || [0, 0, 0];
  let textured = 0;
  SLOTS.forEach((slot, k) => (textured |= slot.info(m) ? 1 << k : 0));
  // KHR_texture_transform as rows (a, b, c): u' = a u + b v + c (frame_block.cpp uvRows).
  const uvRow = [];
  for (const slot of SLOTS) {
    const t = slot.info(m)?.extensions?.KHR_texture_transform || {};
    const [ox, oy] = t.offset || [0, 0], [sx, sy] = t.scale || [1, 1], r = t.rotation || 0;
    const c = Math.cos(r), s = Math.sin(r);
    uvRow.push(new Vector4(c * sx, s * sy, ox, 0), new Vector4(-s * sx, c * sy, oy, 0));
  }
  return {
    baseColor: new Vector4(...(pbr.baseColorFactor || [1, 1, 1, 1])),
    emissive: new Vector4(e[0], e[1], e[2], mode === 1 ? (m.alphaCutoff ?? 0.5) : -1),
    pbr: new Vector4(pbr.metallicFactor ?? 1, pbr.roughnessFactor ?? 1, m.normalTexture?.scale ?? 1, m.occlusionTexture ? (m.occlusionTexture.strength ?? 1) : 0),
    flags: new Vector4(mode, m.doubleSided ? 1 : 0, m.normalTexture ? 1 : 0, textured),
    streams: new Vector4(...streams.slotOffset.slice(0, 4)),
    streams2: new Vector4(streams.slotOffset[4], streams.colorOffset, streams.tangentOffset, 0),
    uvRow,
  };
}

/**
 * drawLists (draw_lists.cpp): every triangle, those without a prism, the shell's object box
 * (every prism corner at both bounds and at w = 0), which decides the inside pass, and the
 * relief's extent, which the relief LOD projects.
 */
export function drawLists(indices, triangleCount, positions, shell, heightScale, heightOffset) {
  const all = new Uint32Array(triangleCount).map((_, t) => t);
  const hasPrism = new Uint8Array(triangleCount);
  for (const t of shell.prismTriangles) hasPrism[t] = 1;
  const flat = all.filter((t) => !hasPrism[t]);
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  const f = Math.fround;
  let reliefExtent = 0; // the farthest any prism's heights reach from the base surface (the relief LOD's extent)
  shell.prismTriangles.forEach((tri, k) => {
    const b = shell.bounds[k];
    const ws = [f(f(heightScale * (b & 0xffff)) / 65535 + heightOffset), f(f(heightScale * (b >>> 16)) / 65535 + heightOffset), 0];
    reliefExtent = Math.max(reliefExtent, Math.abs(ws[0]), Math.abs(ws[1]));
    for (let c = 0; c < 3; ++c) {
      const v = indices[tri * 3 + c];
      for (const w of ws)
        for (let i = 0; i < 3; ++i) {
          const x = f(positions[v * 3 + i] + f(w * shell.extrusion[v * 3 + i]));
          min[i] = Math.min(min[i], x);
          max[i] = Math.max(max[i], x);
        }
    }
  });
  const open = openShell(shell.neighbors);
  const hull = hullIndices(indices, positions, shell, heightScale, heightOffset, open);
  return { all, flat, shellMin: min, shellMax: max, hull, reliefExtent };
}

/**
 * DrawLists::hullIndices (runtime/src/draw_lists.cpp): the boundary hull as an index list, the
 * faces of the 24-vertex draw that are not empty, by hull vertex prism * 24 + slot
 * (ppomHullSlotVertex in shaders/frame/ppom_hull.h), every face with an edge along a vertex line
 * split at the other hull vertices on that line (no T-junctions). WebGL 2 takes a flat varying from
 * a triangle's last vertex, so a split triangle ends with its own prism's vertex (the C++ list
 * starts with it, for Vulkan and Direct3D). `open`: the inner side too.
 */
export function hullIndices(indices, positions, shell, heightScale, heightOffset, open) {
  const prisms = shell.prismTriangles.length;
  if (prisms === 0 || prisms >= Math.floor(0xffffffff / 24)) return new Uint32Array(0);
  const height = (texel) => heightScale * texel / 65535 + heightOffset; // doubles, as the C++ list
  const low = (p) => Math.min(height(shell.bounds[p] & 0xffff), height(shell.bounds[p] >>> 16));
  const high = (p) => Math.max(height(shell.bounds[p] & 0xffff), height(shell.bounds[p] >>> 16));
  const shared = (link) => link < 0xfffffffc;
  const TOP = 0, BOTTOM = 1, FOOT = 2, HEAD = 5;
  const slot = (p, h, c) => p * 24 + 3 * h + c;
  const faces = [];
  const slab = (p, k, bottom, top) => {
    if (!(bottom.w < top.w)) return;
    const k1 = k === 2 ? 0 : k + 1, startToEnd = ((shell.diagonals[p] >>> k) & 1) !== 0;
    const corner = (c) => slot(p, c < 2 ? bottom.h : top.h, c === 0 || c === 3 ? k : k1);
    for (const c of [0, 1, startToEnd ? 2 : 3]) faces.push(corner(c));
    for (const c of [startToEnd ? 0 : 1, 2, 3]) faces.push(corner(c));
  };
  for (let p = 0; p < prisms; ++p) {
    for (let c = 0; c < 3; ++c) faces.push(slot(p, TOP, c));
    for (let k = 0; k < 3; ++k) {
      let foot = { h: BOTTOM, w: low(p) };
      const link = shell.neighbors[p * 3 + k];
      if (shared(link) && high(link >>> 2) > foot.w) foot = { h: FOOT + k, w: high(link >>> 2) };
      slab(p, k, foot, { h: TOP, w: high(p) });
    }
  }
  for (let p = 0; open && p < prisms; ++p) {
    for (const c of [0, 2, 1]) faces.push(slot(p, BOTTOM, c));
    for (let k = 0; k < 3; ++k) {
      const link = shell.neighbors[p * 3 + k];
      if (!shared(link)) continue;
      let head = { h: TOP, w: high(p) };
      if (low(link >>> 2) < head.w) head = { h: HEAD + k, w: low(link >>> 2) };
      slab(p, k, { h: BOTTOM, w: low(p) }, head);
    }
  }
  // The hull vertex's height, and its vertex line (position and direction, bit for bit).
  const heightOf = (s) => {
    const p = Math.floor(s / 24), code = Math.floor((s % 24) / 3);
    if (code === TOP || code === BOTTOM) return code === TOP ? high(p) : low(p);
    const other = shell.neighbors[p * 3 + ((code - FOOT) % 3)] >>> 2;
    return code < HEAD ? Math.max(high(other), low(p)) : Math.min(low(other), high(p));
  };
  const lineIds = new Map(), lineOfVertex = [];
  const lineOf = (s) => {
    const v = indices[shell.prismTriangles[Math.floor(s / 24)] * 3 + ((s % 24) % 3)];
    if (lineOfVertex[v] === undefined) {
      const key = [0, 1, 2].map((i) => Math.fround(positions[v * 3 + i])).concat([0, 1, 2].map((i) => Math.fround(shell.extrusion[v * 3 + i]))).join(',');
      if (!lineIds.has(key)) lineIds.set(key, lineIds.size);
      lineOfVertex[v] = lineIds.get(key);
    }
    return lineOfVertex[v];
  };
  const onLine = new Map(); // line -> Map(height -> lowest slot)
  for (const s of faces) {
    const line = lineOf(s), h = heightOf(s);
    if (!onLine.has(line)) onLine.set(line, new Map());
    const m = onLine.get(line);
    if (!m.has(h) || s < m.get(h)) m.set(h, s);
  }
  const sorted = new Map();
  const heightsOn = (line) => {
    if (!sorted.has(line)) sorted.set(line, [...onLine.get(line).entries()].sort((a, b) => a[0] - b[0]));
    return sorted.get(line);
  };
  const out = [];
  for (let t = 0; t + 2 < faces.length; t += 3) {
    const v = faces.slice(t, t + 3);
    let edge = -1;
    for (let e = 0; e < 3 && edge < 0; ++e)
      if (lineOf(v[e]) === lineOf(v[(e + 1) % 3]) && heightOf(v[e]) !== heightOf(v[(e + 1) % 3])) edge = e;
    if (edge < 0) { out.push(...v); continue; }
    const from = v[edge], to = v[(edge + 1) % 3], apex = v[(edge + 2) % 3];
    const h0 = heightOf(from), h1 = heightOf(to), lo = Math.min(h0, h1), hi = Math.max(h0, h1);
    const between = heightsOn(lineOf(from)).filter(([h]) => h > lo && h < hi).map(([, s]) => s);
    if (!between.length) { out.push(...v); continue; }
    const chain = [from, ...(h0 < h1 ? between : between.reverse()), to];
    for (let k = 0; k + 1 < chain.length; ++k) out.push(chain[k], chain[k + 1], apex);
  }
  return new Uint32Array(out);
}
