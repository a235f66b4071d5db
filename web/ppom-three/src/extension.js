// Reading PPOM_prism_shell (schemas/PPOM_prism_shell/README.md) through GLTFLoader's parser, and the
// checks the C++ runtime makes before it draws a shell (runtime/src/load.cpp, validate.cpp). Every
// byte comes through parser.getDependency ('accessor' for the five streams, 'bufferView' for the
// height levels), so whatever the loader decodes for the base mesh it decodes here too
// (EXT_meshopt_compression views of ppom-cook --meshopt, with the loader's setMeshoptDecoder).
// A failed check throws ShellProblem; the plugin then leaves the primitive as three loaded it.

export const EXTENSION = 'PPOM_prism_shell';
export const FORMAT_VERSION = 2; // the newest this reader takes; version 1 too (runtime/include/ppom/format.h)
export const OLDEST_FORMAT_VERSION = 1;

// runtime/include/ppom/format.h
const NEIGHBOR_SENTINELS = 0xfffffffc; // links are below it; 0xFFFFFFFD flat, ...FE non-manifold, ...FF boundary
const MAX_PRISMS = 2 ** 30 - 1;
const DIAGONAL_BITS = 7;
const WRAP = { 10497: 0, 33071: 1, 33648: 2 }; // glTF wrap code -> the shaders' wrap mode (ppomWrap)
const STREAMS = [
  { key: 'extrusion', type: 'VEC3', componentType: 5126, perVertex: true },
  { key: 'prismTriangles', type: 'SCALAR', componentType: 5125 },
  { key: 'heightBounds', type: 'VEC2', componentType: 5123 },
  { key: 'neighbors', type: 'VEC3', componentType: 5125 },
  { key: 'slabDiagonals', type: 'SCALAR', componentType: 5121 },
];

export class ShellProblem extends Error {}
const fail = (message) => {
  throw new ShellProblem(message);
};

/** Level k + 1 is max(1, floor(w / 2)) x max(1, floor(h / 2)), down to 1 x 1. */
function levelSizes(width, height) {
  const sizes = [[width, height]];
  while (width > 1 || height > 1) {
    width = Math.max(1, width >> 1);
    height = Math.max(1, height >> 1);
    sizes.push([width, height]);
  }
  return sizes;
}

/**
 * Height map `index` of the root object: { width, height, wrapS, wrapT, levels: [Uint16Array] }.
 * R8_UNORM levels (version 2, 8-bit sources) are widened to 16-bit units, v * 257, as the C++
 * loader does: everything after this reads one format.
 */
export async function loadHeightMap(parser, root, index) {
  const def = root.heightMaps?.[index];
  const where = `heightMaps[${index}]`;
  if (!def) fail(`${where} does not exist`);
  const r8 = def.format === 'R8_UNORM';
  if (!r8 && def.format !== 'R16_UNORM') fail(`${where}: format ${def.format} is neither R16_UNORM nor R8_UNORM`);
  if (r8 && root.version < 2) fail(`${where}: R8_UNORM levels need format version 2`);
  const texelBytes = r8 ? 1 : 2;
  if (!(def.width >= 1 && def.height >= 1 && Number.isInteger(def.width) && Number.isInteger(def.height)))
    fail(`${where}: bad size ${def.width} x ${def.height}`);
  if (!(def.wrapS in WRAP) || !(def.wrapT in WRAP)) fail(`${where}: wrap modes ${def.wrapS}, ${def.wrapT} are not glTF's`);
  const sizes = levelSizes(def.width, def.height);
  if (!Array.isArray(def.levels) || def.levels.length !== sizes.length)
    fail(`${where}: ${def.levels?.length} levels, the chain down to 1 x 1 has ${sizes.length}`);
  const levels = [];
  for (let k = 0; k < sizes.length; ++k) {
    const [w, h] = sizes[k];
    const view = parser.json.bufferViews?.[def.levels[k].bufferView];
    if (!view || view.byteLength !== texelBytes * w * h || view.byteStride)
      fail(`${where}: level ${k} is not a tight ${w} x ${h} ${def.format} buffer view`);
    const bytes = await parser.getDependency('bufferView', def.levels[k].bufferView);
    // GLTFLoader slices what the buffer has: a truncated file gives a shorter view, not an error.
    if (bytes.byteLength !== texelBytes * w * h)
      fail(`${where}: level ${k} has ${bytes.byteLength} of ${texelBytes * w * h} bytes (truncated file?)`);
    levels.push(r8 ? Uint16Array.from(new Uint8Array(bytes), (v) => v * 257) : new Uint16Array(bytes.slice(0)));
  }
  return { width: def.width, height: def.height, wrapS: WRAP[def.wrapS], wrapT: WRAP[def.wrapT], levels };
}

async function loadStream(parser, def, stream, vertexCount, where) {
  const index = def[stream.key];
  const accessor = parser.json.accessors?.[index];
  if (!accessor) fail(`${where}: ${stream.key} names accessor ${index}, which does not exist`);
  if (accessor.type !== stream.type || accessor.componentType !== stream.componentType || accessor.normalized || accessor.sparse)
    fail(`${where}: ${stream.key} (accessor ${index}) is not a plain ${stream.type} of component type ${stream.componentType}`);
  if (stream.perVertex && accessor.count !== vertexCount) fail(`${where}: ${stream.key} count ${accessor.count} differs from the vertex count ${vertexCount}`);
  let attribute;
  try {
    attribute = await parser.getDependency('accessor', index);
  } catch (e) {
    fail(`${where}: ${stream.key} (accessor ${index}) cannot be read: ${e.message} (truncated file?)`);
  }
  return attribute.array;
}

/**
 * The shell of a primitive, checked: { prismTriangles, bounds (lo | hi << 16 per prism),
 * diagonals, neighbors, extrusion (Float32Array) }. `triangleCount`, `vertexCount`: the base mesh's.
 */
export async function loadShell(parser, def, triangleCount, vertexCount, where) {
  const s = {};
  for (const stream of STREAMS) s[stream.key] = await loadStream(parser, def, stream, vertexCount, where);
  const prisms = s.prismTriangles.length;
  if (s.heightBounds.length !== 2 * prisms || s.neighbors.length !== 3 * prisms || s.slabDiagonals.length !== prisms)
    fail(`${where}: the per-prism streams have different counts`);
  if (prisms > MAX_PRISMS) fail(`${where}: too many prisms`);
  for (let k = 0; k < prisms; ++k) {
    const t = s.prismTriangles[k];
    if (t >= triangleCount) fail(`${where}: prism triangle out of range at prism ${k}`);
    if (k > 0 && t <= s.prismTriangles[k - 1]) fail(`${where}: prism triangles not ascending at prism ${k}`);
    if (s.heightBounds[2 * k] > s.heightBounds[2 * k + 1]) fail(`${where}: height bounds with lo > hi at prism ${k}`);
    if (s.slabDiagonals[k] > DIAGONAL_BITS) fail(`${where}: diagonal bits out of range at prism ${k}`);
    for (let e = 0; e < 3; ++e) {
      const link = s.neighbors[3 * k + e];
      if (link >= NEIGHBOR_SENTINELS) {
        if (link === NEIGHBOR_SENTINELS) fail(`${where}: neighbor value is neither a link nor a sentinel at prism ${k}`);
        continue;
      }
      const q = link >>> 2, qe = link & 3;
      if (q >= prisms || qe > 2) fail(`${where}: neighbor link out of range at prism ${k}`);
      if (s.neighbors[3 * q + qe] !== ((k << 2) | e) >>> 0) fail(`${where}: neighbor links not symmetric at prism ${k}`);
    }
  }
  return {
    extrusion: s.extrusion,
    prismTriangles: s.prismTriangles,
    // Two uint16 per prism, little-endian: as one uint32, lo | hi << 16 (the shaders' bBounds).
    bounds: new Uint32Array(s.heightBounds.buffer.slice(s.heightBounds.byteOffset, s.heightBounds.byteOffset + 4 * prisms)),
    diagonals: Uint32Array.from(s.slabDiagonals),
    neighbors: s.neighbors,
  };
}

/** The material object: { heightMap, heightScale, heightOffset, texCoord, uvTransform }. */
export function readShellMaterial(def, where) {
  const number = (v, name) => {
    if (typeof v !== 'number' || !Number.isFinite(v)) fail(`${where}: ${name} is not a number`);
    return v;
  };
  if (!Number.isInteger(def.heightMap) || def.heightMap < 0) fail(`${where}: heightMap is not an index`);
  const t = def.uvTransform;
  if (t && (t.offset?.length !== 2 || t.scale?.length !== 2)) fail(`${where}: malformed uvTransform`);
  return {
    heightMap: def.heightMap,
    heightScale: number(def.heightScale, 'heightScale'),
    heightOffset: number(def.heightOffset, 'heightOffset'),
    texCoord: Number.isInteger(def.texCoord) && def.texCoord >= 0 ? def.texCoord : fail(`${where}: texCoord is not a set index`),
    uvTransform: { offset: t ? t.offset : [0, 0], rotation: t?.rotation ?? 0, scale: t ? t.scale : [1, 1] },
  };
}
