// The material extension object: which height map displaces the material and how texel values and UVs
// map to heights. Plain numbers, plus a reference to the HeightMap property.
import { ExtensionProperty, PropertyType } from '@gltf-transform/core';
import { PPOM_PRISM_SHELL, PropertyTypeName } from './constants.js';

export class PrismShellMaterial extends ExtensionProperty {
  static EXTENSION_NAME = PPOM_PRISM_SHELL;

  init() {
    this.extensionName = PPOM_PRISM_SHELL;
    this.propertyType = PropertyTypeName.PRISM_SHELL_MATERIAL;
    this.parentTypes = [PropertyType.MATERIAL];
  }

  getDefaults() {
    return Object.assign(super.getDefaults(), {
      heightMap: null,
      heightScale: 0,
      heightOffset: 0,
      texCoord: 0,
      uvTransform: null,
    });
  }

  getHeightMap() { return this.getRef('heightMap'); }
  setHeightMap(heightMap) { return this.setRef('heightMap', heightMap); }
  getHeightScale() { return this.get('heightScale'); }
  setHeightScale(scale) { return this.set('heightScale', scale); }
  getHeightOffset() { return this.get('heightOffset'); }
  setHeightOffset(offset) { return this.set('heightOffset', offset); }

  /** Set index of the TEXCOORD_<n> attribute the height map is sampled with. */
  getTexCoord() { return this.get('texCoord'); }
  setTexCoord(texCoord) { return this.set('texCoord', texCoord); }

  /** `{offset, rotation, scale}` with KHR_texture_transform meaning, or null for the identity. */
  getUVTransform() { return this.get('uvTransform'); }
  setUVTransform(transform) { return this.set('uvTransform', transform); }
}
