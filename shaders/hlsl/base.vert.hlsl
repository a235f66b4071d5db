// base.vert.hlsl - HLSL twin of ../glsl/base.vert: the base mesh, for the plain and classic-POM
// baselines.
#define PPOM_HLSL 1
#include "../core/ppom_core.h"
#include "ppom_frame.hlsli"

struct BaseVaryings {
    float4 position : SV_Position;
    [[vk::location(0)]] float3 vObj : TEXCOORD0;
    [[vk::location(1)]] nointerpolation uint vTriangle : TEXCOORD1;
    [[vk::location(2)]] float3 vBary : TEXCOORD2;
};

// Vertex pulling: SV_VertexID / 3 picks an entry of the triangle list (every triangle for the
// baselines, the triangles without a prism for the prism pass), so the fragment shader can
// rebuild the triangle's frame.
BaseVaryings main(int vertexId : SV_VertexID)
{
    uint tri = bTriangleList[uint(vertexId) / 3u];
    int corner = vertexId % 3;
    uint vtx = bIndices[tri * 3u + uint(corner)];
    float3 pos = ppomFetch3(vtx * 3u, false);
    BaseVaryings o;
    o.vObj = pos;
    o.vTriangle = tri;
    o.vBary = float3(corner == 0 ? 1.0f : 0.0f, corner == 1 ? 1.0f : 0.0f, corner == 2 ? 1.0f : 0.0f);
    o.position = ppomClipOf(pos);
    return o;
}
