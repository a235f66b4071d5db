// ppom-gltf-transform: the glTF-Transform extension for PPOM_prism_shell.
export { PPOMPrismShell } from './ppom-prism-shell.js';
export { PrismShell } from './prism-shell.js';
export { PrismShellMaterial } from './prism-shell-material.js';
export { HeightMap } from './height-map.js';
export { applyStaleShellRule, dropStalePrismShells, shellProblem } from './stale-shells.js';
export { baseGeometryFingerprint } from './fingerprint.js';
export {
  PPOM_PRISM_SHELL, FORMAT_VERSION, FORMAT_VERSION_R16_ONLY, HEIGHT_FORMAT_R16_UNORM, HEIGHT_FORMAT_R8_UNORM, WrapMode, STREAMS, levelSizes,
} from './constants.js';
