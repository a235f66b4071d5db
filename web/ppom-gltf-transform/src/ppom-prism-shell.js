// The glTF-Transform Extension for PPOM_prism_shell: reads the extension into properties, and writes
// back the shells whose base geometry is unchanged (stale-shells.js), re-indexed for the output.
import { Extension, PropertyType } from '@gltf-transform/core';
import { PPOM_PRISM_SHELL } from './constants.js';
import { HeightMap } from './height-map.js';
import { PrismShell } from './prism-shell.js';
import { PrismShellMaterial } from './prism-shell-material.js';
import { readPrismShell } from './read.js';
import { applyStaleShellRule } from './stale-shells.js';
import { assignStreamUsage, queueHeightLevels, usedByShells, writePrismShell } from './write.js';

/**
 * `PPOM_prism_shell`: a prism shell per triangle primitive (five accessors), a height map reference
 * per material, and the height maps (raw max-mip levels) at the root.
 *
 * ```js
 * const io = new NodeIO().registerExtensions([PPOMPrismShell]);
 * const document = await io.read('cooked.glb');
 * await document.transform(dedup(), prune());
 * await io.write('out.glb', document); // shells of changed primitives are dropped, with a warning
 * ```
 *
 * Writing mutates the document: stale shells are detached first (see {@link applyStaleShellRule}).
 */
export class PPOMPrismShell extends Extension {
  static EXTENSION_NAME = PPOM_PRISM_SHELL;
  extensionName = PPOM_PRISM_SHELL;
  // ACCESSOR: decide which shells are written before accessors are laid out, so that dropped shells'
  // accessors are not written; BUFFER: queue the height levels as buffer views.
  prewriteTypes = [PropertyType.ACCESSOR, PropertyType.BUFFER];

  #refuseStaleShells = false;
  #rootExtras = null;
  #kept = [];
  #queuedLevels = new Map();

  createPrismShell() { return new PrismShell(this.document.getGraph()); }
  createPrismShellMaterial() { return new PrismShellMaterial(this.document.getGraph()); }
  createHeightMap() { return new HeightMap(this.document.getGraph()); }

  /** With `true`, writing a document with a stale shell throws instead of dropping the shell. */
  setRefuseStaleShells(refuse) { this.#refuseStaleShells = refuse; return this; }
  getRefuseStaleShells() { return this.#refuseStaleShells; }

  /** `extras` of the root extension object (the root has no property of its own to carry them). */
  setRootExtras(extras) { this.#rootExtras = extras; return this; }
  getRootExtras() { return this.#rootExtras; }

  read(context) {
    readPrismShell(this, context, this.document.getLogger());
    return this;
  }

  prewrite(context, propertyType) {
    if (propertyType === PropertyType.ACCESSOR) {
      this.#kept = applyStaleShellRule(this.document, { refuse: this.#refuseStaleShells });
      assignStreamUsage(context, this.#kept);
    } else if (propertyType === PropertyType.BUFFER) {
      const { heightMaps } = usedByShells(this, this.#kept);
      this.#queuedLevels = queueHeightLevels(this.document, context, heightMaps);
    }
    return this;
  }

  write(context) {
    writePrismShell(this.document, this, context, this.#kept, this.#queuedLevels, this.#rootExtras);
    this.#kept = [];
    this.#queuedLevels = new Map();
    return this;
  }
}
