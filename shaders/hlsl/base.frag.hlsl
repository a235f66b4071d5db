// base.frag.hlsl - the base mesh plain, or with classic POM (../frame/ppom_fragment.h).
#define PPOM_HLSL 1
#include "../frame/ppom_fragment.h"
#include "ppom_varyings.hlsli"

[[vk::location(0)]] float4 main(BaseVaryings i) : SV_Target0
{
    if (ppomLodDropped(i.position.xy)) discard;
    PpomFragment f = ppomBaseFragment(i.vObj, i.vTriangle, i.vBary, i.position);
    if (!f.covered) discard;  // alphaMode MASK
    return f.color;
}
