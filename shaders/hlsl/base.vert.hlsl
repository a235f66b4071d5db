// base.vert.hlsl - the base mesh by vertex pulling, for the baselines (../frame/ppom_hull.h).
#define PPOM_HLSL 1
#include "../frame/ppom_hull.h"
#include "ppom_varyings.hlsli"

BaseVaryings main(int vertexId : SV_VertexID)
{
    BaseVaryings o;
    o.vObj = ppomBaseVertex(vertexId, o.vTriangle, o.vBary);
    o.position = ppomVertexClip(o.vObj);
    return o;
}
