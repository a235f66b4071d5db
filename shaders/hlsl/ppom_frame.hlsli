// ppom_frame.hlsli - resources shared by the HLSL entry points, one to one with
// ../glsl/ppom_frame.glsl: the frame/material uniforms, the prism streams (vertex pulling from
// storage buffers) and the height map with its max-mip chain. Include after ../core/ppom_core.h.
//
// These entry points reach OpenGL as HLSL -> SPIR-V (glslang) -> GLSL 450 (SPIRV-Cross), see
// scripts/hlsl-to-glsl.sh, so the [[vk::binding]] numbers below are the GL binding points and must
// equal the GLSL ones (and runtime/include/ppom/gl_renderer.h's kBinding*).
//
// Matrices: the C++ side uploads column-major mat4 for GLSL. Declared row_major here, an HLSL row
// is a stored GL column, so the HLSL matrix is the transpose of the GL one and mul(v, M) is the GL
// product M * v. glslang turns HLSL rows into SPIR-V columns, so the cross-compiled GLSL reads
// plain column-major mat4 and M * v, exactly as ../glsl/ppom_frame.glsl.

[[vk::binding(0)]] cbuffer PpomFrame {
    row_major float4x4 uModel;     // object -> world
    row_major float4x4 uViewProj;  // world -> clip
    float4 uCameraObj;             // camera position, object space
    float4 uLightObj;              // direction toward the light, object space (unit)
    float4 uBaseColor;
    float4 uHeight;                // scale, offset, level-0 width, height (texels)
    float4 uUvOffsetRot;           // uvTransform offset.xy, rotation, unused
    float4 uUvScale;               // uvTransform scale.xy, unused, unused
    int4 uSteps;                   // minSteps, maxSteps, refineSteps, mip levels
    int4 uSwitches;                // shadows, AO, AO directions, max-mip skipping
    float4 uTuning;                // steps per texel, fade distance, shadow softness (rad), AO samples
    int4 uWrap;                    // wrapS, wrapT as 0 repeat / 1 clamp / 2 mirror, unused x2
};

[[vk::binding(1)]] StructuredBuffer<float> bPositions;
[[vk::binding(2)]] StructuredBuffer<float> bExtrusion;
[[vk::binding(3)]] StructuredBuffer<float> bUvs;
[[vk::binding(4)]] StructuredBuffer<uint> bIndices;
[[vk::binding(5)]] StructuredBuffer<uint> bPrismTriangles;
[[vk::binding(6)]] StructuredBuffer<uint> bBounds;  // lo | hi << 16
[[vk::binding(7)]] StructuredBuffer<uint> bDiagonals;
// [0] march steps, [1] shaded fragments, [2] fragment invocations (GLSL: bMarchSteps,
// bShadedFragments, bFragmentInvocations).
[[vk::binding(8)]] RWStructuredBuffer<uint> bCounters;
#define PPOM_COUNTER_MARCH_STEPS 0
#define PPOM_COUNTER_SHADED_FRAGMENTS 1
#define PPOM_COUNTER_FRAGMENT_INVOCATIONS 2
[[vk::binding(9)]] StructuredBuffer<uint> bTriangleList;  // base passes: triangles to draw
[[vk::binding(10)]] StructuredBuffer<uint> bNeighbors;    // 3 per prism

// R16, levels = the max-mip chain. In GL the sampler state is the texture's own, so the separate
// SamplerState only feeds SampleLevel. After cross-compilation SampleLevel reads a sampler2D made
// of texture + sampler and Load/GetDimensions one made of texture + SPIRV-Cross's dummy sampler;
// --combined-samplers-inherit-bindings gives both the texture's binding 0, i.e. texture unit 0.
[[vk::binding(0)]] Texture2D<float4> uHeightMap;
[[vk::binding(0)]] SamplerState uHeightSampler;

// An if, not ?: - HLSL's ?: evaluates both sides, and only the chosen buffer may be read (GLSL's
// ?: is short-circuit).
float3 ppomFetch3(uint base, bool extrusion)
{
    if (extrusion) return float3(bExtrusion[base], bExtrusion[base + 1u], bExtrusion[base + 2u]);
    return float3(bPositions[base], bPositions[base + 1u], bPositions[base + 2u]);
}

// KHR_texture_transform: T * R * S.
float2 ppomTransformUv(float2 uv)
{
    float2 s = uv * uUvScale.xy;
    float c = cos(uUvOffsetRot.z), n = sin(uUvOffsetRot.z);
    return float2(c * s.x + n * s.y, -n * s.x + c * s.y) + uUvOffsetRot.xy;
}

float ppomUnitsOf(uint texel) { return uHeight.x * float(texel) / 65535.0f + uHeight.y; }

PpomPrism ppomLoadPrism(uint prism)
{
    PpomPrism p;
    uint tri = bPrismTriangles[prism];
    for (int k = 0; k < 3; ++k) {
        uint vtx = bIndices[tri * 3u + uint(k)];
        p.v[k] = ppomFetch3(vtx * 3u, false);
        p.n[k] = ppomFetch3(vtx * 3u, true);
        p.t[k] = ppomTransformUv(float2(bUvs[vtx * 2u], bUvs[vtx * 2u + 1u]));
    }
    uint b = bBounds[prism];
    float w0 = ppomUnitsOf(b & 0xFFFFu), w1 = ppomUnitsOf(b >> 16);
    p.wlo = min(w0, w1);  // a negative scale swaps them
    p.whi = max(w0, w1);
    return p;
}

float ppomSampleHeight(float2 uv) { return uHeightMap.SampleLevel(uHeightSampler, uv, 0.0f).r; }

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
float ppomFetchMaxHeight(float2 uv, int level)
{
    uint width, height, levels;
    uHeightMap.GetDimensions(uint(level), width, height, levels);
    int2 size = int2(int(width), int(height));
    int2 texel = int2(floor(uv * float2(size)));
    texel = int2(ppomWrap(texel.x, size.x, uWrap.x), ppomWrap(texel.y, size.y, uWrap.y));
    return uHeightMap.Load(int3(texel, level)).r;
}

float ppomFilteredMaxHeight(float2 uv, int level) { return uHeightMap.SampleLevel(uHeightSampler, uv, float(level)).r; }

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
    m.hitTolerance = 1e-5f * abs(uHeight.x) * fade;
    return m;
}

// Base colour times direct light (with the horizon shadow) plus ambient (with horizon AO).
float4 ppomShade(PpomPrism p, float3 bary, float2 uv, float h, PpomMarchParams m, float pixelRotation)
{
    float3 gu, gv;
    ppomUvGradients(p, gu, gv);
    float3 n = normalize(bary.x * p.n[0] + bary.y * p.n[1] + bary.z * p.n[2]);
    float3 shadingNormal = ppomDisplacedNormal(n, gu, gv, uv, m);
    float3 l = uLightObj.xyz;
    float direct = max(dot(shadingNormal, l), 0.0f);
    int samples = int(uTuning.w);
    if (uSwitches.x != 0 && direct > 0.0f) direct *= ppomHorizonShadow(uv, h, n, l, gu, gv, samples, uTuning.z, m);
    float ambient = 0.25f;
    if (uSwitches.y != 0) ambient *= ppomHorizonOcclusion(uv, h, n, gu, gv, uSwitches.z, pixelRotation, samples, m);
    return float4(uBaseColor.rgb * (0.75f * direct + ambient), 1.0f);
}

// Per-pixel rotation for the AO directions: a hash of the pixel position.
float ppomPixelRotation(float2 fragCoord)
{
    return 6.2831853f * frac(52.9829189f * frac(dot(fragCoord, float2(0.06711056f, 0.00583715f))));
}

// Height fade with distance (engines' "fade distance"): full relief up to 80 % of the distance,
// none beyond it; 0 disables fading.
float ppomFade(float3 pointObj)
{
    if (uTuning.y <= 0.0f) return 1.0f;
    float d = length(mul(float4(pointObj, 1.0f), uModel).xyz - mul(float4(uCameraObj.xyz, 1.0f), uModel).xyz);
    return clamp((uTuning.y - d) / (0.2f * uTuning.y), 0.0f, 1.0f);
}

// clip = viewProj * model * pos, as the GLSL (see the note on matrices above).
float4 ppomClipOf(float3 pointObj) { return mul(mul(float4(pointObj, 1.0f), uModel), uViewProj); }
