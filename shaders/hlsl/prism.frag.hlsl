// prism.frag.hlsl - prism POM per hull fragment (../frame/ppom_fragment.h).
#define PPOM_HLSL 1
#include "../frame/ppom_fragment.h"
#include "ppom_varyings.hlsli"

// The hit is never in front of the rasterized hull (it contains the prism), so outside the
// inside pass the depth only grows and early depth rejection stays valid (GLSL: depth_greater).
// Hidden-fragment culling writes no depth and tests it first (GLSL: early_fragment_tests): the
// hits' depth goes to the hit-depth buffer (ppomRecordHit).
struct PrismOutput {
    [[vk::location(0)]] float4 oColor : SV_Target0;
#if defined(PPOM_USE_CULL_NEAREST) || defined(PPOM_USE_CULL_BEHIND)
#elif defined(PPOM_USE_INSIDE_PASS)
    float depth : SV_Depth;
#else
    float depth : SV_DepthGreaterEqual;
#endif
};

#if defined(PPOM_USE_CULL_NEAREST) || defined(PPOM_USE_CULL_BEHIND)
[earlydepthstencil]
#endif
PrismOutput main(PrismVaryings i)
{
    if (ppomLodDropped(i.position.xy) || ppomCulled(i.position)) discard;  // first: a dropped block skips the rest
    PpomFragment f = ppomPrismFragment(i.vObj, i.vPrism, i.position);
    if (!f.covered) discard;
    PrismOutput o;
    o.oColor = f.color;
#if !defined(PPOM_USE_CULL_NEAREST) && !defined(PPOM_USE_CULL_BEHIND)
    o.depth = f.depth;
#endif
    return o;
}
