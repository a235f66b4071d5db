// Reading a written .glb back without glTF-Transform, so the tests check the bytes as every other
// consumer sees them, and the extension resolved by value (indices replaced by what they name).
import assert from 'node:assert/strict';
import { PPOM_PRISM_SHELL, STREAMS } from '../../src/index.js';

const COMPONENT_SIZE = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

export function parseGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  assert.equal(view.getUint32(0, true), 0x46546c67, 'not a GLB');
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const binStart = 20 + jsonLength;
  const bin = binStart < bytes.byteLength ? bytes.subarray(binStart + 8, binStart + 8 + view.getUint32(binStart, true)) : null;
  return { json, bin };
}

function bufferViewBytes({ json, bin }, index) {
  const def = json.bufferViews[index];
  assert.equal(def.buffer, 0, 'one GLB buffer');
  const start = def.byteOffset ?? 0;
  return bin.subarray(start, start + def.byteLength);
}

export function elementSize(accessorDef) {
  return COMPONENTS[accessorDef.type] * COMPONENT_SIZE[accessorDef.componentType];
}

/** A tightly packed accessor (the shell's streams) as its description and its bytes. */
function resolveStream(glb, index) {
  const def = glb.json.accessors[index];
  const view = bufferViewBytes(glb, def.bufferView);
  const start = def.byteOffset ?? 0;
  return {
    type: def.type,
    componentType: def.componentType,
    count: def.count,
    normalized: def.normalized ?? false,
    bytes: Buffer.from(view.subarray(start, start + def.count * elementSize(def))),
  };
}

/**
 * The extension with every index replaced by value: level bytes, material objects in material order,
 * primitive streams as type + bytes. Equal for two files iff they hold the same shell.
 */
export function resolvedExtension(glb) {
  const { json } = glb;
  const root = json.extensions?.[PPOM_PRISM_SHELL] ?? null;
  const heightMaps = (root?.heightMaps ?? []).map(({ levels, ...rest }) => ({
    ...rest,
    levels: levels.map(({ bufferView, ...extra }) => ({ ...extra, bytes: Buffer.from(bufferViewBytes(glb, bufferView)) })),
  }));
  const materials = (json.materials ?? []).map((m) => m.extensions?.[PPOM_PRISM_SHELL] ?? null);
  const primitives = (json.meshes ?? []).flatMap((mesh) =>
    mesh.primitives.map((p) => {
      const def = p.extensions?.[PPOM_PRISM_SHELL];
      if (!def) return null;
      return Object.fromEntries(Object.entries(def).map(([key, value]) =>
        [key, STREAMS.some((s) => s.key === key) ? resolveStream(glb, value) : value]));
    }));
  return { version: root?.version ?? null, rootExtras: root?.extras ?? null, heightMaps, materials, primitives };
}

/** True when the file mentions the extension anywhere (extensionsUsed, root, materials, primitives). */
export function mentionsExtension({ json }) {
  return JSON.stringify(json).includes(PPOM_PRISM_SHELL);
}

/**
 * The layout the format asks for and ppom-cook writes: each stream alone in a buffer view without
 * byteStride and of exact byteLength; each level view exactly 2 * w * h bytes (R16_UNORM) or w * h
 * (R8_UNORM); all 4-byte aligned.
 */
export function assertShellLayout(glb) {
  const { json } = glb;
  const root = json.extensions[PPOM_PRISM_SHELL];
  for (const map of root.heightMaps) {
    let [w, h] = [map.width, map.height];
    const texelBytes = map.format === 'R8_UNORM' ? 1 : 2;
    if (texelBytes === 1) assert.equal(root.version, 2, 'R8_UNORM levels in a version-2 file');
    else if (root.heightMaps.every((m) => m.format === 'R16_UNORM')) assert.equal(root.version, 1, 'version 1 where nothing of 2 is used');
    for (const { bufferView } of map.levels) {
      const view = json.bufferViews[bufferView];
      assert.equal(view.byteLength, texelBytes * w * h, `level ${w}x${h} byteLength`);
      assert.equal((view.byteOffset ?? 0) % 4, 0, `level ${w}x${h} alignment`);
      assert.equal(view.byteStride, undefined);
      [w, h] = [Math.max(1, w >> 1), Math.max(1, h >> 1)];
    }
  }
  for (const mesh of json.meshes) {
    for (const primitive of mesh.primitives) {
      const def = primitive.extensions?.[PPOM_PRISM_SHELL];
      if (!def) continue;
      for (const { key } of STREAMS) {
        const accessor = json.accessors[def[key]];
        const view = json.bufferViews[accessor.bufferView];
        assert.equal(accessor.byteOffset ?? 0, 0, `${key} starts its buffer view`);
        assert.equal(accessor.sparse, undefined, `${key} is not sparse`);
        assert.equal(view.byteStride, undefined, `${key} has no byteStride`);
        assert.equal(view.byteLength, accessor.count * elementSize(accessor), `${key} byteLength is exact`);
        assert.equal((view.byteOffset ?? 0) % 4, 0, `${key} alignment`);
      }
    }
  }
}
