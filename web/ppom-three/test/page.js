// page.js - renders one file per call for browser.mjs: GLTFLoader with or without the plugin,
// with three's MeshoptDecoder (EXT_meshopt_compression) unless a job sets meshoptDecoder: false,
// ppom-render's orbit camera, light and ambient, into an RGBA8 target (linear, no tone mapping,
// clear (0, 0, 0, 0): alpha is coverage), read back top row first.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { PPOMPrismShellPlugin } from 'ppom-three';

const renderer = new THREE.WebGLRenderer({ antialias: false, alpha: true, preserveDrawingBuffer: true });
document.body.appendChild(renderer.domElement);
const gl = renderer.getContext();

// sceneBounds / objectBox (runtime/src/load.cpp): each base vertex -+ the material's reach along its
// NORMAL, for shelled primitives; 8 transformed corners per mesh.
function sceneBounds(gltf) {
  const json = gltf.parser.json, world = new THREE.Box3();
  gltf.scene.updateMatrixWorld(true);
  gltf.scene.traverse((o) => {
    if (!o.isMesh || o.userData.ppomPass) return;
    const geometry = o.userData.ppom?.geometry ?? o.geometry;
    const a = gltf.parser.associations.get(o);
    const def = a && json.meshes?.[a.meshes]?.primitives?.[a.primitives];
    const ext = def?.extensions?.PPOM_prism_shell && json.materials?.[def.material]?.extensions?.PPOM_prism_shell;
    const reach = ext ? Math.max(Math.abs(ext.heightOffset), Math.abs(ext.heightScale + ext.heightOffset)) : 0;
    const p = geometry.getAttribute('position'), n = geometry.getAttribute('normal'), box = new THREE.Box3(), v = new THREE.Vector3();
    for (let i = 0; i < p.count; ++i)
      for (const s of [-reach, reach]) box.expandByPoint(v.set(p.getX(i) + s * (n ? n.getX(i) : 0), p.getY(i) + s * (n ? n.getY(i) : 0), p.getZ(i) + s * (n ? n.getZ(i) : 0)));
    world.union(box.applyMatrix4(o.matrixWorld));
  });
  return world;
}

// orbitCamera (tools/render/render_app.cpp).
function orbitCamera(box, yaw, pitch, distance, fov, aspect) {
  const center = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
  const radius = Math.max(Math.sqrt(0.25 * size.lengthSq()), 1e-3);
  const range = distance * radius / Math.sin(0.5 * fov * Math.PI / 180);
  const y = yaw * Math.PI / 180, p = pitch * Math.PI / 180;
  const camera = new THREE.PerspectiveCamera(fov, aspect, Math.max(range - 2 * radius, range * 0.01), range + 2 * radius);
  camera.position.set(center.x + range * Math.cos(p) * Math.sin(y), center.y + range * Math.sin(p), center.z + range * Math.cos(p) * Math.cos(y));
  camera.lookAt(center);
  camera.updateMatrixWorld(true);
  return camera;
}

window.ppomRender = async (o) => {
  const warnings = [], errors = [];
  const warn = console.warn, error = console.error;
  console.warn = (...a) => { warnings.push(a.join(' ')); warn(...a); };
  console.error = (...a) => { errors.push(a.join(' ')); error(...a); };
  try {
    const loader = new GLTFLoader();
    if (o.meshoptDecoder !== false) loader.setMeshoptDecoder(MeshoptDecoder);
    if (o.method !== 'three') loader.register((parser) => new PPOMPrismShellPlugin(parser, { method: o.method, filteredHeights: o.filteredHeights, linearMarch: o.linearMarch, reliefLod: o.reliefLod }));
    const t0 = performance.now();
    let gltf;
    try {
      gltf = await loader.loadAsync(o.url);
    } catch (e) {
      return { loadError: String(e.message || e), warnings, errors };
    }
    const loadMs = performance.now() - t0;
    const scene = new THREE.Scene();
    scene.add(gltf.scene);
    const light = new THREE.DirectionalLight(0xffffff, 0.75 * Math.PI);
    light.position.fromArray(o.light ?? [0.4, 0.8, 0.45]).normalize();
    scene.add(light, new THREE.AmbientLight(0xffffff, 0.25 * Math.PI));
    const [w, h] = [o.width, o.height];
    const camera = orbitCamera(sceneBounds(gltf), o.yaw ?? 30, o.pitch ?? 20, o.distance ?? 1, 40, w / h);
    renderer.setSize(w, h, false);
    const target = new THREE.WebGLRenderTarget(w, h, { depthBuffer: true });
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 0);
    if (o.compileOnly) {
      const c0 = performance.now();
      await renderer.compileAsync(scene, camera);
      return { warnings, errors, compileMs: performance.now() - c0 };
    }
    const pixel = new Uint8Array(4), times = [];
    // One untimed frame (shader compilation), then the timed ones, each to a finished 1-pixel read.
    for (let f = 0; f <= (o.frames ?? 1); ++f) {
      const s = performance.now();
      renderer.render(scene, camera);
      renderer.readRenderTargetPixels(target, 0, 0, 1, 1, pixel);
      if (f > 0) times.push(performance.now() - s);
    }
    const rgba = new Uint8Array(w * h * 4);
    renderer.readRenderTargetPixels(target, 0, 0, w, h, rgba);
    const flipped = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; ++y) flipped.set(rgba.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
    renderer.setRenderTarget(null);
    target.dispose();
    let passes = 0;
    const lodMethods = [], lods = [];
    gltf.scene.traverse((x) => {
      passes += x.userData.ppom ? x.userData.ppom.passes.length : 0;
      if (x.userData.ppom) lodMethods.push(x.userData.ppom.lodMethod);
      if (x.userData.ppom) lods.push(x.userData.ppom.lod);
    });
    times.sort((a, b) => a - b);
    let bin = '';
    for (let i = 0; i < flipped.length; i += 0x8000) bin += String.fromCharCode(...flipped.subarray(i, i + 0x8000));
    return { rgba: btoa(bin), warnings, errors, loadMs, frameMs: times[times.length >> 1], times, passes, lodMethods, lods, glError: gl.getError() };
  } finally {
    console.warn = warn;
    console.error = error;
  }
};
window.ppomInfo = () => ({ renderer: gl.getParameter(gl.RENDERER), floatLinear: !!gl.getExtension('OES_texture_float_linear'), three: THREE.REVISION });
window.ppomReady = true;
