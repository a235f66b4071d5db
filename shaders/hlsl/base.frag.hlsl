// base.frag.hlsl - the base mesh plain, or with classic POM (../frame/ppom_fragment.h).
#define PPOM_HLSL 1
#include "../frame/ppom_fragment.h"

struct BaseVaryings {
    float4 fragCoord : SV_Position;
    [[vk::location(0)]] float3 vObj : TEXCOORD0;
    [[vk::location(1)]] nointerpolation uint vTriangle : TEXCOORD1;
    [[vk::location(2)]] float3 vBary : TEXCOORD2;
};

[[vk::location(0)]] float4 main(BaseVaryings i) : SV_Target0
{
    return ppomBaseFragment(i.vObj, i.vTriangle, i.vBary, i.fragCoord);
}
