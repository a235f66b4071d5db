#version 450
// base.vert - the base mesh, for the plain and classic-POM baselines.
#extension GL_GOOGLE_include_directive : require
#include "../core/ppom_core.h"
#include "ppom_frame.glsl"

layout(location = 0) out vec3 vObj;
layout(location = 1) flat out uint vTriangle;
layout(location = 2) out vec3 vBary;

// Vertex pulling: gl_VertexID / 3 picks an entry of the triangle list (every triangle for the
// baselines, the triangles without a prism for the prism pass), so the fragment shader can
// rebuild the triangle's frame.
void main()
{
    uint tri = bTriangleList[uint(gl_VertexID) / 3u];
    int corner = gl_VertexID % 3;
    uint vtx = bIndices[tri * 3u + uint(corner)];
    vec3 pos = ppomFetch3(vtx * 3u, false);
    vObj = pos;
    vTriangle = tri;
    vBary = vec3(corner == 0 ? 1.0 : 0.0, corner == 1 ? 1.0 : 0.0, corner == 2 ? 1.0 : 0.0);
    gl_Position = uViewProj * (uModel * vec4(pos, 1.0));
}
