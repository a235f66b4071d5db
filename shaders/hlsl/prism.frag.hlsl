// prism.frag.hlsl - HLSL twin of ../glsl/prism.frag: prism POM, intersect the view ray with the
// true prism, march the height field between entry and exit, discard on a miss (the silhouette),
// write the hit's true depth.
#define PPOM_HLSL 1
#include "../core/ppom_core.h"
#include "ppom_frame.hlsli"

struct PrismVaryings {
    float4 fragCoord : SV_Position;
    [[vk::location(0)]] float3 vObj : TEXCOORD0;
    [[vk::location(1)]] nointerpolation uint vPrism : TEXCOORD1;
};

struct PrismFragment {
    [[vk::location(0)]] float4 oColor : SV_Target0;
    float depth : SV_Depth;
};

PrismFragment main(PrismVaryings i)
{
    PpomPrism p = ppomLoadPrism(i.vPrism);
    float3 o = uCameraObj.xyz;
    float3 d = normalize(i.vObj - o);
    PpomPoint entry, exit_;
    if (!ppomPrismSegment(p, o, d, entry, exit_)) discard;
    PpomMarchParams m = ppomMarchParams(ppomFade(i.vObj));
    int steps = 0;
    float2 uv0 = ppomPrismUv(p, entry.bary), uv1 = ppomPrismUv(p, exit_.bary);
    float s = ppomMarch(uv0, entry.w, uv1, exit_.w, m, steps);
    InterlockedAdd(bCounters[PPOM_COUNTER_MARCH_STEPS], uint(steps));
    if (s < 0.0f) discard;
    float3 bary = lerp(entry.bary, exit_.bary, s);
    float w = lerp(entry.w, exit_.w, s);
    float3 hitObj = ppomPrismPoint(p, bary, w);
    float4 clip = ppomClipOf(hitObj);
    PrismFragment f;
    f.depth = clamp(0.5f * clip.z / clip.w + 0.5f, 0.0f, 1.0f);
    InterlockedAdd(bCounters[PPOM_COUNTER_SHADED_FRAGMENTS], 1u);
    f.oColor = ppomShade(p, bary, lerp(uv0, uv1, s), w, m, ppomPixelRotation(i.fragCoord.xy));
    return f;
}
