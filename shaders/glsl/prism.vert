#version 450
// prism.vert - the prism hull by vertex pulling: 8 triangles (24 vertices) per prism, gl_VertexID
// picks the prism, the face and the corner. Slabs take the diagonal the cooker chose, so the two
// triangles bound the bilinear slab from outside.
#extension GL_GOOGLE_include_directive : require
#include "../core/ppom_core.h"
#include "ppom_frame.glsl"

layout(location = 0) out vec3 vObj;
layout(location = 1) flat out uint vPrism;

// Corner c of the quad a0 b0 b1 a1 (bottom start, bottom end, top end, top start) over edge k.
vec3 slabCorner(PpomPrism p, int k, int c)
{
    int k1 = k == 2 ? 0 : k + 1;
    int corner = (c == 0 || c == 3) ? k : k1;
    float w = c < 2 ? p.wlo : p.whi;
    return p.v[corner] + w * p.n[corner];
}

void main()
{
    uint prism = uint(gl_VertexID) / 24u;
    int local = gl_VertexID % 24;
    int face = local / 3;
    int corner = local % 3;
    PpomPrism p = ppomLoadPrism(prism);
    vec3 pos;
    if (face == 0) {
#ifdef PPOM_INSIDE_PASS
        // From a camera inside the prism every face is a back face, the bottom too: wound outward
        // (0 2 1) like the others.
        int c = corner == 0 ? 0 : 3 - corner;
        pos = p.v[c] + p.wlo * p.n[c];
#else
        // The bottom faces into the object: a ray through it sees the surface from behind, which
        // a single-sided glTF material does not show. Not rasterized (a degenerate triangle);
        // the ray test still uses the bottom as an exit.
        pos = p.v[0] + p.wlo * p.n[0];
#endif
    } else if (face == 1) {
        pos = p.v[corner] + p.whi * p.n[corner];
    } else {
        int k = (face - 2) / 2;
        int half_ = (face - 2) % 2;
        bool startToEnd = ((bDiagonals[prism] >> uint(k)) & 1u) != 0u;
        // Split a0-b1: (a0 b0 b1) (a0 b1 a1); split b0-a1: (a0 b0 a1) (b0 b1 a1).
        int tri0[3] = int[3](0, 1, startToEnd ? 2 : 3);
        int tri1[3] = startToEnd ? int[3](0, 2, 3) : int[3](1, 2, 3);
        int c = half_ == 0 ? tri0[corner] : tri1[corner];
        pos = slabCorner(p, k, c);
    }
    vObj = pos;
    vPrism = prism;
    gl_Position = uViewProj * (uModel * vec4(pos, 1.0));
}
