// base.vert.hlsl - the base mesh by vertex pulling, for the baselines (../frame/ppom_hull.h).
#define PPOM_HLSL 1
#include "../frame/ppom_hull.h"

struct BaseVaryings {
    float4 position : SV_Position;
    [[vk::location(0)]] float3 vObj : TEXCOORD0;
    [[vk::location(1)]] nointerpolation uint vTriangle : TEXCOORD1;
    [[vk::location(2)]] float3 vBary : TEXCOORD2;
};

BaseVaryings main(int vertexId : SV_VertexID)
{
    BaseVaryings o;
    o.vObj = ppomBaseVertex(vertexId, o.vTriangle, o.vBary);
    o.position = ppomClipOf(o.vObj);
    return o;
}
