// prism.vert.hlsl - the prism hulls by vertex pulling (../frame/ppom_hull.h).
#define PPOM_HLSL 1
#include "../frame/ppom_hull.h"
#include "ppom_varyings.hlsli"

PrismVaryings main(int vertexId : SV_VertexID)
{
    PrismVaryings o;
    o.vObj = ppomHullVertex(vertexId, o.vPrism);
    o.position = ppomVertexClip(o.vObj);
    return o;
}
