// Reading: the root, material and primitive extension objects into properties. Index references
// become property references (accessors, height maps); the height levels' buffer views become bytes.
import { PPOM_PRISM_SHELL, FORMAT_VERSION, FORMAT_VERSION_R16_ONLY, STREAMS } from './constants.js';
import { baseGeometryFingerprint } from './fingerprint.js';
import { describeMeshPrimitive } from './describe.js';

/** Nested `extensions` are dropped: indices inside them could not be re-mapped when writing. */
function warnNestedExtensions(def, where, logger) {
  if (def.extensions && Object.keys(def.extensions).length) {
    logger.warn(`${PPOM_PRISM_SHELL}: ${where}: nested extensions (${Object.keys(def.extensions).join(', ')}) are not kept.`);
  }
}

/** Keeps `extras` as they are (plain JSON). */
function carryExtras(def, property, where, logger) {
  if (def.extras !== undefined) property.setExtras(def.extras);
  warnNestedExtensions(def, where, logger);
}

function readHeightMap(extension, context, def, index, logger) {
  const json = context.jsonDoc.json;
  const heightMap = extension.createHeightMap()
    .setWidth(def.width)
    .setHeight(def.height)
    .setFormat(def.format)
    .setWrapS(def.wrapS)
    .setWrapT(def.wrapT);
  const levels = def.levels || [];
  // A copy of each level: the reader's views alias the input buffer, which passes may not expect.
  heightMap.setLevels(levels.map((level) => context.bufferViews[level.bufferView].slice()));
  heightMap.setLevelExtras(levels.map((level) => level.extras ?? {}));
  const firstView = levels.length ? json.bufferViews[levels[0].bufferView] : null;
  if (firstView) heightMap.setBuffer(context.buffers[firstView.buffer]);
  levels.forEach((level, k) => warnNestedExtensions(level, `height map ${index} level ${k}`, logger));
  carryExtras(def, heightMap, `height map ${index}`, logger);
  return heightMap;
}

function readMaterial(extension, def, heightMaps, materialIndex, logger) {
  const heightMap = heightMaps[def.heightMap];
  if (!heightMap) {
    logger.warn(`${PPOM_PRISM_SHELL}: materials[${materialIndex}] names height map ${def.heightMap}, which does not exist; ignored.`);
    return null;
  }
  const material = extension.createPrismShellMaterial()
    .setHeightMap(heightMap)
    .setHeightScale(def.heightScale)
    .setHeightOffset(def.heightOffset)
    .setTexCoord(def.texCoord ?? 0)
    .setUVTransform(def.uvTransform ?? null);
  carryExtras(def, material, `materials[${materialIndex}]`, logger);
  return material;
}

function readPrimitive(extension, context, def, primitive, texCoord, origin, logger) {
  const shell = extension.createPrismShell();
  for (const { key } of STREAMS) {
    const accessor = context.accessors[def[key]];
    if (!accessor) {
      logger.warn(`${PPOM_PRISM_SHELL}: ${origin}: ${key} names accessor ${def[key]}, which does not exist; shell ignored.`);
      shell.dispose();
      return null;
    }
    shell.setStream(key, accessor);
  }
  // The UV reference lets a shell put back the height map's UVs that prune() removed. Not in a Draco
  // document: glTF-Transform's Draco writer refuses compressed accessors with a parent other than
  // their primitive, and the shell is dropped there anyway (stale-shells.js).
  if (!context.jsonDoc.json.extensionsUsed?.includes('KHR_draco_mesh_compression')) {
    shell.setHeightMapUV(primitive.getAttribute(`TEXCOORD_${texCoord}`));
  }
  shell.setBaseGeometry(baseGeometryFingerprint(primitive, texCoord));
  shell.setOrigin(origin);
  carryExtras(def, shell, origin, logger);
  return shell;
}

/**
 * Reads the whole extension from `context` into `extension`'s document. A version other than 1 or 2
 * means the whole extension is ignored (the spec's MUST), with a warning.
 */
export function readPrismShell(extension, context, logger) {
  const json = context.jsonDoc.json;
  const rootDef = json.extensions?.[PPOM_PRISM_SHELL];
  if (!rootDef) return;
  if (!(Number.isInteger(rootDef.version) && rootDef.version >= FORMAT_VERSION_R16_ONLY && rootDef.version <= FORMAT_VERSION)) {
    logger.warn(`${PPOM_PRISM_SHELL}: format version ${rootDef.version} is not ${FORMAT_VERSION_R16_ONLY} to ${FORMAT_VERSION}; the prism shell is ignored.`);
    return;
  }
  extension.setRootExtras(rootDef.extras ?? null);
  warnNestedExtensions(rootDef, 'root object', logger);

  const heightMaps = (rootDef.heightMaps || []).map((def, i) => readHeightMap(extension, context, def, i, logger));

  const materials = new Map(); // material index -> PrismShellMaterial
  (json.materials || []).forEach((materialDef, i) => {
    const def = materialDef.extensions?.[PPOM_PRISM_SHELL];
    if (!def) return;
    const material = readMaterial(extension, def, heightMaps, i, logger);
    if (!material) return;
    context.materials[i].setExtension(PPOM_PRISM_SHELL, material);
    materials.set(i, material);
  });

  (json.meshes || []).forEach((meshDef, meshIndex) => {
    const mesh = context.meshes[meshIndex];
    (meshDef.primitives || []).forEach((primitiveDef, primitiveIndex) => {
      const def = primitiveDef.extensions?.[PPOM_PRISM_SHELL];
      if (!def) return;
      const origin = describeMeshPrimitive(meshDef.name, meshIndex, primitiveIndex);
      const material = materials.get(primitiveDef.material);
      if (!material) {
        logger.warn(`${PPOM_PRISM_SHELL}: ${origin}: its material has no ${PPOM_PRISM_SHELL} object; shell ignored.`);
        return;
      }
      const primitive = mesh.listPrimitives()[primitiveIndex];
      const shell = readPrimitive(extension, context, def, primitive, material.getTexCoord(), origin, logger);
      if (shell) primitive.setExtension(PPOM_PRISM_SHELL, shell);
    });
  });
}
