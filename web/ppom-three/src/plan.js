// The draw plan's rules (runtime/src/render_plan.cpp), kept in the same shape so the two stay
// comparable: which passes a primitive draws with which variant, cull mode and blending; the
// camera-in-shell test for the inside pass; the frame block (frame_block.cpp makeFrameBlock).
// Draw order is three's: opaque objects first (grouped by material, then front to back), BLEND
// objects back to front by their bounding sphere's centre (the plan sorts both by the base box
// centre, which the plugin makes that centre).
import { Matrix4, Vector3, Vector4 } from 'three';

/** RenderSettings' defaults (runtime/include/ppom/render.h), for the fields the frame block reads. */
export const DEFAULT_SETTINGS = Object.freeze({
  minSteps: 8, maxSteps: 64, refinementSteps: 5, stepsPerTexel: 1, fadeDistance: 0,
  shadows: false, ambientOcclusion: false, aoDirections: 4, horizonSamples: 6, shadowSoftness: 0.1,
  neighborTraversal: 64, linearMarch: false,
  reliefLod: true, reliefLodPrismPixels: 0.25, reliefLodPomPixels: 0.1, reliefLodFadeBand: 1,
});

/**
 * planPasses (render_plan.cpp), without the camera: the prism pass, the inside pass (drawn only
 * while cameraInShellBox holds, decided per frame) and the base pass. `r`: prismCount,
 * triangleCount, flatCount, openShell, alphaMode, doubleSided.
 */
export function planPasses(r, method, settings) {
  const blend = r.alphaMode === 2;
  const prismPass = method === 'ppom' && r.prismCount > 0;
  const linear = settings.linearMarch ? ['PPOM_USE_LINEAR_MARCH'] : [];
  const passes = [];
  if (prismPass) {
    // The boundary hull, indexed (resources.js hullIndices: its faces that are not empty, the inner
    // side's too on an open shell); without the list, 24 vertices a prism and side (ppom_hull.h,
    // PPOM_USE_HULL_UNINDEXED).
    const indexed = r.hullIndexCount > 0;
    passes.push({ program: 'prism', features: indexed ? linear : [...linear, 'PPOM_USE_HULL_UNINDEXED'], cull: 'back', blend, indexed,
      vertexCount: indexed ? r.hullIndexCount : r.prismCount * 24 * (r.openShell ? 2 : 1) });
    passes.push({ program: 'prism', features: ['PPOM_USE_INSIDE_PASS', ...linear], cull: 'front', blend, vertexCount: r.prismCount * 24, inside: true });
  }
  const count = prismPass ? r.flatCount : r.triangleCount;
  if (count > 0)
    passes.push({
      program: 'base', features: method === 'pom' ? ['PPOM_USE_CLASSIC_POM'] : [], cull: r.doubleSided ? 'none' : 'back', blend,
      vertexCount: count * 3, triangles: prismPass ? 'flat' : 'all',
    });
  return passes;
}

/** PrimitiveResources::openShell (render_plan.cpp): some prism has an edge without a neighbour (boundary or non-manifold). */
export function openShell(neighbors) {
  return neighbors.some((link) => link === 0xffffffff || link === 0xfffffffe);
}

const _inverse = new Matrix4(), _eye = new Vector3();

/** cameraInShellBox (render_plan.cpp): the eye, in object space, within the shell box padded by 1e-3 of its size. */
export function cameraInShellBox(shellMin, shellMax, model, eyeWorld) {
  if (!(shellMin[0] <= shellMax[0])) return false;
  _eye.copy(eyeWorld).applyMatrix4(_inverse.copy(model).invert());
  const e = _eye.toArray();
  return e.every((x, i) => {
    const pad = 1e-3 * (shellMax[i] - shellMin[i]);
    return x >= shellMin[i] - pad && x <= shellMax[i] + pad;
  });
}

const _corner = new Vector3(), _lo = new Vector3(), _hi = new Vector3(), _axis = new Vector3();

/**
 * projectedReliefPixels (render_plan.cpp): the relief's extent (drawLists' reliefExtent, object
 * units) scaled by the model's largest axis, in pixels at the nearest point of the shell's world
 * box, for a perspective camera `fovYDegrees` high over `heightPixels`; Infinity with the eye in the box.
 */
export function projectedReliefPixels(shellMin, shellMax, reliefExtent, model, eyeWorld, fovYDegrees, heightPixels, near) {
  const e = model.elements;
  const scale = Math.max(_axis.set(e[0], e[1], e[2]).length(), _axis.set(e[4], e[5], e[6]).length(), _axis.set(e[8], e[9], e[10]).length());
  _lo.set(Infinity, Infinity, Infinity);
  _hi.set(-Infinity, -Infinity, -Infinity);
  for (let c = 0; c < 8; ++c) {
    _corner.set(c & 1 ? shellMax[0] : shellMin[0], c & 2 ? shellMax[1] : shellMin[1], c & 4 ? shellMax[2] : shellMin[2]).applyMatrix4(model);
    _lo.min(_corner);
    _hi.max(_corner);
  }
  const dx = Math.max(_lo.x - eyeWorld.x, eyeWorld.x - _hi.x, 0), dy = Math.max(_lo.y - eyeWorld.y, eyeWorld.y - _hi.y, 0);
  const dz = Math.max(_lo.z - eyeWorld.z, eyeWorld.z - _hi.z, 0), distance = Math.hypot(dx, dy, dz);
  if (distance === 0) return Infinity;
  const focalPixels = heightPixels / (2 * Math.tan(fovYDegrees * Math.PI / 360));
  return reliefExtent * scale * focalPixels / Math.max(distance, near);
}

/**
 * shareOver (render_plan.cpp): where `pixels` lies against threshold t and its fade band
 * [t, t * (1 + band)): 0 below, 1 above, rising linearly in between.
 */
export function shareOver(pixels, threshold, band) {
  if (pixels >= threshold * (1 + band)) return 1;
  if (pixels < threshold) return 0;
  return band > 0 ? (pixels / threshold - 1) / band : 1;
}

/**
 * lodChoice (render_plan.cpp): the methods the relief LOD draws an instance with, `upper` in a
 * share `upperShare` of the 4x4-pixel blocks and `lower` in the others (upperShare 1: upper
 * alone). Prism POM from reliefLodPrismPixels of relief up (when the method is prism POM), classic
 * POM from reliefLodPomPixels, the base mesh below; over each threshold t, from t to
 * t * (1 + reliefLodFadeBand), the two methods either side share the blocks. The base method, or
 * no relief LOD, is left as it is.
 */
export function lodChoice(pixels, method, settings) {
  if (!settings.reliefLod || method === 'base') return { upper: method, lower: method, upperShare: 1 };
  const band = Math.max(settings.reliefLodFadeBand ?? 0, 0);
  const fade = (upper, lower, share) =>
    share >= 1 ? { upper, lower: upper, upperShare: 1 } : share <= 0 ? { upper: lower, lower, upperShare: 1 } : { upper, lower, upperShare: share };
  // Below prism POM's threshold: classic POM over the base mesh, by the lower band.
  const belowPrism = fade('pom', 'base', shareOver(pixels, settings.reliefLodPomPixels, band));
  const prismShare = shareOver(pixels, settings.reliefLodPrismPixels, band);
  if (method !== 'ppom' || prismShare <= 0) return belowPrism;
  // In the upper band, prism POM over what the instance would be just below it (one method:
  // where the two bands overlap, the larger share of the lower one).
  return fade('ppom', belowPrism.upperShare >= 0.5 ? belowPrism.upper : belowPrism.lower, prismShare);
}

/**
 * The dither window of one method's draw in a fade (render_plan.cpp planFrame, ppomLodDropped):
 * [dropBelow, dropAbove] for the frame block's uvScale.zw. The upper method keeps the blocks whose
 * threshold lies below its share, the lower one the others; no fade: nothing dropped.
 */
export function lodDropWindow(choice, method) {
  if (choice.upperShare >= 1 || choice.upper === choice.lower) return [0, 0];
  return method === choice.upper ? [0, 1 - choice.upperShare] : [choice.upperShare, 0];
}

/** A PpomFrame uniform value with its per-primitive fields filled (makeFrameBlock); per draw: updateFrame. */
export function frameBlock(shellMaterial, map, settings, innerHullPrisms = 0, hullIndexed = false) {
  const s = settings;
  return {
    model: new Matrix4(), viewProj: new Matrix4(), cameraObj: new Vector4(), lightObj: new Vector4(0, 1, 0, 0),
    baseColor: new Vector4(1, 1, 1, 1), // read by nothing in the shaders (the material block has the factor)
    height: new Vector4(shellMaterial.heightScale, shellMaterial.heightOffset, map.width, map.height),
    uvOffsetRot: new Vector4(shellMaterial.uvTransform.offset[0], shellMaterial.uvTransform.offset[1], shellMaterial.uvTransform.rotation, 0),
    uvScale: new Vector4(shellMaterial.uvTransform.scale[0], shellMaterial.uvTransform.scale[1], 0, 0),
    steps: new Vector4(s.minSteps, s.maxSteps, s.refinementSteps, map.levels.length),
    switches: new Vector4(s.shadows ? 1 : 0, s.ambientOcclusion ? 1 : 0, s.aoDirections, 0),
    tuning: new Vector4(s.stepsPerTexel, s.fadeDistance, s.shadowSoftness, s.horizonSamples),
    wrap: new Vector4(map.wrapS, map.wrapT, 0, 0),
    walk: new Vector4(s.neighborTraversal, hullIndexed ? 2 : 1, s.linearMarch ? 1 : 0, innerHullPrisms),
  };
}

/**
 * The per-draw fields: model, viewProj, the camera in object space. (lightObj stays: only the
 * pack's ppomShade reads it, which the three.js shading replaces by three's lights.)
 */
export function updateFrame(frame, object, camera) {
  frame.model.copy(object.matrixWorld);
  frame.viewProj.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
  _eye.setFromMatrixPosition(camera.matrixWorld);
  frame.cameraObj.set(_eye.x, _eye.y, _eye.z, 1).applyMatrix4(_inverse.copy(object.matrixWorld).invert());
}
