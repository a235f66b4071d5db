// A height map of the root extension object: level 0 and its max-mip chain as raw texels
// (R16_UNORM, or R8_UNORM from format version 2).
import { ExtensionProperty } from '@gltf-transform/core';
import { HEIGHT_FORMAT_R16_UNORM, PPOM_PRISM_SHELL, PropertyTypeName, WrapMode } from './constants.js';

/**
 * The levels are raw bytes, not accessors or textures: the format stores each level as a bare buffer
 * view (no accessor, no image), and glTF-Transform has no buffer-view property. They are kept as
 * `Uint8Array`s, like EXT_structural_metadata's property values, and written back as buffer views of
 * `getBuffer()` (a reference, so that prune keeps that buffer).
 *
 * Not attached to a glTF object: materials reach it through {@link PrismShellMaterial.getHeightMap};
 * the root object lists the height maps that written materials use.
 */
export class HeightMap extends ExtensionProperty {
  static EXTENSION_NAME = PPOM_PRISM_SHELL;

  init() {
    this.extensionName = PPOM_PRISM_SHELL;
    this.propertyType = PropertyTypeName.HEIGHT_MAP;
    this.parentTypes = [PropertyTypeName.PRISM_SHELL_MATERIAL];
  }

  getDefaults() {
    return Object.assign(super.getDefaults(), {
      width: 1,
      height: 1,
      format: HEIGHT_FORMAT_R16_UNORM,
      wrapS: WrapMode.REPEAT,
      wrapT: WrapMode.REPEAT,
      levels: [],
      levelExtras: [],
      buffer: null,
    });
  }

  getWidth() { return this.get('width'); }
  setWidth(width) { return this.set('width', width); }
  getHeight() { return this.get('height'); }
  setHeight(height) { return this.set('height', height); }
  getFormat() { return this.get('format'); }
  setFormat(format) { return this.set('format', format); }
  getWrapS() { return this.get('wrapS'); }
  setWrapS(wrap) { return this.set('wrapS', wrap); }
  getWrapT() { return this.get('wrapT'); }
  setWrapT(wrap) { return this.set('wrapT', wrap); }

  /** The texels of every level, level 0 first; each exactly 2 * w * h bytes (R16_UNORM) or w * h (R8_UNORM). */
  listLevels() { return this.get('levels'); }
  setLevels(levels) { return this.set('levels', levels); }

  /** `extras` of each level object, as read (empty objects where there were none). */
  listLevelExtras() { return this.get('levelExtras'); }
  setLevelExtras(extras) { return this.set('levelExtras', extras); }

  /** The buffer the levels are written into; the document's first buffer when null. */
  getBuffer() { return this.getRef('buffer'); }
  setBuffer(buffer) { return this.setRef('buffer', buffer); }
}
