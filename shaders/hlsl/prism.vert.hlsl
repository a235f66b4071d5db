// prism.vert.hlsl - the prism hulls by vertex pulling (../frame/ppom_hull.h).
#define PPOM_HLSL 1
#include "../frame/ppom_hull.h"
#include "ppom_varyings.hlsli"

PrismVaryings main(int vertexId : SV_VertexID)
{
    PrismVaryings o;
    o.vObj = ppomHullVertex(vertexId, o.vPrism);
    // (precise: every variant rasterizes the same hull depth, as hidden-fragment culling tests one
    // variant's fragments against the depth another drew; render_plan.h Phase.)
    PPOM_PRECISE float4 clip = ppomVertexClip(o.vObj);
    o.position = clip;
    return o;
}
