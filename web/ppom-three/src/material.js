// The three.js material of one pass: the shader pack's GLSL ES spelling (generated into
// ../gen/ppom-gles.js by scripts/flatten-gles.mjs) as a ShaderMaterial. The vertex stages are the
// pack's entry points as they are. The fragment stages are the pack's frame layer with one piece
// of their own, the shading, so that it takes three's lights: ppomThreeShade is ppomShade
// (shaders/frame/ppom_material.h) with the one white light and ambient of the desktop renderer
// replaced by the scene's directional lights (each with the pack's horizon shadow), ambient and
// hemisphere lights; and a main that ends in three's tone mapping and output colour space.
// Units: the pack lights with radiance 0.75 pi and ambient 0.25 (ppom_material.h); three's
// DirectionalLight of intensity I gives I, its AmbientLight pi times the pack's ambient radiance,
// so DirectionalLight(white, 0.75 pi) + AmbientLight(white, 0.25 pi) reproduce ppom-render.
import { BackSide, CustomBlending, DoubleSide, FrontSide, GLSL3, LessDepth, OneFactor, OneMinusSrcAlphaFactor, ShaderMaterial, SrcAlphaFactor, UniformsLib, UniformsUtils } from 'three';
import { BODIES } from '../gen/ppom-gles.js';

const THREE_SHADING = /* glsl */ `
#include <common>
#include <lights_pars_begin>
// Three's view-space light directions in the pack's object space (world by the inverse view
// rotation, object by the model's transpose, as frame_block.cpp turns the light).
vec3 ppomThreeObject(vec3 viewDirection)
{
    return normalize(transpose(mat3(ppomFrame.model)) * inverseTransformDirection(viewDirection, viewMatrix));
}

// ppomShade (ppom_material.h) with three's lights: the shading point, the shadowed direct light,
// the ambient factors and the emission are the pack's own functions; only the lights are three's.
vec4 ppomThreeShade(PpomPrism p, vec3 bary, vec2 uv, float h, PpomMarchParams m, float pixelRotation, vec3 pointObj,
                    vec3 dPdx, vec3 dPdy, bool onBase, out bool keep)
{
    PpomShadingPoint s = ppomShadingPoint(p, bary, uv, m, pointObj, dPdx, dPdy, onBase);
    keep = s.keep;
    vec3 direct = vec3(0.0f);
#if NUM_DIR_LIGHTS > 0
    for (int i = 0; i < NUM_DIR_LIGHTS; ++i)
        direct += ppomDirectLight(s, ppomThreeObject(directionalLights[i].direction), directionalLights[i].color, uv, h, m);
#endif
    vec3 irradiance = ambientLightColor;
#if NUM_HEMI_LIGHTS > 0
    for (int i = 0; i < NUM_HEMI_LIGHTS; ++i)
        irradiance += mix(hemisphereLights[i].groundColor, hemisphereLights[i].skyColor,
                          0.5f * dot(s.shading, ppomThreeObject(hemisphereLights[i].direction)) + 0.5f);
#endif
    vec2 ambientFactors = ppomAmbientFactors(s, p, bary, uv, h, m, pixelRotation, dPdx, dPdy);
    vec3 ambient = ppomBrdfAmbient(s.surface) * (irradiance * RECIPROCAL_PI * ambientFactors.x * ambientFactors.y);
    return vec4(direct + ambient + ppomEmission(p, bary, dPdx, dPdy), ppomAlphaMode() == 2 ? s.base.w : 1.0f);
}
#define ppomShade ppomThreeShade
`;

const OUTPUT = /* glsl */ `
layout(location = 0) out vec4 oColor;
vec4 ppomThreeOutput(vec4 c)
{
#ifdef TONE_MAPPING
    c.rgb = toneMapping(c.rgb);
#endif
    return linearToOutputTexel(c);
}
`;

// The entry points' mains (shaders/glsl/prism.frag, base.frag), ending in three's output.
const MAIN = {
  prism: /* glsl */ `
in vec3 vObj;
flat in uint vPrism;
void main()
{
    if (ppomLodDropped(gl_FragCoord.xy)) discard;  // the relief LOD's fade: the other method's block
    PpomFragment f = ppomPrismFragment(vObj, vPrism, gl_FragCoord);
    if (!f.covered) discard;
    oColor = ppomThreeOutput(f.color);
    gl_FragDepth = f.depth;
}`,
  base: /* glsl */ `
in vec3 vObj;
flat in uint vTriangle;
in vec3 vBary;
void main()
{
    if (ppomLodDropped(gl_FragCoord.xy)) discard;  // the relief LOD's fade: the other method's block
    PpomFragment f = ppomBaseFragment(vObj, vTriangle, vBary, gl_FragCoord);
    if (!f.covered) discard;  // alphaMode MASK
    oColor = ppomThreeOutput(f.color);
}`,
};

/** The fragment source of `program` for three (after three's own prefix). */
export function fragmentSource(program) {
  return BODIES['material-layer'] + THREE_SHADING + BODIES['fragment-layer'] + OUTPUT + MAIN[program];
}

/**
 * A ShaderMaterial for `pass` (plan.js) over `uniforms` (the pack's blocks, data textures and
 * maps, shared by the passes of a draw). filteredHeights: PPOM_GLES_FILTERED_HEIGHTS.
 */
export function passMaterial(pass, uniforms, filteredHeights) {
  const defines = { PPOM_GLSL_ES: 1 };
  for (const f of pass.features) defines[f] = 1;
  if (filteredHeights) defines.PPOM_GLES_FILTERED_HEIGHTS = 1;
  const material = new ShaderMaterial({
    name: `ppom ${pass.program}${pass.features.length ? ' ' + pass.features.join('+') : ''}`,
    glslVersion: GLSL3,
    defines,
    // Three's light uniforms (filled by the renderer), then the pack's: shared objects, not
    // clones, so one update per draw serves every pass.
    uniforms: Object.assign(UniformsUtils.merge([UniformsLib.lights]), uniforms),
    lights: true,
    vertexShader: BODIES[`${pass.program}.vert`],
    fragmentShader: fragmentSource(pass.program),
    side: { back: FrontSide, front: BackSide, none: DoubleSide }[pass.cull],
    depthTest: true,
    depthWrite: true,
    depthFunc: LessDepth,
  });
  if (pass.blend) {
    // BLEND: "over", depth writes kept (render_plan.cpp planPasses says why).
    Object.assign(material, {
      transparent: true, blending: CustomBlending, blendSrc: SrcAlphaFactor, blendDst: OneMinusSrcAlphaFactor,
      blendSrcAlpha: OneFactor, blendDstAlpha: OneMinusSrcAlphaFactor,
    });
  }
  return material;
}
