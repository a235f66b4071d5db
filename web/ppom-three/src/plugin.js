// PPOMPrismShellPlugin: a GLTFLoader plugin that draws the primitives carrying PPOM_prism_shell with
// prism POM (or classic POM, or the pack's base-mesh shading), as the desktop backends do.
//
//   loader.register((parser) => new PPOMPrismShellPlugin(parser, { method: 'ppom' }));
//
// After GLTFLoader has built the scene (afterRoot), each mesh of a shelled primitive gets the
// passes of the draw plan (plan.js): the mesh itself draws the first pass, children draw the others,
// with no vertex attributes (vertex pulling from data textures, geometry.drawRange = the vertex
// count). The base geometry and material stay in mesh.userData.ppom. Files without the extension
// are left exactly as loaded; a shell that fails a check (extension.js) leaves its primitive as
// three loaded it, with one console warning per file naming the first problem. It never throws.
import { BufferAttribute, BufferGeometry, Mesh, Sphere, Box3, Vector2, Vector3 } from 'three';
import { EXTENSION, FORMAT_VERSION, OLDEST_FORMAT_VERSION, ShellProblem, loadHeightMap, loadShell, readShellMaterial } from './extension.js';
import { SLOTS, dataTexture, drawLists, heightTexture, materialBlock, packMaterialStreams, packMaxMip, whiteTexture } from './resources.js';
import { DEFAULT_SETTINGS, cameraInShellBox, frameBlock, lodChoice, lodDropWindow, openShell, planPasses, projectedReliefPixels, updateFrame } from './plan.js';
import { passMaterial } from './material.js';

const METHODS = ['ppom', 'pom', 'base'];
const _target = new Vector3(), _size = new Vector2();

export class PPOMPrismShellPlugin {
  /**
   * options.method: 'ppom' (default) | 'pom' | 'base'; the other options are RenderSettings'
   * (plan.js DEFAULT_SETTINGS: shadows, ambientOcclusion, linearMarch, reliefLod and its
   * thresholds and fade band, ...). With reliefLod (default on), each mesh is drawn per frame by
   * its relief's size on screen (plan.js lodChoice); in a fade band by two methods, each in its
   * share of 4x4-pixel blocks. mesh.userData.ppom.lodMethod says which it took last (the upper
   * one in a fade), mesh.userData.ppom.lod the whole choice ({ upper, lower, upperShare }).
   */
  constructor(parser, options = {}) {
    this.name = EXTENSION;
    this.parser = parser;
    const method = options.method ?? 'ppom';
    if (!METHODS.includes(method)) throw new Error(`PPOMPrismShellPlugin: method must be one of ${METHODS.join(', ')}`);
    const given = Object.fromEntries(Object.entries(options).filter(([, v]) => v !== undefined)); // undefined: the default
    this.settings = { ...DEFAULT_SETTINGS, ...given, method };
    this.heightMaps = new Map(); // index -> Promise of { map, texture, maxMip }
  }

  async afterRoot(result) {
    const root = this.parser.json.extensions?.[EXTENSION];
    if (!root) return;
    const problems = [];
    try {
      if (!(Number.isInteger(root.version) && root.version >= OLDEST_FORMAT_VERSION && root.version <= FORMAT_VERSION))
        throw new ShellProblem(`format version ${root.version} is not ${OLDEST_FORMAT_VERSION} to ${FORMAT_VERSION}; the extension is ignored`);
      const meshes = [];
      for (const scene of result.scenes) scene.traverse((o) => o.isMesh && meshes.push(o));
      const prepared = new Map(); // "mesh/primitive" -> Promise of the primitive's resources or null
      for (const mesh of meshes) {
        const a = this.parser.associations.get(mesh);
        const def = a?.primitives !== undefined && this.parser.json.meshes?.[a.meshes]?.primitives?.[a.primitives];
        if (!def?.extensions?.[EXTENSION]) continue;
        const where = `meshes[${a.meshes}].primitives[${a.primitives}]`;
        const key = `${a.meshes}/${a.primitives}`;
        if (!prepared.has(key))
          prepared.set(key, this._prepare(def, mesh, root, where).catch((e) => {
            problems.push(e instanceof ShellProblem ? e.message : `${where}: ${e.message}`);
            return null;
          }));
        const primitive = await prepared.get(key);
        if (primitive) this._attach(mesh, primitive);
      }
    } catch (e) {
      problems.push(e.message);
    }
    if (problems.length)
      console.warn(`${EXTENSION}: ${problems[0]}${problems.length > 1 ? ` (and ${problems.length - 1} more)` : ''}; drawn as the base mesh`);
  }

  _heightMap(root, index) {
    if (!this.heightMaps.has(index))
      this.heightMaps.set(index, loadHeightMap(this.parser, root, index).then((map) => {
        const filtered = this.settings.filteredHeights !== false;
        return { map, texture: heightTexture(map, filtered), maxMip: dataTexture(packMaxMip(map)) };
      }));
    return this.heightMaps.get(index);
  }

  // The primitive's checked shell and everything its passes bind (prepareScene in render_plan.cpp).
  async _prepare(def, mesh, root, where) {
    if ((def.mode ?? 4) !== 4) throw new ShellProblem(`${where}: not a triangle list`);
    const materialDef = this.parser.json.materials?.[def.material];
    const materialExt = materialDef?.extensions?.[EXTENSION];
    if (!materialExt) throw new ShellProblem(`${where}: its material has no ${EXTENSION} object`);
    const shellMaterial = readShellMaterial(materialExt, `materials[${def.material}]`);
    const geometry = mesh.geometry;
    const position = geometry.getAttribute('position');
    const vertexCount = position.count;
    const indices = geometry.index ? Uint32Array.from(geometry.index.array) : new Uint32Array(vertexCount).map((_, i) => i);
    if (indices.length % 3) throw new ShellProblem(`${where}: index count not a multiple of 3`);
    const triangleCount = indices.length / 3;
    const uv = geometry.getAttribute(shellMaterial.texCoord === 0 ? 'uv' : `uv${shellMaterial.texCoord}`);
    if (!uv) throw new ShellProblem(`${where}: no TEXCOORD_${shellMaterial.texCoord} for the height map`);
    const { map, texture, maxMip } = await this._heightMap(root, shellMaterial.heightMap);
    const shell = await loadShell(this.parser, def.extensions[EXTENSION], triangleCount, vertexCount, where);
    const floats = (a, n) => Float32Array.from({ length: a.count * n }, (_, i) => a.getComponent(Math.floor(i / n), i % n));
    const positions = floats(position, 3);
    const lists = drawLists(indices, triangleCount, positions, shell, shellMaterial.heightScale, shellMaterial.heightOffset);
    const streams = packMaterialStreams(geometry, materialDef);
    const white = whiteTexture();
    const uniforms = {
      ppomMaterial: { value: materialBlock(materialDef, streams) },
      bPositions: { value: dataTexture(positions) },
      bExtrusion: { value: dataTexture(shell.extrusion) },
      bUvs: { value: dataTexture(floats(uv, 2)) },
      bIndices: { value: dataTexture(indices) },
      bPrismTriangles: { value: dataTexture(shell.prismTriangles) },
      bBounds: { value: dataTexture(shell.bounds) },
      bDiagonals: { value: dataTexture(shell.diagonals) },
      bNeighbors: { value: dataTexture(shell.neighbors) },
      bMaterialStreams: { value: dataTexture(streams.values) },
      bMaxMip: { value: maxMip },
      uHeightMap: { value: texture },
    };
    // The material's textures as three decoded them (colour spaces and samplers included).
    const threeMaterial = mesh.material;
    const names = ['uBaseColorMap', 'uMetallicRoughnessMap', 'uNormalMap', 'uOcclusionMap', 'uEmissiveMap'];
    SLOTS.forEach((slot, k) => (uniforms[names[k]] = { value: threeMaterial?.[slot.three] ?? white }));
    const triangleLists = { all: dataTexture(lists.all), flat: dataTexture(lists.flat) };
    geometry.computeBoundingBox();
    return {
      where, shellMaterial, map, uniforms, triangleLists, lists,
      box: geometry.boundingBox.clone(),
      counts: { prismCount: shell.prismTriangles.length, triangleCount, flatCount: lists.flat.length, openShell: openShell(shell.neighbors),
        hullIndexCount: lists.hull.length,
        alphaMode: materialBlock(materialDef, streams).flags.x, doubleSided: !!materialDef.doubleSided },
    };
  }

  // The passes of one mesh (an instance of the primitive): the mesh draws the first, children the rest.
  _attach(mesh, r) {
    // With the relief LOD, the passes of every method it may pick, each drawn only in the frames
    // that pick it (an empty draw range in the others), each method with its own frame block: in a
    // fade, two methods draw in one frame with complementary dither windows.
    const method = this.settings.method;
    const lod = this.settings.reliefLod && method !== 'base' && r.counts.prismCount > 0;
    const methods = !lod ? [method] : method === 'ppom' ? ['ppom', 'pom', 'base'] : ['pom', 'base'];
    const passes = methods.flatMap((m) => planPasses(r.counts, m, this.settings).map((pass) => ({ ...pass, method: m })));
    if (!passes.length) return;
    const frames = Object.fromEntries(methods.map((m) => [m,
      frameBlock(r.shellMaterial, r.map, this.settings, r.counts.openShell ? r.counts.prismCount : 0, r.counts.hullIndexCount > 0)]));
    // The bounding sphere: the shell's box and the base box (culling), centred on the base box
    // (three sorts BLEND objects by this centre, the plan by the base box centre).
    const box = r.box.clone();
    if (r.lists.shellMin[0] <= r.lists.shellMax[0])
      box.union(new Box3(new Vector3(...r.lists.shellMin), new Vector3(...r.lists.shellMax)));
    const centre = r.box.getCenter(new Vector3());
    const sphere = new Sphere(centre, Math.max(centre.distanceTo(box.min), centre.distanceTo(box.max)));
    const fixed = { upper: method, lower: method, upperShare: 1 };
    mesh.userData.ppom = { geometry: mesh.geometry, material: mesh.material, method, lodMethod: method, lod: fixed };
    // The methods of this frame, computed by each pass before it draws (eight box corners
    // transformed: cheap, and every pass of the mesh gets the same from the same camera).
    const choose = (renderer, camera) => {
      if (!lod) return fixed;
      let pixels = Infinity;
      if (camera.isPerspectiveCamera) {
        const target = renderer.getRenderTarget();
        const height = target ? target.height : renderer.getDrawingBufferSize(_size).y;
        pixels = projectedReliefPixels(r.lists.shellMin, r.lists.shellMax, r.lists.reliefExtent, mesh.matrixWorld,
          _target.setFromMatrixPosition(camera.matrixWorld), camera.getEffectiveFOV(), height, camera.near);
      }
      const choice = lodChoice(pixels, method, this.settings);
      mesh.userData.ppom.lod = choice;
      mesh.userData.ppom.lodMethod = choice.upper;
      return choice;
    };
    const objects = passes.map((pass, i) => {
      const frame = frames[pass.method];
      const uniforms = { ...r.uniforms, ppomFrame: { value: frame } };
      if (pass.triangles) uniforms.bTriangleList = { value: r.triangleLists[pass.triangles] };
      const geometry = new BufferGeometry();
      if (pass.indexed) geometry.setIndex(new BufferAttribute(r.lists.hull, 1));
      geometry.setDrawRange(0, pass.vertexCount);
      geometry.boundingSphere = sphere;
      geometry.boundingBox = box;
      const material = passMaterial(pass, uniforms, this.settings.filteredHeights !== false);
      const object = i === 0 ? mesh : new Mesh(geometry, material);
      if (i === 0) {
        mesh.geometry = geometry;
        mesh.material = material;
      } else {
        object.name = `${mesh.name} (ppom ${pass.inside ? 'inside pass' : pass.program})`;
        object.userData.ppomPass = true;
        mesh.add(object);
      }
      object.onBeforeRender = (renderer, scene, camera) => {
        warnWithoutFloatFiltering(renderer);
        updateFrame(frame, object, camera);
        const choice = choose(renderer, camera);
        let count = choice.upper === pass.method || choice.lower === pass.method ? pass.vertexCount : 0;
        const [dropBelow, dropAbove] = lodDropWindow(choice, pass.method);
        frame.uvScale.z = dropBelow;  // ppomLodDropped's window (x, y: the texture transform's scale)
        frame.uvScale.w = dropAbove;
        if (pass.inside && count)
          count = cameraInShellBox(r.lists.shellMin, r.lists.shellMax, object.matrixWorld, _target.setFromMatrixPosition(camera.matrixWorld)) ? pass.vertexCount : 0;
        geometry.drawRange.count = count;
        material.uniformsNeedUpdate = true; // the frame block changes per draw
      };
      return object;
    });
    mesh.userData.ppom.passes = objects;
  }
}

// The heights are R32F filtered by the sampler (PPOM_GLES_FILTERED_HEIGHTS): without
// OES_texture_float_linear the texture is incomplete and reads 0 (a flat relief). Said once.
let warnedFloatFiltering = false;
function warnWithoutFloatFiltering(renderer) {
  if (warnedFloatFiltering || renderer.extensions.has('OES_texture_float_linear')) return;
  warnedFloatFiltering = true;
  console.warn(`${EXTENSION}: this WebGL 2 context lacks OES_texture_float_linear; the relief is drawn flat`);
}
