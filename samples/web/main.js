// main.js - the demo: loads a cooked file (a built-in sample from out/web-sample, or one picked)
// with GLTFLoader + PPOMPrismShellPlugin (and three's MeshoptDecoder, for ppom-cook --meshopt
// files), orbit controls, one directional and one ambient light, ACES tone mapping and sRGB output;
// shows the frame time (median of the last 30 frames, each finished by a 1-pixel read so the time is
// the GPU's, not just the submission's).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { PPOMPrismShellPlugin } from 'ppom-three';

const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setPixelRatio(1);
renderer.setSize(innerWidth, innerHeight);
renderer.toneMapping = THREE.ACESFilmicToneMapping;
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x303134);
const camera = new THREE.PerspectiveCamera(40, innerWidth / innerHeight, 0.01, 100);
const controls = new OrbitControls(camera, renderer.domElement);
const sun = new THREE.DirectionalLight(0xffffff, 0.75 * Math.PI);
sun.position.set(0.4, 0.8, 0.45);
scene.add(sun, new THREE.AmbientLight(0xffffff, 0.25 * Math.PI));
const $ = (id) => document.getElementById(id);
let current = null, source = null, framed = false;

async function load() {
  const method = document.querySelector('input[name=method]:checked').value;
  const loader = new GLTFLoader();
  loader.setMeshoptDecoder(MeshoptDecoder);
  loader.register((parser) => new PPOMPrismShellPlugin(parser, { method, shadows: $('shadows').checked }));
  $('stats').textContent = 'loading…';
  const gltf = source instanceof File ? await loader.parseAsync(await source.arrayBuffer(), '') : await loader.loadAsync(source);
  if (current) scene.remove(current);
  current = gltf.scene;
  scene.add(current);
  if (!framed) {  // frame the first file; switching methods keeps the view
    const box = new THREE.Box3().setFromObject(current), r = box.getSize(new THREE.Vector3()).length() / 2;
    controls.target.copy(box.getCenter(new THREE.Vector3()));
    camera.position.copy(controls.target).add(new THREE.Vector3(0.5, 0.34, 0.8).normalize().multiplyScalar(r / Math.sin(THREE.MathUtils.degToRad(20))));
    framed = true;
  }
}

const times = [], pixel = new Uint8Array(4), gl = renderer.getContext();
renderer.setAnimationLoop(() => {
  controls.update();
  const t = performance.now();
  renderer.render(scene, camera);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  times.push(performance.now() - t);
  if (times.length > 30) times.shift();
  const sorted = [...times].sort((a, b) => a - b);
  if (current) $('stats').textContent = `frame ${sorted[sorted.length >> 1].toFixed(1)} ms (${innerWidth}x${innerHeight})`;
});
addEventListener('resize', () => {
  renderer.setSize(innerWidth, innerHeight);
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
});
const pick = () => { source = `/out/web-sample/${$('sample').value}.glb`; framed = false; load(); };
$('sample').onchange = pick;
$('file').onchange = (e) => { if (e.target.files[0]) { source = e.target.files[0]; framed = false; load(); } };
for (const el of document.querySelectorAll('input[name=method], #shadows')) el.onchange = load;
pick();
