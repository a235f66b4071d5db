// ppom_hull.h - what the vertex stages rasterize, by vertex pulling (no vertex attributes):
// the prism hulls (8 triangles, 24 vertices per prism) and the base triangles. An open shell's
// boundary hull draws 24 more per prism after every prism's first 24: the shell's inner side.
#ifndef PPOM_HULL_H
#define PPOM_HULL_H

#include "ppom_frame.h"

PPOM_CORE_BEGIN

// Corner c of the quad a0 b0 b1 a1 (bottom start, bottom end, top end, top start) over edge k,
// the quad spanning heights w0 (bottom) to w1 (top).
PPOM_INLINE vec3 ppomSlabCorner(PpomPrism p, int k, int c, float w0, float w1)
{
    int k1 = k == 2 ? 0 : k + 1;
    int corner = (c == 0 || c == 3) ? k : k1;
    float w = c < 2 ? w0 : w1;
    return p.v[corner] + w * p.n[corner];
}

// Heights (bottom, top) of the part of slab k that this prism rasterizes. With every prism's full
// hull: the whole slab. With the boundary only: a shared slab lies inside the shell where both
// prisms' ranges cover it; what is exposed (the ray enters the shell there) is the strip from the
// lower prism's top to the higher prism's top, drawn by the higher one. Bottom strips are not drawn,
// as bottoms are not: they face into the object. Slabs over boundary, non-manifold and
// flat-neighbour edges are drawn whole. Empty (bottom >= top) where nothing is exposed.
//
// The inner side (`inner`, open shells only): where the base has open edges, the space under the
// surface is open to the camera, and a ray that passes under it (or through its back) can meet its
// front side further on. The inner side is the bottoms and the bottom strips: of a shared slab,
// from the lower prism's bottom up to the higher prism's bottom, drawn by the lower one (a ray
// entering there comes from under the neighbour's shell). Slabs without a neighbour are the outer
// side's, drawn whole there.
PPOM_INLINE vec2 ppomDrawnSlabRange(PpomPrism p, uint prism, int k, bool inner)
{
    uint link = ppomNeighbor(prism, k);
#ifndef PPOM_USE_INSIDE_PASS
    if (inner) return link < PPOM_NEIGHBOR_SENTINELS ? vec2(p.wlo, min(ppomPrismRange(link >> 2).x, p.whi)) : vec2(p.whi, p.whi);
    if (ppomBoundaryHullOnly() && link < PPOM_NEIGHBOR_SENTINELS)
        return vec2(max(ppomPrismRange(link >> 2).y, p.wlo), p.whi);
#endif
    return vec2(p.wlo, p.whi);
}

// Vertex `corner` of hull face `face` (0 bottom, 1 top, 2 + 2k + half: slab k's two triangles).
// Slabs take the diagonal the cooker chose, so the two triangles bound the bilinear slab from
// outside: split a0-b1 gives (a0 b0 b1) (a0 b1 a1), split b0-a1 gives (a0 b0 a1) (b0 b1 a1). The
// split does not depend on the heights (slabTwist in ppom_core.h), so it bounds any strip of the
// slab too. An empty strip collapses onto one point (a degenerate triangle, not rasterized).
PPOM_INLINE vec3 ppomHullFaceCorner(PpomPrism p, uint prism, int face, int corner, bool inner)
{
    if (face == 0) {
        // From a camera inside the prism every face is a back face, the bottom too: wound
        // outward (0 2 1) like the others. So is the inner side's bottom. Otherwise the bottom
        // faces into the object: a ray through it sees the surface from behind, which a
        // single-sided glTF material does not show. Not rasterized (a degenerate triangle); the
        // ray test still uses the bottom as an exit.
        bool drawn = inner;
#ifdef PPOM_USE_INSIDE_PASS
        drawn = true;
#endif
        int c = !drawn ? 0 : (corner == 0 ? 0 : 3 - corner);
        return p.v[c] + p.wlo * p.n[c];
    }
    if (face == 1) return p.v[inner ? 0 : corner] + p.whi * p.n[inner ? 0 : corner];
    int k = (face - 2) / 2;
    vec2 range = ppomDrawnSlabRange(p, prism, k, inner);
    if (range.x >= range.y) return p.v[k] + p.whi * p.n[k];
    bool firstHalf = (face - 2) % 2 == 0;
    bool startToEnd = ((PPOM_LOAD(bDiagonals, prism) >> uint(k)) & 1u) != 0u;
    int c = firstHalf ? (corner < 2 ? corner : (startToEnd ? 2 : 3)) : (corner > 0 ? corner + 1 : (startToEnd ? 0 : 1));
    return ppomSlabCorner(p, k, c, range.x, range.y);
}

// The boundary hull's indexed draw (ppomBoundaryHullIndexed): ppom::DrawLists::hullIndices lists
// the triangles of ppomHullFaceCorner that are not empty, by hull vertex `prism * 24 + slot`, so the
// corners that a prism's faces share are one vertex, shaded once. Slot 3 * height + corner: corner
// `corner` of the base triangle at one of the heights those faces use, which are (with slab k's
// neighbour m) 0 the top whi, 1 the bottom wlo, 2 + k the exposed strip's foot max(whi of m, wlo),
// 5 + k the inner strip's head min(wlo of m, whi); the same expressions as ppomDrawnSlabRange's,
// so the same bits as the 24-vertex draw (a test compares the two). Loads one corner, not three.
PPOM_INLINE vec3 ppomHullSlotVertex(int vertexId, PPOM_OUT(uint) prism)
{
    prism = uint(vertexId) / 24u;
    int slot = vertexId % 24;
    int corner = slot % 3, height = slot / 3;
    vec2 range = ppomPrismRange(prism);
    float w = height == 0 ? range.y : range.x;
    if (height >= 2) {
        vec2 neighbor = ppomPrismRange(ppomNeighbor(prism, (height - 2) % 3) >> 2);
        w = height < 5 ? max(neighbor.y, range.x) : min(neighbor.x, range.y);
    }
    uint vtx = PPOM_LOAD(bIndices, PPOM_LOAD(bPrismTriangles, prism) * 3u + uint(corner));
    return ppomFetch3(vtx * 3u, false) + w * ppomFetch3(vtx * 3u, true);
}

// Hull vertex `vertexId` of the prism draw: its object-space position and prism. The boundary
// hull's indexed draw (ppomHullSlotVertex), or under PPOM_USE_HULL_UNINDEXED and in the inside
// pass 24 vertices per prism, then on an open shell 24 per prism of its inner side (every prism's
// whole hull, or the boundary's faces with the empty ones collapsed: ppomBoundaryHullOnly). A
// switch, not a branch on the frame block: a software rasterizer runs an untaken branch's code too
// (the 24-vertex path cost the indexed draw 35 to 40 ms a pass on the many-object floor, llvmpipe).
// C++ (the CPU tests) has both, chosen by the frame block.
PPOM_INLINE vec3 ppomHullVertex(int vertexId, PPOM_OUT(uint) prism)
{
#if !defined(PPOM_USE_INSIDE_PASS) && !defined(PPOM_USE_HULL_UNINDEXED)
#if defined(__cplusplus)
    if (ppomBoundaryHullIndexed())
#endif
        return ppomHullSlotVertex(vertexId, prism);
#endif
#if defined(PPOM_USE_INSIDE_PASS) || defined(PPOM_USE_HULL_UNINDEXED) || defined(__cplusplus)
    prism = uint(vertexId) / 24u;
    bool inner = false;
#ifndef PPOM_USE_INSIDE_PASS
    uint outerPrisms = ppomInnerHullPrisms();
    inner = outerPrisms > 0u && prism >= outerPrisms;
    if (inner) prism -= outerPrisms;
#endif
    int local = vertexId % 24;
    return ppomHullFaceCorner(ppomLoadPrism(prism), prism, local / 3, local % 3, inner);
#endif
}

// The clip position of hull or base vertex `pointObj`. Under the cost probe PPOM_COST_VERTEX_ONLY
// (ppom_fragment.h) every vertex is put outside the clip volume (w < 0 fails every clip plane),
// through a value the compiler cannot fold: the vertex work is done, nothing is rasterized.
PPOM_INLINE vec4 ppomVertexClip(vec3 pointObj)
{
    vec4 clip = ppomClipOf(pointObj);
#ifdef PPOM_COST_VERTEX_ONLY
    clip.w = -abs(clip.w) - 1.0f;
#endif
    return clip;
}

// Base vertex `vertexId` of a triangle-list draw: entry vertexId / 3 of the list names the
// triangle (every triangle for the baselines, those without a prism for the prism method), so
// the fragment stage can rebuild the triangle's frame from `tri` and `bary`.
PPOM_INLINE vec3 ppomBaseVertex(int vertexId, PPOM_OUT(uint) tri, PPOM_OUT(vec3) bary)
{
    tri = PPOM_LOAD(bTriangleList, uint(vertexId) / 3u);
    int corner = vertexId % 3;
    bary = ppomCornerBary(corner);
    return ppomFetch3(PPOM_LOAD(bIndices, tri * 3u + uint(corner)) * 3u, false);
}

PPOM_CORE_END

#endif
