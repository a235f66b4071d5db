// The rule that keeps a written shell right: a shell is written only for a primitive whose base
// geometry (mode, indices, POSITION, NORMAL, the height map's TEXCOORD) is, value for value, the one
// it was read with, whose material still carries the material extension, and whose streams still have
// the format's types and counts. Every other shell is detached, with a warning naming the primitive.
import { Primitive, PropertyType } from '@gltf-transform/core';
import { PPOM_PRISM_SHELL, PropertyTypeName, STREAMS } from './constants.js';
import { baseGeometryFingerprint, changedParts } from './fingerprint.js';
import { describePrimitive } from './describe.js';

// Compression that glTF-Transform applies while writing, which the document's arrays do not show:
const INCOMPATIBLE_COMPRESSION = {
  // Draco re-encodes the primitive and its encoder reorders vertices and triangles, so the shell's
  // indices into them would point at other vertices.
  KHR_draco_mesh_compression: 'reorders vertices and triangles when it encodes',
  // meshopt compresses every accessor's buffer view, the shell's too, with the encoder's filters;
  // that this is lossless for the shell's streams is not checked yet.
  EXT_meshopt_compression: "would compress the shell's streams too, which is not checked to be lossless",
};

function streamProblem(primitive, shell) {
  const vertices = primitive.getAttribute('POSITION')?.getCount();
  let prisms = null;
  for (const layout of STREAMS) {
    const accessor = shell.getStream(layout.key);
    if (!accessor) return `its ${layout.key} stream is missing`;
    if (accessor.getType() !== layout.type || accessor.getComponentType() !== layout.componentType || accessor.getNormalized()) {
      return `its ${layout.key} stream is no longer ${layout.type} of component type ${layout.componentType}, not normalized`;
    }
    const count = accessor.getCount();
    if (layout.count === 'vertices' && count !== vertices) return `its ${layout.key} count ${count} differs from the vertex count ${vertices}`;
    if (layout.count === 'prisms') {
      prisms ??= count;
      if (count !== prisms) return `its ${layout.key} count ${count} differs from the prism count ${prisms}`;
    }
  }
  return null;
}

/**
 * prune() removes every TEXCOORD_<n> that no texture of the material samples, and the height map is
 * not a texture: put the attribute back when its slot is still empty (the fingerprint then checks that
 * it is the data the shell was cooked with).
 */
function restoreHeightMapUV(document, primitive, shell) {
  const material = primitive.getMaterial()?.getExtension(PPOM_PRISM_SHELL);
  const uv = shell.getHeightMapUV();
  if (!material || !uv) return;
  const semantic = `TEXCOORD_${material.getTexCoord()}`;
  if (primitive.getAttribute(semantic)) return;
  primitive.setAttribute(semantic, uv);
  document.getLogger().info(`${PPOM_PRISM_SHELL}: ${describePrimitive(document, primitive)}: ${semantic}, which the height map samples, was removed; restored.`);
}

/**
 * After a pass swapped the UV accessor for another with the same data (the fingerprint held), the
 * shell follows it, so the old accessor is not kept alive, and written, by the shell's reference alone.
 */
function followHeightMapUV(primitive, shell) {
  const current = primitive.getAttribute(`TEXCOORD_${primitive.getMaterial().getExtension(PPOM_PRISM_SHELL).getTexCoord()}`);
  const previous = shell.getHeightMapUV();
  if (previous === current) return;
  shell.setHeightMapUV(current);
  if (previous && previous.listParents().every((parent) => parent.propertyType === PropertyType.ROOT)) previous.dispose();
}

/**
 * glTF-Transform keeps every accessor's full array and writes a sparse one as "sparse" only on request
 * (sparse()); the format wants plain streams, so a stream marked sparse is written dense, unchanged.
 */
function writeStreamsDense(shell) {
  for (const accessor of shell.listStreams()) if (accessor.getSparse()) accessor.setSparse(false);
}

/** Why `shell` cannot be written on `primitive`, or null when it can. */
export function shellProblem(document, primitive, shell) {
  const compression = document.getRoot().listExtensionsUsed().find((ext) => ext.extensionName in INCOMPATIBLE_COMPRESSION);
  if (compression) return `${compression.extensionName} ${INCOMPATIBLE_COMPRESSION[compression.extensionName]}`;
  if (primitive.getMode() !== Primitive.Mode.TRIANGLES) return 'it is no longer a triangle list';
  const material = primitive.getMaterial()?.getExtension(PPOM_PRISM_SHELL);
  if (!material) return `its material carries no ${PPOM_PRISM_SHELL} object`;
  const heightMap = material.getHeightMap();
  if (!heightMap || heightMap.listLevels().length === 0) return 'its material has no height map';
  const recorded = shell.getBaseGeometry();
  if (recorded) {
    const changed = changedParts(recorded, baseGeometryFingerprint(primitive, material.getTexCoord()));
    if (changed.length) return `its ${changed.join(', ')} changed since it was read`;
  }
  return streamProblem(primitive, shell);
}

/** Disposes the shell and those of its accessors nothing else uses. */
function disposeShell(shell) {
  const accessors = [...shell.listStreams(), shell.getHeightMapUV()].filter(Boolean);
  shell.dispose();
  for (const accessor of accessors) {
    if (accessor.listParents().every((parent) => parent.propertyType === PropertyType.ROOT)) accessor.dispose();
  }
}

/**
 * Applies the rule to every prism shell of `document`: detaches stale shells (or throws, with
 * `refuse`), disposes shells left on no primitive and accessors only they used. The writer runs it.
 * @returns {{primitive: Primitive, shell: PrismShell}[]} the shells that will be written
 */
export function applyStaleShellRule(document, { refuse = false } = {}) {
  const logger = document.getLogger();
  const extension = document.getRoot().listExtensionsUsed().find((ext) => ext.extensionName === PPOM_PRISM_SHELL);
  if (!extension) return [];
  const kept = [];
  const problems = [];
  const shells = extension.listProperties().filter((p) => p.propertyType === PropertyTypeName.PRISM_SHELL);
  for (const shell of shells) {
    const primitives = shell.listParents().filter((parent) => parent instanceof Primitive);
    if (primitives.length === 0) {
      // A pass removed or replaced the primitive (join, or prune of an unused mesh).
      logger.warn(`${PPOM_PRISM_SHELL}: the prism shell read from ${shell.getOrigin() || 'a primitive'} is on no primitive any more; dropped.`);
      disposeShell(shell);
      continue;
    }
    for (const primitive of primitives) {
      restoreHeightMapUV(document, primitive, shell);
      const problem = shellProblem(document, primitive, shell);
      if (!problem) {
        writeStreamsDense(shell);
        followHeightMapUV(primitive, shell);
        kept.push({ primitive, shell });
        continue;
      }
      const message = `${PPOM_PRISM_SHELL}: ${describePrimitive(document, primitive)}: ${problem}`;
      if (refuse) {
        problems.push(message);
        continue;
      }
      logger.warn(`${message}; its prism shell is dropped (the base mesh is written without relief).`);
      primitive.setExtension(PPOM_PRISM_SHELL, null);
    }
    if (!refuse && shell.listParents().every((parent) => !(parent instanceof Primitive))) disposeShell(shell);
  }
  if (problems.length) throw new Error(`Refusing to write stale prism shells:\n${problems.join('\n')}`);
  return kept;
}

/**
 * The rule as a glTF-Transform transform, for `document.transform(..., dropStalePrismShells())`.
 * Writing applies it anyway; run it as the last transform when the output uses EXT_meshopt_compression,
 * whose writer step runs before this extension's and would otherwise keep a dropped shell's streams as
 * unused (compressed) accessors.
 */
export function dropStalePrismShells(options = {}) {
  return (document) => {
    applyStaleShellRule(document, options);
  };
}
