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

// The ray's segment through prism `prism` and its march; s < 0: no crossing in this prism.
bool ppomTraceOne(uint prism, float3 o, float3 d, PpomMarchParams m, out PpomPrism p, out PpomPoint entry,
                  out PpomPoint exit_, out float s, inout int steps)
{
    p = ppomLoadPrism(prism);
    s = -1.0f;
    if (!ppomPrismSegment(p, o, d, entry, exit_)) return false;
    s = ppomMarch(ppomPrismUv(p, entry.bary), entry.w, ppomPrismUv(p, exit_.bary), exit_.w, m, steps);
    // Entering through a slab already below the surface: across a shared edge the surface was hit
    // before (in the neighbour), but across a boundary (or towards a flat triangle) there is no
    // surface at all: the shell has no walls there.
    if (s == 0.0f && entry.face >= 2 && bNeighbors[prism * 3u + uint(entry.face - 2)] >= 0xFFFFFFFCu) s = -1.0f;
    return true;
}

PrismFragment main(PrismVaryings i)
{
    InterlockedAdd(bCounters[PPOM_COUNTER_FRAGMENT_INVOCATIONS], 1u);
#ifdef PPOM_SHOW_HULL
    PrismFragment hull;
    hull.oColor = float4(1.0f, 0.0f, 1.0f, 1.0f);  // debug: the rasterized hull itself
    // The GLSL leaves gl_FragDepth unwritten here (undefined); SV_Depth must be written: the
    // hull's own depth.
    hull.depth = i.fragCoord.z;
    return hull;
#endif
    float3 o = uCameraObj.xyz;
    float3 d = normalize(i.vObj - o);
#ifdef PPOM_INSIDE_PASS
    // The camera is in the shell: only the prism around it is shaded from its back faces.
    float3 startBary;
    float startW;
    if (!ppomPrismParameters(ppomLoadPrism(i.vPrism), o, 1e-4f, startBary, startW)) discard;
#endif
    PpomMarchParams m = ppomMarchParams(ppomFade(i.vObj));
    int steps = 0;
    uint current = i.vPrism;
    PpomPrism p;
    PpomPoint entry, exit_;
    float s;
    bool inside = ppomTraceOne(current, o, d, m, p, entry, exit_, s, steps);
    // A ray that misses its own prism entirely belongs to a neighbour (rasterizer vs ray rounding).
    for (int k = 0; k < 3 && !inside; ++k) {
        uint link = bNeighbors[i.vPrism * 3u + uint(k)];
        if (link < 0xFFFFFFFCu) {
            current = link >> 2;
            inside = ppomTraceOne(current, o, d, m, p, entry, exit_, s, steps);
        }
    }
    // Optional traversal through slabs into neighbours, up to uWrap.z prisms.
    for (int hop = 0; inside && s < 0.0f && hop < uWrap.z && exit_.face >= 2; ++hop) {
        uint link = bNeighbors[current * 3u + uint(exit_.face - 2)];
        if (link >= 0xFFFFFFFCu) break;
        current = link >> 2;
        inside = ppomTraceOne(current, o, d, m, p, entry, exit_, s, steps);
    }
    InterlockedAdd(bCounters[PPOM_COUNTER_MARCH_STEPS], uint(steps));
    if (!inside || s < 0.0f) discard;
#ifdef PPOM_INSIDE_PASS
    // A camera below the surface sees it from behind (single-sided material).
    if (s == 0.0f && entry.face < 0) discard;
#endif
    float2 uv0 = ppomPrismUv(p, entry.bary), uv1 = ppomPrismUv(p, exit_.bary);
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
