// The primitive extension object: the five shell streams, each an Accessor, and the fingerprint of
// the base geometry they were computed from.
import { ExtensionProperty, PropertyType } from '@gltf-transform/core';
import { PPOM_PRISM_SHELL, PRISM_SHELL_USAGE, PropertyTypeName, STREAMS } from './constants.js';

export class PrismShell extends ExtensionProperty {
  static EXTENSION_NAME = PPOM_PRISM_SHELL;

  init() {
    this.extensionName = PPOM_PRISM_SHELL;
    this.propertyType = PropertyTypeName.PRISM_SHELL;
    this.parentTypes = [PropertyType.PRIMITIVE];
  }

  getDefaults() {
    const streams = Object.fromEntries(STREAMS.map(({ key }) => [key, null]));
    return Object.assign(super.getDefaults(), streams, { heightMapUV: null, baseGeometry: null, origin: '' });
  }

  /** The accessor of one stream: 'extrusion', 'prismTriangles', 'heightBounds', 'neighbors', 'slabDiagonals'. */
  getStream(key) { return this.getRef(key); }
  setStream(key, accessor) { return this.setRef(key, accessor, { usage: PRISM_SHELL_USAGE }); }
  listStreams() { return STREAMS.map(({ key }) => this.getRef(key)).filter(Boolean); }

  getExtrusion() { return this.getStream('extrusion'); }
  setExtrusion(accessor) { return this.setStream('extrusion', accessor); }
  getPrismTriangles() { return this.getStream('prismTriangles'); }
  setPrismTriangles(accessor) { return this.setStream('prismTriangles', accessor); }
  getHeightBounds() { return this.getStream('heightBounds'); }
  setHeightBounds(accessor) { return this.setStream('heightBounds', accessor); }
  getNeighbors() { return this.getStream('neighbors'); }
  setNeighbors(accessor) { return this.setStream('neighbors', accessor); }
  getSlabDiagonals() { return this.getStream('slabDiagonals'); }
  setSlabDiagonals(accessor) { return this.setStream('slabDiagonals', accessor); }

  /**
   * The TEXCOORD accessor the height map is sampled with, as read. Not written (it is the primitive's
   * own attribute); held so that an attribute that prune removes (prune counts only textures as users
   * of a UV set) can be put back when the data is still the data the shell was cooked with.
   */
  getHeightMapUV() { return this.getRef('heightMapUV'); }
  setHeightMapUV(accessor) { return this.setRef('heightMapUV', accessor, { usage: 'ARRAY_BUFFER' }); }

  /**
   * The fingerprint (fingerprint.js) of the base geometry the streams belong to, recorded when the
   * file was read; null for a shell built in code, whose geometry is then trusted.
   */
  getBaseGeometry() { return this.get('baseGeometry'); }
  setBaseGeometry(fingerprint) { return this.set('baseGeometry', fingerprint); }

  /** Where the shell was read from ("mesh "x" (meshes[0]) primitive 0"), for warnings. */
  getOrigin() { return this.get('origin'); }
  setOrigin(origin) { return this.set('origin', origin); }
}
