// Writing: the kept shells (stale-shells.js) and what they use, as extension objects whose indices
// are those of the output. Runs in three of glTF-Transform's writer steps (see ppom-prism-shell.js).
import { BufferUtils } from '@gltf-transform/core';
import {
  PPOM_PRISM_SHELL, FORMAT_VERSION, FORMAT_VERSION_R16_ONLY, HEIGHT_FORMAT_R8_UNORM, PRISM_SHELL_USAGE, PropertyTypeName, STREAMS,
} from './constants.js';

function withExtras(def, extras) {
  if (extras && Object.keys(extras).length) def.extras = extras;
  return def;
}

/** The material extension objects and height maps the kept shells use, height maps in read order. */
export function usedByShells(extension, kept) {
  const materials = new Set(kept.map(({ primitive }) => primitive.getMaterial().getExtension(PPOM_PRISM_SHELL)));
  const used = new Set([...materials].map((material) => material.getHeightMap()));
  const heightMaps = extension.listProperties().filter((p) => p.propertyType === PropertyTypeName.HEIGHT_MAP && used.has(p));
  return { materials, heightMaps };
}

/**
 * Gives every shell accessor a usage group of its own, so that the writer puts it alone in a buffer
 * view without byteStride, as the format requires (its default would pack all "other" accessors into
 * one buffer view).
 */
export function assignStreamUsage(context, kept) {
  const assigned = new Set();
  for (const { shell } of kept) {
    for (const accessor of shell.listStreams()) {
      if (assigned.has(accessor)) continue;
      context.addAccessorToUsageGroup(accessor, `${PRISM_SHELL_USAGE}:${assigned.size}`);
      assigned.add(accessor);
    }
  }
}

/**
 * Queues the height levels as buffer views of their buffer. Each is padded to 4 bytes so the next
 * one starts 4-aligned (as ppom-cook writes them; 16-bit texels need at least 2); write() then sets
 * each view's byteLength back to the exact 2 * w * h.
 * @returns {Map<HeightMap, Uint8Array[]>} the queued (padded) arrays, the keys of otherBufferViewsIndexMap
 */
export function queueHeightLevels(document, context, heightMaps) {
  const queued = new Map();
  for (const heightMap of heightMaps) {
    const buffer = heightMap.getBuffer() ?? document.getRoot().listBuffers()[0];
    if (!buffer) throw new Error(`${PPOM_PRISM_SHELL}: height levels need a Buffer, and the document has none.`);
    const views = context.otherBufferViews.get(buffer) ?? [];
    context.otherBufferViews.set(buffer, views);
    const padded = heightMap.listLevels().map((level) => {
      const copy = new Uint8Array(BufferUtils.padNumber(level.byteLength));
      copy.set(level);
      views.push(copy);
      return copy;
    });
    queued.set(heightMap, padded);
  }
  return queued;
}

function heightMapDef(context, heightMap, padded) {
  const json = context.jsonDoc.json;
  const levelExtras = heightMap.listLevelExtras();
  const levels = heightMap.listLevels().map((level, k) => {
    const index = context.otherBufferViewsIndexMap.get(padded[k]);
    json.bufferViews[index].byteLength = level.byteLength;
    return withExtras({ bufferView: index }, levelExtras[k]);
  });
  return withExtras({
    width: heightMap.getWidth(),
    height: heightMap.getHeight(),
    format: heightMap.getFormat(),
    wrapS: heightMap.getWrapS(),
    wrapT: heightMap.getWrapT(),
    levels,
  }, heightMap.getExtras());
}

function materialDef(material, heightMapIndex) {
  const def = {
    heightMap: heightMapIndex.get(material.getHeightMap()),
    heightScale: material.getHeightScale(),
    heightOffset: material.getHeightOffset(),
    texCoord: material.getTexCoord(),
  };
  if (material.getUVTransform()) def.uvTransform = material.getUVTransform();
  return withExtras(def, material.getExtras());
}

/** The stream's buffer view is its own (assignStreamUsage); trim the writer's 4-byte padding off it. */
function exactStreamIndex(context, accessor) {
  const index = context.accessorIndexMap.get(accessor);
  const accessorDef = context.jsonDoc.json.accessors[index];
  const exact = accessor.getCount() * accessor.getElementSize() * accessor.getComponentSize();
  if (!accessorDef.byteOffset) context.jsonDoc.json.bufferViews[accessorDef.bufferView].byteLength = exact;
  return index;
}

function primitiveDef(context, shell) {
  const def = {};
  for (const { key } of STREAMS) def[key] = exactStreamIndex(context, shell.getStream(key));
  return withExtras(def, shell.getExtras());
}

/** Writes root, material and primitive objects; without kept shells, no trace of the extension. */
export function writePrismShell(document, extension, context, kept, queuedLevels, rootExtras) {
  const json = context.jsonDoc.json;
  if (kept.length === 0) {
    json.extensionsUsed = (json.extensionsUsed || []).filter((name) => name !== PPOM_PRISM_SHELL);
    return;
  }
  const { materials, heightMaps } = usedByShells(extension, kept);
  const heightMapIndex = new Map(heightMaps.map((heightMap, i) => [heightMap, i]));

  json.extensions ||= {};
  json.extensions[PPOM_PRISM_SHELL] = withExtras({
    // Version 1 where nothing of version 2 (R8_UNORM levels) is written, so version-1 readers keep it.
    version: heightMaps.some((h) => h.getFormat() === HEIGHT_FORMAT_R8_UNORM) ? FORMAT_VERSION : FORMAT_VERSION_R16_ONLY,
    heightMaps: heightMaps.map((heightMap) => heightMapDef(context, heightMap, queuedLevels.get(heightMap))),
  }, rootExtras);

  for (const material of document.getRoot().listMaterials()) {
    const shellMaterial = material.getExtension(PPOM_PRISM_SHELL);
    if (!materials.has(shellMaterial)) continue;
    const def = json.materials[context.materialIndexMap.get(material)];
    def.extensions ||= {};
    def.extensions[PPOM_PRISM_SHELL] = materialDef(shellMaterial, heightMapIndex);
  }

  const keptPrimitives = new Map(kept.map(({ primitive, shell }) => [primitive, shell]));
  for (const mesh of document.getRoot().listMeshes()) {
    const meshDef = json.meshes[context.meshIndexMap.get(mesh)];
    mesh.listPrimitives().forEach((primitive, i) => {
      const shell = keptPrimitives.get(primitive);
      if (!shell) return;
      const def = meshDef.primitives[i];
      def.extensions ||= {};
      def.extensions[PPOM_PRISM_SHELL] = primitiveDef(context, shell);
    });
  }
}
