// prism.vert.hlsl - the prism hulls by vertex pulling (../frame/ppom_hull.h).
#define PPOM_HLSL 1
#include "../frame/ppom_hull.h"

struct PrismVaryings {
    float4 position : SV_Position;
    [[vk::location(0)]] float3 vObj : TEXCOORD0;
    [[vk::location(1)]] nointerpolation uint vPrism : TEXCOORD1;
};

PrismVaryings main(int vertexId : SV_VertexID)
{
    PrismVaryings o;
    o.vObj = ppomHullVertex(vertexId, o.vPrism);
    o.position = ppomClipOf(o.vObj);
    return o;
}
