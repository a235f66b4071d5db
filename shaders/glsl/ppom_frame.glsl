// ppom_frame.glsl - resources shared by the GLSL entry points: the frame/material uniforms, the
// prism streams (vertex pulling from storage buffers) and the height map with its max-mip chain.
// Binding points are fixed here and in runtime/include/ppom/gl_renderer.h (kBinding*).

layout(std140, binding = 0) uniform PpomFrame {
    mat4 uModel;          // object -> world
    mat4 uViewProj;       // world -> clip
    vec4 uCameraObj;      // camera position, object space
    vec4 uLightObj;       // direction toward the light, object space (unit)
    vec4 uBaseColor;
    vec4 uHeight;         // scale, offset, level-0 width, height (texels)
    vec4 uUvOffsetRot;    // uvTransform offset.xy, rotation, unused
    vec4 uUvScale;        // uvTransform scale.xy, unused, unused
    ivec4 uSteps;         // minSteps, maxSteps, refineSteps, mip levels
    ivec4 uSwitches;      // shadows, AO, AO directions, max-mip skipping
    vec4 uTuning;         // steps per texel, fade distance, shadow softness (rad), AO samples
    ivec4 uWrap;          // wrapS, wrapT as 0 repeat / 1 clamp / 2 mirror; neighbor traversal hops; unused
};

layout(std430, binding = 1) readonly buffer PpomPositions { float bPositions[]; };
layout(std430, binding = 2) readonly buffer PpomExtrusion { float bExtrusion[]; };
layout(std430, binding = 3) readonly buffer PpomUvs { float bUvs[]; };
layout(std430, binding = 4) readonly buffer PpomIndices { uint bIndices[]; };
layout(std430, binding = 5) readonly buffer PpomPrisms { uint bPrismTriangles[]; };
layout(std430, binding = 6) readonly buffer PpomBounds { uint bBounds[]; };      // lo | hi << 16
layout(std430, binding = 7) readonly buffer PpomDiagonals { uint bDiagonals[]; };
layout(std430, binding = 8) buffer PpomCounters { uint bMarchSteps; uint bShadedFragments; uint bFragmentInvocations; };
layout(std430, binding = 9) readonly buffer PpomTriangleList { uint bTriangleList[]; };  // base passes: triangles to draw
layout(std430, binding = 10) readonly buffer PpomNeighbors { uint bNeighbors[]; };         // 3 per prism

layout(binding = 0) uniform sampler2D uHeightMap;  // R16, levels = the max-mip chain

vec3 ppomFetch3(uint base, bool extrusion)
{
    return extrusion ? vec3(bExtrusion[base], bExtrusion[base + 1u], bExtrusion[base + 2u])
                     : vec3(bPositions[base], bPositions[base + 1u], bPositions[base + 2u]);
}

// KHR_texture_transform: T * R * S.
vec2 ppomTransformUv(vec2 uv)
{
    vec2 s = uv * uUvScale.xy;
    float c = cos(uUvOffsetRot.z), n = sin(uUvOffsetRot.z);
    return vec2(c * s.x + n * s.y, -n * s.x + c * s.y) + uUvOffsetRot.xy;
}

float ppomUnitsOf(uint texel) { return uHeight.x * float(texel) / 65535.0 + uHeight.y; }

PpomPrism ppomLoadPrism(uint prism)
{
    PpomPrism p;
    uint tri = bPrismTriangles[prism];
    for (int k = 0; k < 3; ++k) {
        uint vtx = bIndices[tri * 3u + uint(k)];
        p.v[k] = ppomFetch3(vtx * 3u, false);
        p.n[k] = ppomFetch3(vtx * 3u, true);
        p.t[k] = ppomTransformUv(vec2(bUvs[vtx * 2u], bUvs[vtx * 2u + 1u]));
    }
    uint b = bBounds[prism];
    float w0 = ppomUnitsOf(b & 0xFFFFu), w1 = ppomUnitsOf(b >> 16);
    p.wlo = min(w0, w1);  // a negative scale swaps them
    p.whi = max(w0, w1);
    return p;
}

float ppomSampleHeight(vec2 uv) { return textureLod(uHeightMap, uv, 0.0).r; }

// Floor modulo with non-negative operands only: GLSL leaves % undefined for negative operands
// (regression: max-mip reads left of u = 0 went wrong on llvmpipe, so skipping lost hits).
int ppomFloorMod(int i, int n)
{
    int q = i >= 0 ? i / n : -((n - 1 - i) / n);
    return i - q * n;
}

int ppomWrap(int i, int n, int mode)
{
    if (mode == 1) return clamp(i, 0, n - 1);
    if (mode == 2) {
        int m = ppomFloorMod(i, 2 * n);
        return m < n ? m : 2 * n - 1 - m;
    }
    return ppomFloorMod(i, n);
}

// Level-k texels are bounds over their footprint: read them unfiltered.
float ppomFetchMaxHeight(vec2 uv, int level)
{
    ivec2 size = textureSize(uHeightMap, level);
    ivec2 texel = ivec2(floor(uv * vec2(size)));
    texel = ivec2(ppomWrap(texel.x, size.x, uWrap.x), ppomWrap(texel.y, size.y, uWrap.y));
    return texelFetch(uHeightMap, texel, level).r;
}

float ppomFilteredMaxHeight(vec2 uv, int level) { return textureLod(uHeightMap, uv, float(level)).r; }

PpomMarchParams ppomMarchParams(float fade)
{
    PpomMarchParams m;
    m.heightScale = uHeight.x * fade;
    m.heightOffset = uHeight.y * fade;
    m.texSize = uHeight.zw;
    m.minSteps = float(uSteps.x);
    m.maxSteps = float(uSteps.y);
    m.stepsPerTexel = uTuning.x;
    m.refineSteps = uSteps.z;
    m.maxMipSkip = uSwitches.w;
    m.mipLevels = uSteps.w;
    m.hitTolerance = 1e-5 * abs(uHeight.x) * fade;
    return m;
}

// Base colour times direct light (with the horizon shadow) plus ambient (with horizon AO).
vec4 ppomShade(PpomPrism p, vec3 bary, vec2 uv, float h, PpomMarchParams m, float pixelRotation)
{
    vec3 gu, gv;
    ppomUvGradients(p, gu, gv);
    vec3 n = normalize(bary.x * p.n[0] + bary.y * p.n[1] + bary.z * p.n[2]);
    vec3 shadingNormal = ppomDisplacedNormal(n, gu, gv, uv, m);
    vec3 l = uLightObj.xyz;
    float direct = max(dot(shadingNormal, l), 0.0);
    int samples = int(uTuning.w);
    if (uSwitches.x != 0 && direct > 0.0) direct *= ppomHorizonShadow(uv, h, n, l, gu, gv, samples, uTuning.z, m);
    float ambient = 0.25;
    if (uSwitches.y != 0) ambient *= ppomHorizonOcclusion(uv, h, n, gu, gv, uSwitches.z, pixelRotation, samples, m);
    return vec4(uBaseColor.rgb * (0.75 * direct + ambient), 1.0);
}

// Per-pixel rotation for the AO directions: a hash of the pixel position.
float ppomPixelRotation(vec2 fragCoord)
{
    return 6.2831853 * fract(52.9829189 * fract(dot(fragCoord, vec2(0.06711056, 0.00583715))));
}

// Height fade with distance (engines' "fade distance"): full relief up to 80 % of the distance,
// none beyond it; 0 disables fading.
float ppomFade(vec3 pointObj)
{
    if (uTuning.y <= 0.0) return 1.0;
    float d = length((uModel * vec4(pointObj, 1.0)).xyz - (uModel * vec4(uCameraObj.xyz, 1.0)).xyz);
    return clamp((uTuning.y - d) / (0.2 * uTuning.y), 0.0, 1.0);
}
