// ppom-three: prism parallax occlusion mapping for three.js's GLTFLoader (PPOM_prism_shell).
export { PPOMPrismShellPlugin } from './plugin.js';
export { fragmentSource } from './material.js';
