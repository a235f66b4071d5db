// A fingerprint of the base geometry a prism shell was computed from. The shell's streams index the
// primitive's vertex and triangle order and were derived from its positions, normals and height-map
// UVs, so any pass that changes one of those leaves the shell wrong (schema README, "Fallback").
// The fingerprint is taken when a file is read and compared when it is written.
import { BufferUtils } from '@gltf-transform/core';

/**
 * 53-bit hash of a byte array (two 32-bit multiply-xor lanes, the "cyrb53" construction). It only has
 * to notice accidental changes made by a pass, not resist an adversary; pure JS, so it runs wherever
 * glTF-Transform runs (Node, browsers, Deno).
 */
export function hashBytes(bytes) {
  let h1 = 0xdeadbeef;
  let h2 = 0x41c6ce57;
  for (let i = 0; i < bytes.length; i++) {
    const b = bytes[i];
    h1 = Math.imul(h1 ^ b, 2654435761);
    h2 = Math.imul(h2 ^ b, 1597334677);
  }
  h1 = Math.imul(h1 ^ (h1 >>> 16), 2246822507) ^ Math.imul(h2 ^ (h2 >>> 13), 3266489909);
  h2 = Math.imul(h2 ^ (h2 >>> 16), 2246822507) ^ Math.imul(h1 ^ (h1 >>> 13), 3266489909);
  return (4294967296 * (2097151 & h2) + (h1 >>> 0)).toString(16);
}

/** Type, component type, normalization, count and a hash of the bytes: equal iff the data is. */
function describeAccessor(accessor) {
  if (!accessor) return 'none';
  const array = accessor.getArray();
  const bytes = array ? BufferUtils.toView(array) : new Uint8Array(0);
  const normalized = accessor.getNormalized() ? 'n' : '';
  return `${accessor.getType()}/${accessor.getComponentType()}${normalized}x${accessor.getCount()}#${hashBytes(bytes)}`;
}

/**
 * The parts of a primitive a shell depends on, each described by value. `texCoord` is the UV set of
 * the height map (the material extension's `texCoord`).
 * @returns {Record<string, string>} part name -> description
 */
export function baseGeometryFingerprint(primitive, texCoord) {
  return {
    mode: String(primitive.getMode()),
    indices: describeAccessor(primitive.getIndices()),
    POSITION: describeAccessor(primitive.getAttribute('POSITION')),
    NORMAL: describeAccessor(primitive.getAttribute('NORMAL')),
    [`TEXCOORD_${texCoord}`]: describeAccessor(primitive.getAttribute(`TEXCOORD_${texCoord}`)),
  };
}

/** Names of the parts that differ between two fingerprints (every part of either). */
export function changedParts(recorded, current) {
  const names = new Set([...Object.keys(recorded), ...Object.keys(current)]);
  return [...names].filter((name) => recorded[name] !== current[name]);
}
