// base.frag.hlsl - HLSL twin of ../glsl/base.frag: baselines on the base mesh. Plain: base colour
// with the height map's shading normal. USE_POM: classic parallax occlusion mapping [3], which
// marches the same height field under the base triangle (no silhouette, depth of the base surface).
#define PPOM_HLSL 1
#include "../core/ppom_core.h"
#include "ppom_frame.hlsli"

struct BaseVaryings {
    float4 fragCoord : SV_Position;
    [[vk::location(0)]] float3 vObj : TEXCOORD0;
    [[vk::location(1)]] nointerpolation uint vTriangle : TEXCOORD1;
    [[vk::location(2)]] float3 vBary : TEXCOORD2;
};

// The base triangle as a prism, with directions = the base vertex normals (extrusion data
// when the primitive has a shell) and the full height range of the material.
PpomPrism ppomBasePrism(uint tri)
{
    PpomPrism p;
    for (int k = 0; k < 3; ++k) {
        uint vtx = bIndices[tri * 3u + uint(k)];
        p.v[k] = ppomFetch3(vtx * 3u, false);
        p.n[k] = ppomFetch3(vtx * 3u, true);
        p.t[k] = ppomTransformUv(float2(bUvs[vtx * 2u], bUvs[vtx * 2u + 1u]));
    }
    float w0 = uHeight.y, w1 = uHeight.x + uHeight.y;
    p.wlo = min(w0, w1);
    p.whi = max(w0, w1);
    return p;
}

[[vk::location(0)]] float4 main(BaseVaryings i) : SV_Target0
{
    InterlockedAdd(bCounters[PPOM_COUNTER_FRAGMENT_INVOCATIONS], 1u);
    PpomPrism p = ppomBasePrism(i.vTriangle);
    PpomMarchParams m = ppomMarchParams(ppomFade(i.vObj));
    float3 bary = i.vBary;
    float2 uv = ppomPrismUv(p, bary);
    float h = ppomHeightAt(uv, m);
#ifdef USE_POM
    // The ray enters the relief's top at this fragment and leaves its bottom further along the
    // view direction in texture space: classic POM's parallax offset over the height range.
    float3 gu, gv;
    ppomUvGradients(p, gu, gv);
    float3 n = normalize(bary.x * p.n[0] + bary.y * p.n[1] + bary.z * p.n[2]);
    float3 d = normalize(i.vObj - uCameraObj.xyz);
    float dn = dot(d, n);
    if (dn < -1e-4f) {
        float depth = p.whi - p.wlo;
        float3 along = d * (depth / -dn);  // from the top to the bottom of the relief
        float2 uvBottom = uv + float2(dot(along, gu), dot(along, gv));
        int steps = 0;
        float s = ppomMarch(uv, p.whi, uvBottom, p.wlo, m, steps);
        InterlockedAdd(bCounters[PPOM_COUNTER_MARCH_STEPS], uint(steps));
        if (s >= 0.0f) {
            uv = lerp(uv, uvBottom, s);
            h = lerp(p.whi, p.wlo, s);
        }
    }
#endif
    InterlockedAdd(bCounters[PPOM_COUNTER_SHADED_FRAGMENTS], 1u);
    return ppomShade(p, bary, uv, h, m, ppomPixelRotation(i.fragCoord.xy));
}
