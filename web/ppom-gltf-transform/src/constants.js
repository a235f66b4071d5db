// The names and layout of PPOM_prism_shell versions 1 and 2, as schemas/PPOM_prism_shell/README.md
// defines them (runtime/include/ppom/format.h is the C++ twin).
import { Accessor } from '@gltf-transform/core';

export const PPOM_PRISM_SHELL = 'PPOM_prism_shell';

/**
 * The newest format version this package reads and writes. Version 2 adds R8_UNORM levels; a file
 * is written as version 1 when none of its height maps uses them, as the cooker does.
 */
export const FORMAT_VERSION = 2;
export const FORMAT_VERSION_R16_ONLY = 1;

/** Level texel formats: little-endian uint16, t / 65535; and (version 2) one byte, v / 255. */
export const HEIGHT_FORMAT_R16_UNORM = 'R16_UNORM';
export const HEIGHT_FORMAT_R8_UNORM = 'R8_UNORM';

/** glTF sampler wrap modes, the values `wrapS`/`wrapT` may take. */
export const WrapMode = Object.freeze({ CLAMP_TO_EDGE: 33071, MIRRORED_REPEAT: 33648, REPEAT: 10497 });

/** Property types of this package's ExtensionProperty classes. */
export const PropertyTypeName = Object.freeze({
  PRISM_SHELL: 'PPOMPrismShell',
  PRISM_SHELL_MATERIAL: 'PPOMPrismShellMaterial',
  HEIGHT_MAP: 'PPOMHeightMap',
});

/**
 * Buffer-view usage of the shell's accessors. Every accessor gets its own usage group
 * (`PPOM_prism_shell:<n>`), because the format wants one tightly packed buffer view per accessor and
 * glTF-Transform packs accessors of one usage group into a single buffer view.
 */
export const PRISM_SHELL_USAGE = 'PPOM_prism_shell';

/**
 * The five per-primitive streams: accessor type, component type, and what their count must equal
 * (`vertices`: the POSITION count; `prisms`: the common count of the per-prism streams).
 */
export const STREAMS = Object.freeze([
  { key: 'extrusion', type: Accessor.Type.VEC3, componentType: Accessor.ComponentType.FLOAT, count: 'vertices' },
  { key: 'prismTriangles', type: Accessor.Type.SCALAR, componentType: Accessor.ComponentType.UNSIGNED_INT, count: 'prisms' },
  { key: 'heightBounds', type: Accessor.Type.VEC2, componentType: Accessor.ComponentType.UNSIGNED_SHORT, count: 'prisms' },
  { key: 'neighbors', type: Accessor.Type.VEC3, componentType: Accessor.ComponentType.UNSIGNED_INT, count: 'prisms' },
  { key: 'slabDiagonals', type: Accessor.Type.SCALAR, componentType: Accessor.ComponentType.UNSIGNED_BYTE, count: 'prisms' },
]);

/** Level k + 1 of a max-mip chain is max(1, floor(w / 2)) x max(1, floor(h / 2)), down to 1 x 1. */
export function levelSizes(width, height) {
  const sizes = [[width, height]];
  while (width > 1 || height > 1) {
    width = Math.max(1, Math.floor(width / 2));
    height = Math.max(1, Math.floor(height / 2));
    sizes.push([width, height]);
  }
  return sizes;
}
