// ppom_fragment.h - what the fragment stages compute, written once: prism POM (the view ray
// through the rasterized prism, its neighbours on demand, the march, the hit's depth and shade)
// and the base-mesh baselines (plain, and classic POM under PPOM_USE_CLASSIC_POM).
//
// Switches (ppom_variants.txt): PPOM_USE_INSIDE_PASS, PPOM_USE_HULL_VIEW, PPOM_USE_CLASSIC_POM,
// PPOM_USE_COUNTERS, and the hidden-fragment culling's PPOM_USE_CULL_HULL_DEPTH, _NEAREST, _BEHIND
// (ppomCulled, ppomRecordHit), and the resolve program's PPOM_USE_RESOLVE_NEAREST, _BEHIND_LIMIT,
// _WINNERS, _FINAL.
//
// Cost probes (RenderSettings::costProbe; bench/cost_breakdown.cpp, OpenGL's GLSL only): each
// takes one stage out of the frame, so the frame time it saves is that stage's cost. They change
// the picture (the benchmark reports by how much), never a shipped variant:
//   PPOM_COST_VERTEX_ONLY     the vertex stage's work, nothing rasterized (ppom_hull.h)
//   PPOM_COST_STOP_AT_FETCH   the fragment fetches its prism and sets up the ray, then writes it
//   PPOM_COST_STOP_AT_EXIT    ... and finds the ray's segment through the rasterized prism
//   PPOM_COST_STOP_AT_TRACE   ... and traces the ray to its hit (the walk too), then writes it
//   PPOM_COST_NO_CELL_WALK    the first hit from the segment's two ends: no cells, no patches (ppom_core.h)
//   PPOM_COST_NO_PATCH_SOLVE  the cells walked, each patch's crossing from the chord of its two ends
//   PPOM_COST_NO_EMERGENCE    a ray behind the surface never comes out (no search from behind)
//   PPOM_COST_NO_SHADING      the whole trace, the hit written without the material and BRDF
#ifndef PPOM_FRAGMENT_H
#define PPOM_FRAGMENT_H

#include "ppom_material.h"

PPOM_CORE_BEGIN

// A fragment's result; `covered` false means discard.
struct PpomFragment {
    bool covered;
    vec4 color;
    float depth;  // window-space depth in [0, 1]
};

// The ray's segment through one prism, and the march along it.
struct PpomTrace {
    bool inside;     // the ray crosses the prism
    PpomPrism prism;
    PpomPoint entry;
    PpomPoint exit;
    float s;         // hit parameter along entry -> exit; < 0: no hit in this prism
    bool behind;     // entered below the surface where the shell has no wall: sees it from behind
};

// How the walk came into a prism: the previous prism left at ray parameter t and height w through
// the slab over its edge from0 -> from1, at `along` (0 at from0, 1 at from1); the neighbour's edge
// across it is `toEdge`. toEdge -1: not by a hop.
struct PpomHop {
    int toEdge;
    float t;
    float w;
    float along;
    vec3 from1;
};

PPOM_INLINE PpomHop ppomNoHop()
{
    PpomHop h;
    h.toEdge = -1;
    h.t = 0.0f;
    h.w = 0.0f;
    h.along = 0.0f;
    h.from1 = PPOM_VEC3(0.0f);
    return h;
}

// The hop's exit as this prism's entry: the same point of the shared slab (welded directions, the
// same bilinear surface), its barycentrics moved onto this prism's edge (which runs the other way
// on a consistently wound mesh: the corners decide). face -1 where the point is not on this
// prism's part of the slab (the ray passes above or below it): then every face is tested.
// (Selects, not dynamic indexing: llvmpipe keeps a dynamically indexed vector in memory.)
PPOM_INLINE float ppomComponent(vec3 v, int i) { return i == 0 ? v.x : (i == 1 ? v.y : v.z); }
PPOM_INLINE vec3 ppomCorner(PpomPrism p, int i) { return i == 0 ? p.v[0] : (i == 1 ? p.v[1] : p.v[2]); }

PPOM_INLINE PpomPoint ppomHopEntry(PpomPrism p, PpomHop hop)
{
    PpomPoint e;
    e.t = hop.t;
    e.w = hop.w;
    e.bary = PPOM_VEC3(0.0f);
    e.face = -1;
    if (hop.toEdge < 0 || hop.w < p.wlo || hop.w > p.whi) return e;
    int j = hop.toEdge;
    vec3 toStart = ppomCorner(p, j) - hop.from1, toEnd = ppomCorner(p, j == 2 ? 0 : j + 1) - hop.from1;
    bool reversed = dot(toStart, toStart) <= dot(toEnd, toEnd);
    float atJ = reversed ? hop.along : 1.0f - hop.along;  // the weight of corner j; 1 - atJ of corner j + 1
    e.bary = j == 0 ? vec3(atJ, 1.0f - atJ, 0.0f) : (j == 1 ? vec3(0.0f, atJ, 1.0f - atJ) : vec3(1.0f - atJ, 0.0f, atJ));
    e.face = 2 + j;
    return e;
}

// Where a ray that starts behind the surface at s = 0 of the segment (uv0, w0) -> (uv1, w1)
// comes out of it: (s, 0) just past the start when it starts at the surface and rises above it
// (a tight bottom), else the first of four samples a texel of the footprint (at least 4, at most
// 64) that is not below it: (s, 0) above it, (s, 1) a landing: at it (within the hit tolerance),
// coming from clearly below at the sample before and going down again after it (or leaving
// through the bottom there): the ray came out above between two samples and comes down onto a
// floor, a hit there. (-1, 0): not within the segment. The hit search goes on from there.
PPOM_INLINE vec2 ppomEmergence(vec2 uv0, float w0, vec2 uv1, float w1, bool exitsBelow, PpomMarchParams m)
{
    const float justPast = 1e-3f;
    if (mix(w0, w1, justPast) - ppomHeightAt(mix(uv0, uv1, justPast), m) > m.hitTolerance) return vec2(justPast, 0.0f);
    vec2 footprint = (uv1 - uv0) * m.texSize;
    float n = clamp(ceil(4.0f * max(abs(footprint.x), abs(footprint.y))), 4.0f, 64.0f);
    float before = w0 - ppomHeightAt(uv0, m);
    for (float i = 1.0f; i <= n; i += 1.0f) {
        float s = i / n;
        float f = mix(w0, w1, s) - ppomHeightAt(mix(uv0, uv1, s), m);
        if (f >= -m.hitTolerance) {
            bool landing = before < -m.hitTolerance && f <= m.hitTolerance;
            float after = min(s + 0.5f / n, 1.0f);
            if (landing) landing = s >= 1.0f ? exitsBelow : mix(w0, w1, after) - ppomHeightAt(mix(uv0, uv1, after), m) < f;
            return vec2(s, landing ? 1.0f : 0.0f);
        }
        before = f;
    }
    return vec2(-1.0f, 0.0f);
}

// The ray through prism `prism`, entering as `hop` says (or every face tested), and its first hit.
// `underneath`: the walk came in from a prism where the ray was behind the surface.
PPOM_INLINE PpomTrace ppomTraceEntering(uint prism, vec3 o, vec3 d, PpomHop hop, bool underneath, PpomMarchParams m,
                                        PPOM_INOUT(int) steps)
{
    PpomTrace r;
    r.prism = ppomLoadPrism(prism);
    r.s = -1.0f;
    r.behind = false;
    r.inside = ppomPrismSegmentFrom(r.prism, o, d, ppomHopEntry(r.prism, hop), r.entry, r.exit);
    if (!r.inside) return r;
    vec2 uv0 = ppomPrismUv(r.prism, r.entry.bary), uv1 = ppomPrismUv(r.prism, r.exit.bary);
    // Entering through a slab already below the surface: across a shared edge the surface was hit
    // before (in the neighbour), but across a boundary (or towards a flat triangle) there is no
    // surface at all: the shell has no walls there. Through a bottom, through a shared slab below
    // the neighbour's range (an open shell's inner side), or on from a prism where it was behind
    // the surface, the ray comes from under the surface. Each way it sees the surface from
    // behind, which a single-sided glTF material does not show; where it comes out above it, it
    // may meet its front side further on (seen through an open shell's back). One hit search,
    // from the entry or from there: every copy of it costs a software rasterizer on every fragment.
    bool below = r.entry.w - ppomHeightAt(uv0, m) <= m.hitTolerance;
    if (below && r.entry.face >= 2) {
        uint link = ppomNeighbor(prism, r.entry.face - 2);
        r.behind = underneath || link >= PPOM_NEIGHBOR_SENTINELS || r.entry.w < ppomPrismRange(link >> 2).x;
    }
    r.behind = r.behind || (below && r.entry.face == 0);
#ifdef PPOM_COST_NO_EMERGENCE
    vec2 emergence = r.behind ? vec2(-1.0f, 0.0f) : PPOM_VEC2(0.0f);
#else
    vec2 emergence = r.behind ? ppomEmergence(uv0, r.entry.w, uv1, r.exit.w, r.exit.face == 0, m) : PPOM_VEC2(0.0f);
#endif
    float start = emergence.x;
    float s = ppomFirstHit(mix(uv0, uv1, max(start, 0.0f)), mix(r.entry.w, r.exit.w, max(start, 0.0f)), uv1, r.exit.w, m, steps);
    // Come out above the surface, a hit at the very start of the search is the ray's own way out
    // through the surface (the root of an upward crossing, rounded into the segment), not a front
    // hit; one at the surface (a landing) is.
    if (r.behind && emergence.y == 0.0f && s >= 0.0f && s * (1.0f - start) < 1e-3f) s = -1.0f;
    r.s = start < 0.0f || s < 0.0f ? -1.0f : start + s * (1.0f - start);
    // Out from behind and a hit: a front hit. Out and no hit: the ray is above the surface at the
    // exit, so the next prism is not entered from behind.
    if (r.behind && start >= 0.0f) r.behind = false;
    return r;
}

// The ray through one prism, every face tested.
PPOM_INLINE PpomTrace ppomTraceOne(uint prism, vec3 o, vec3 d, PpomMarchParams m, PPOM_INOUT(int) steps)
{
    return ppomTraceEntering(prism, o, d, ppomNoHop(), false, m, steps);
}

// The retries of a fragment whose ray misses the rasterized prism (ppomTraceFromHull): first its
// three edge neighbours, then the prisms around its corner whose vertex line the ray passes (corner
// -1: none near, ppomRingCorner), one way round, up to PPOM_RING_RETRIES of them. A pixel that the
// rasterizer gave to a strip at a vertex line, where the ray passes a rounding on the other side
// into a prism that shares only that vertex, belongs to one of those. Consistent winding: the
// neighbour across edge k runs it the other way, so the rasterized prism's corner k is the
// neighbour's corner j + 1 (j = link & 3), and the ring goes on across the neighbour's edge j + 1.
// `ring`: the last link around the corner (NONE: ended).
#define PPOM_RING_RETRIES 6
PPOM_INLINE uint ppomRetryLink(uint hullPrism, int retry, int corner, PPOM_INOUT(uint) ring)
{
    if (retry < 3) return ppomNeighbor(hullPrism, retry);
    if (corner < 0) return PPOM_NEIGHBOR_NONE;
    uint from = retry == 3 ? ppomNeighbor(hullPrism, corner) : ring;
    ring = PPOM_NEIGHBOR_NONE;
    if (from >= PPOM_NEIGHBOR_SENTINELS) return PPOM_NEIGHBOR_NONE;
    uint link = ppomNeighbor(from >> 2, int(((from & 3u) + 1u) % 3u));
    // Round to the edge neighbour on the corner's other side (tried already), or to the prism itself.
    uint closing = ppomNeighbor(hullPrism, corner == 0 ? 2 : corner - 1);
    if (link >= PPOM_NEIGHBOR_SENTINELS || (link >> 2) == hullPrism || (closing < PPOM_NEIGHBOR_SENTINELS && (link >> 2) == (closing >> 2)))
        return PPOM_NEIGHBOR_NONE;
    ring = link;
    return link;
}

// The corner of prism p whose vertex line (corner + s * its extrusion direction) passes nearest the
// ray's line, or -1 where none passes within 0.05 pixel (`pixel`: object units a pixel at the hull
// point; 0 in C++, which has no pixels: then 1 % of the base triangle's longest edge): the ring
// retries' corner. The bound keeps the ring to rays at a vertex line, where the rasterizer's snap
// (1/256 pixel) and the exact test can disagree; a helper invocation's ray, off the triangle by up
// to a pixel, seldom passes that near one (where PPOM_HELPER_INVOCATION cannot stop it: GLSL ES,
// glslang's HLSL).
PPOM_INLINE float ppomVertexLineDistance(vec3 v, vec3 n, vec3 o, vec3 d)
{
    vec3 c = cross(d, n);
    float cc = dot(c, c);
    vec3 ov = v - o;
    if (cc < 1e-12f * dot(n, n)) return length(cross(ov, d));  // the ray along the vertex line
    return abs(dot(ov, c)) * inversesqrt(cc);
}

PPOM_INLINE int ppomRingCorner(PpomPrism p, vec3 o, vec3 d, float pixel)
{
    float d0 = ppomVertexLineDistance(p.v[0], p.n[0], o, d);
    float d1 = ppomVertexLineDistance(p.v[1], p.n[1], o, d);
    float d2 = ppomVertexLineDistance(p.v[2], p.n[2], o, d);
    vec3 e0 = p.v[1] - p.v[0], e1 = p.v[2] - p.v[1], e2 = p.v[0] - p.v[2];
    float edge = sqrt(max(dot(e0, e0), max(dot(e1, e1), dot(e2, e2))));
    int corner = d0 <= d1 && d0 <= d2 ? 0 : (d1 <= d2 ? 1 : 2);
    return min(d0, min(d1, d2)) <= (pixel > 0.0f ? 0.05f * pixel : 0.01f * edge) ? corner : -1;
}

// The ray from the camera through hull point `hullObj` of prism `hullPrism`, traced to its hit
// (`pixel`: object units a pixel there, 0 in C++; ppomRingCorner).
// The rasterizer and the exact ray test round differently at shared edges (most at grazing
// angles): a ray that misses its own prism entirely belongs to a neighbour, tried in turn. Then
// the walk, front to back: without a hit, follow the ray out through the exit slab into the
// neighbour, until the first hit, until it leaves the shell (through a top, a boundary slab, or
// above the neighbour: a re-entry has its own fragment) or up to the hop cap. The entry into the
// neighbour is the exit here: only the new exit is computed (ppomPrismSegmentFrom).
// One loop with one ppomTraceOne: a software rasterizer runs every copy of a call on every
// fragment, taken or not (llvmpipe: a separate retry loop cost 25-30 % of the frame).
PPOM_INLINE PpomTrace ppomTraceFromHull(vec3 o, vec3 d, uint hullPrism, float pixel, PpomMarchParams m, PPOM_INOUT(int) steps)
{
    uint current = hullPrism;
    int retries = 0;      // neighbours of the rasterized prism tried after it missed (ppomRetryLink)
    int ringCorner = 0;
    uint ring = PPOM_NEIGHBOR_NONE;
    int hops = 0;
    bool crossed = false;  // some prism on the ray was crossed: the walk has begun
    bool underneath = false;  // the ray entered the shell below the surface and is below it still
    PpomHop hop = ppomNoHop();
    // (The trace, the prism's geometry in it, is carried from pass to pass: carrying only the
    // segment and loading the last prism again after the loop was 3 to 8 % slower on llvmpipe.)
    PpomTrace r;
    for (int i = 0; i <= 3 + PPOM_RING_RETRIES + ppomHopCap(); ++i) {
        r = ppomTraceEntering(current, o, d, hop, underneath, m, steps);
        underneath = r.behind;  // still behind the surface at the exit: the next prism is entered from behind
        // A ray that only grazes the rasterized prism: a segment of a few ulps at a shared edge or
        // corner (the rasterizer put the pixel on this side of the edge, the exact test puts the
        // ray on the other), without a hit and leaving through a top, a bottom or a boundary. It
        // belongs to a neighbour, tried as if this prism had been missed. (Leaving through a
        // shared slab, the hop goes on: chains of such segments pass a vertex.) A short segment from
        // the bottom to the top, or back, crosses a prism of zero thickness (constant heights), as a
        // ray through an open shell's inner side does: a crossing, not a graze (retried, such
        // fragments made the open cylinder-thin's frame 1.19x as long on llvmpipe).
        bool throughSheet = r.entry.face >= 0 && r.entry.face + r.exit.face == 1;
        bool grazed = !crossed && r.inside && r.s < 0.0f && r.exit.t - r.entry.t <= 1e-5f * r.exit.t && !throughSheet &&
                      (r.exit.face < 2 || ppomNeighbor(current, max(r.exit.face - 2, 0)) >= PPOM_NEIGHBOR_SENTINELS);
        crossed = crossed || (r.inside && !grazed);
        underneath = underneath && !grazed;
        // Every retry follows a miss of the rasterized prism, whose geometry r holds only now.
        if (i == 0 && !crossed) ringCorner = ppomRingCorner(r.prism, o, d, pixel);
        uint next = PPOM_NEIGHBOR_NONE;
        if (!crossed) {
            for (; retries < 3 + PPOM_RING_RETRIES && next >= PPOM_NEIGHBOR_SENTINELS; ++retries) next = ppomRetryLink(hullPrism, retries, ringCorner, ring);
        } else if (r.inside && r.s < 0.0f && hops < ppomHopCap() && r.exit.face >= 2) {
            next = ppomNeighbor(current, r.exit.face - 2);
            // Leaving below the neighbour's range, the ray is under the neighbour's surface: it
            // meets it at the shared slab, a wall. A height field continuous across the edge never
            // gets here (the edge's height lies in both ranges, below the ray); one whose UVs differ
            // on the two sides does: the pole corners of a UV sphere's fan carry one u per slice,
            // so the fan's prisms meet in steps, the highest at the u = 0/1 seam (issue 21).
            // (From underneath, the ray passes below the neighbour's shell: behind the surface.)
            if (next < PPOM_NEIGHBOR_SENTINELS && r.exit.w < ppomPrismRange(next >> 2).x) {
                if (!underneath) r.s = 1.0f;
                next = PPOM_NEIGHBOR_NONE;
            }
            // (Leaving above the neighbour's range, the ray leaves the shell through the exposed
            // strip, and its re-entry through the neighbour's top has a fragment of its own; the walk
            // still goes on: stopping here cut the hops by 5 % and raised the pinhole sweep from 4
            // to 64 on the sphere, as the re-entry's fragment is not always rasterized.)
            if (next < PPOM_NEIGHBOR_SENTINELS) {
                hops += 1;
                int k = r.exit.face - 2, k1 = k == 2 ? 0 : k + 1;
                float a = ppomComponent(r.exit.bary, k), b = ppomComponent(r.exit.bary, k1);
                hop.toEdge = int(next & 3u);
                hop.t = r.exit.t;
                hop.w = r.exit.w;
                hop.along = b / max(a + b, 1e-20f);
                hop.from1 = ppomCorner(r.prism, k1);
            }
        }
        // The walk from a neighbour tried in the rasterized prism's place ended without a hit: the
        // next neighbour. (A ray that passes a few ulps above the rasterized prism's top, over its
        // shared edge, enters the neighbour there through its exposed strip; the rasterizer gave the
        // pixel to the lower top, and the first neighbour tried may be another one: the ray
        // crosses it first and leaves the shell above the rasterized prism.)
        if (next >= PPOM_NEIGHBOR_SENTINELS && retries > 0 && crossed && !(r.inside && r.s >= 0.0f)) {
            for (; retries < 3 + PPOM_RING_RETRIES && next >= PPOM_NEIGHBOR_SENTINELS; ++retries) next = ppomRetryLink(hullPrism, retries, ringCorner, ring);
            crossed = false;
            underneath = false;
            hop = ppomNoHop();
        }
        if (next >= PPOM_NEIGHBOR_SENTINELS) break;
        current = next >> 2;
    }
    PPOM_COUNT(PPOM_COUNTER_HOPS, uint(hops));
    return r;
}

#if defined(PPOM_CULLING)
// Hidden-fragment culling (FramePlan::cullHiddenFragments, render_plan.h Phase), for a rasterizer
// that tests a depth-writing fragment only after it ran (llvmpipe, lavapipe): the hit is never in
// front of its hull fragment (the hull contains the prism), so a fragment whose hull lies behind a
// depth already drawn cannot be seen. The culling variants write no depth, so the depth test runs
// before them and rejects such fragments whole (llvmpipe skips a block of pixels that all fail; a
// test in the shader still runs the shader for the block). They record their hits' depth in
// bHitDepth instead, a minimum per pixel, which the resolve passes move into the depth buffer.
// The frame draws the hulls' depth alone (CULL_HULL_DEPTH: biased back by a few units, so coplanar
// hull faces tie, and counting the hull fragments of each pixel); the nearest hull fragments
// (CULL_NEAREST: depth test LEQUAL against it); the others in front of what that drew (CULL_BEHIND:
// LESS against it, twice: once to find each pixel's nearest hit, then to shade it), where the pixel
// has more than one.
PPOM_INLINE uint ppomPixelIndex(vec4 fragCoord)
{
    ivec2 pixel = ivec2(PPOM_XY(fragCoord));
    return uint(pixel.y * ppomTargetWidth() + pixel.x);
}

// The pixel's hull-fragment count, after its hit depths in bHitDepth.
PPOM_INLINE uint ppomHullCountIndex(vec4 fragCoord)
{
    return ppomPixelIndex(fragCoord) + uint(ppomTargetWidth()) * uint(ppomTargetHeight());
}
#endif

#if defined(PPOM_USE_CULL_HULL_DEPTH)
PPOM_INLINE void ppomCountHullFragment(vec4 fragCoord) { PPOM_ATOMIC_ADD(bHitDepth, ppomHullCountIndex(fragCoord), 1u); }
#endif

// True where hidden-fragment culling drops the fragment before the trace (never in the other
// variants): in CULL_BEHIND, the nearest hull fragment, which CULL_NEAREST traced (the depth test
// cannot tell it from those behind it, both lie in front of the depth that phase drew). The entry
// points skip ppomPrismFragment for it. (A culled pixel's neighbours in its quad take their
// derivatives from its interpolated inputs, which a software rasterizer keeps.)
#if defined(PPOM_USE_CULL_BEHIND)
PPOM_INLINE bool ppomCulled(vec4 fragCoord)
{
    return fragCoord.z <= PPOM_TEXEL_FETCH(uNearestHullDepth, ivec2(PPOM_XY(fragCoord))).x;
}
#else
#define ppomCulled(fragCoord) false
#endif

#if defined(PPOM_USE_CULL_NEAREST) || defined(PPOM_USE_CULL_BEHIND)
// The hit at window depth `depth` into the pixel's minimum; true where it is the nearest so far (in
// the shading pass of CULL_BEHIND, where every hit is in: the nearest).
PPOM_INLINE bool ppomRecordHit(vec4 fragCoord, float depth)
{
    uint bits = floatBitsToUint(depth), before = 0u;
    PPOM_ATOMIC_MIN(bHitDepth, ppomPixelIndex(fragCoord), bits, before);
    return bits <= before;
}
#endif

#if defined(PPOM_USE_RESOLVE)
// True where the resolve pass keeps the depth buffer's value (the entry point discards): before the
// CULL_BEHIND passes, where more than one hull fragment covers the pixel (elsewhere its one fragment
// was the nearest, traced already, and depth 0 turns the passes away).
PPOM_INLINE bool ppomResolveKeeps(vec4 fragCoord)
{
#if defined(PPOM_USE_RESOLVE_BEHIND_LIMIT)
    return PPOM_LOAD(bHitDepth, ppomHullCountIndex(fragCoord)) > 1u;
#else
    return false;
#endif
}

// The resolve passes' depth for the pixel (render_plan.h Phase): after the nearest fragments, their
// hits (1 where none); before the CULL_BEHIND passes, 0 (where it does not keep the depth); after the first CULL_BEHIND pass, the hit where one behind beat the depth
// drawn before (FIRST_PASS_DEPTH), else 0, so that the shading pass runs only there; at the end, the
// nearer of the two.
PPOM_INLINE float ppomResolvedDepth(vec4 fragCoord)
{
#if defined(PPOM_USE_RESOLVE_BEHIND_LIMIT)
    return 0.0f;
#elif defined(PPOM_USE_RESOLVE_NEAREST)
    return uintBitsToFloat(PPOM_LOAD(bHitDepth, ppomPixelIndex(fragCoord)));
#else
    float hit = uintBitsToFloat(PPOM_LOAD(bHitDepth, ppomPixelIndex(fragCoord)));
    float before = PPOM_TEXEL_FETCH(uFirstPassDepth, ivec2(PPOM_XY(fragCoord))).x;
#if defined(PPOM_USE_RESOLVE_WINNERS)
    // (A little behind the hit: a hit at the hull's own surface, computed from the ray, can lie a
    // rounding in front of the rasterized hull depth, which the shading pass's LEQUAL then rejects.)
    return hit < before ? min(hit + 1.0f / 1048576.0f, 1.0f) : 0.0f;
#else
    return min(hit, before);
#endif
#endif
}
#endif

PPOM_INLINE PpomFragment ppomDiscard()
{
    PpomFragment f;
    f.covered = false;
    f.color = PPOM_VEC4(0.0f);
    f.depth = 1.0f;
    return f;
}

// The cost probes that stop early: what the fragment has computed by then goes into its colour,
// so the compiler keeps the work (covered at the hull's depth).
PPOM_INLINE PpomFragment ppomCostProbeFragment(uint hullPrism, vec3 o, vec3 d, vec3 hullObj, vec4 fragCoord)
{
    PpomFragment f;
    f.covered = true;
    f.depth = fragCoord.z;
    PpomPrism p = ppomLoadPrism(hullPrism);
    PpomMarchParams m = ppomMarchParams(ppomFade(hullObj));
    f.color = vec4(dot(d, p.v[0] + p.n[1] + p.v[2] - o), p.t[0].x + p.t[2].y, p.whi - p.wlo + m.heightScale, 1.0f);
#ifdef PPOM_COST_STOP_AT_EXIT
    PpomPoint entry, exit;
    bool inside = ppomPrismSegment(p, o, d, entry, exit);
    f.color = vec4(exit.t - entry.t, exit.w, (inside ? 1.0f : 0.0f) + f.color.x, 1.0f);
#endif
    return f;
}

// Prism POM for the hull fragment at object-space point hullObj of prism hullPrism:
// intersect the view ray with the true prism, march the height field between entry and exit, a
// miss is discarded (the silhouette), a hit gets its true depth. fragCoord: window position.
PPOM_INLINE PpomFragment ppomPrismFragment(vec3 hullObj, uint hullPrism, vec4 fragCoord)
{
    PPOM_COUNT(PPOM_COUNTER_FRAGMENT_INVOCATIONS, 1u);
    PpomFragment f = ppomDiscard();
    // Texture footprints from the rasterized hull (smooth), in uniform control flow.
    vec3 dPdx = PPOM_DDX(hullObj), dPdy = PPOM_DDY(hullObj);
    // A helper invocation (a pixel of the quad outside the hull triangle, run for the derivatives
    // above) writes nothing: it stops here. Traced, its ray, extrapolated off the triangle, mostly
    // misses the prism and tries the neighbours, and its lanes keep their block in the walk's loop
    // (llvmpipe: 1.34x the bricks sphere's frame, 1.64x the 18,000-triangle cylinder's). Helper
    // lanes' atomics and outputs do nothing, so the counters never saw this work.
    if (PPOM_HELPER_INVOCATION) return f;
#if defined(PPOM_USE_CULL_BEHIND)
    // What the nearest fragments drew (ppomCulled kept this fragment: its hull lies in front of it).
    float cullLimit = PPOM_TEXEL_FETCH(uFirstPassDepth, ivec2(PPOM_XY(fragCoord))).x;
#endif
#if defined(PPOM_USE_CULL_HULL_DEPTH)
    ppomCountHullFragment(fragCoord);
#endif
#if defined(PPOM_USE_HULL_VIEW) || defined(PPOM_USE_CULL_HULL_DEPTH)
    f.covered = true;  // debug: the rasterized hull itself, at its own depth
    f.color = vec4(1.0f, 0.0f, 1.0f, 1.0f);
    f.depth = fragCoord.z;
    return f;
#endif
    vec3 o = ppomCameraObj();
    vec3 d = normalize(hullObj - o);
#if defined(PPOM_COST_STOP_AT_FETCH) || defined(PPOM_COST_STOP_AT_EXIT)
    return ppomCostProbeFragment(hullPrism, o, d, hullObj, fragCoord);
#endif
#ifdef PPOM_USE_INSIDE_PASS
    // The camera is in the shell: the renderer draws the hulls' back faces too, and this pass
    // shades only the prism around the camera (its front faces lie behind the camera). The prisms
    // further along the ray are drawn by their front faces in the ordinary pass.
    vec3 startBary;
    float startW;
    if (!ppomPrismParameters(ppomLoadPrism(hullPrism), o, 1e-4f, startBary, startW)) return f;
#endif
    PpomMarchParams m = ppomMarchParams(ppomFade(hullObj));
    int steps = 0;
    PpomTrace r = ppomTraceFromHull(o, d, hullPrism, sqrt(max(dot(dPdx, dPdx), dot(dPdy, dPdy))), m, steps);
    PPOM_COUNT(PPOM_COUNTER_MARCH_STEPS, uint(steps));
#ifdef PPOM_COST_STOP_AT_TRACE
    f.covered = true;
    f.color = vec4(r.s, r.exit.t, r.inside ? 1.0f : 0.0f, 1.0f);
    f.depth = fragCoord.z;
    return f;
#endif
    if (!r.inside || r.s < 0.0f) return f;
#ifdef PPOM_USE_INSIDE_PASS
    // A camera below the surface sees it from behind, which a single-sided material does not show.
    if (r.s == 0.0f && r.entry.face < 0) return f;
#endif
    vec2 uv0 = ppomPrismUv(r.prism, r.entry.bary), uv1 = ppomPrismUv(r.prism, r.exit.bary);
    vec3 bary = mix(r.entry.bary, r.exit.bary, r.s);
    float w = mix(r.entry.w, r.exit.w, r.s);
    vec4 clip = ppomClipOf(ppomPrismPoint(r.prism, bary, w));
    f.covered = true;
    f.depth = clamp(PPOM_WINDOW_DEPTH(clip), 0.0f, 1.0f);
#if defined(PPOM_USE_CULL_BEHIND)
    if (f.depth >= cullLimit) return ppomDiscard();  // behind what the nearest fragments drew: not shaded
#endif
    PPOM_COUNT(PPOM_COUNTER_SHADED_FRAGMENTS, 1u);
#ifdef PPOM_COST_NO_SHADING
    f.color = vec4(bary.xy, w, 1.0f);  // alpha 1: covered, as the shaded hit is
    return f;
#endif
    bool keep = true;
    f.color = ppomShade(r.prism, bary, mix(uv0, uv1, r.s), w, m, ppomPixelRotation(PPOM_XY(fragCoord)),
                        ppomPrismPoint(r.prism, bary, w), dPdx, dPdy, false, keep);
    // MASK: a cut-away hit is discarded; the ray does not go on to what lies behind it in the relief.
    if (!keep) return ppomDiscard();
#if defined(PPOM_USE_CULL_NEAREST) || defined(PPOM_USE_CULL_BEHIND)
    if (!ppomRecordHit(fragCoord, f.depth)) return ppomDiscard();  // a nearer hit of this pixel came first
#endif
    return f;
}

// Classic parallax occlusion mapping [3]: the ray enters the relief's top at this fragment and
// leaves its bottom further along the view direction in texture space; the march between them
// moves the UV and height (no silhouette, the base surface's depth).
PPOM_INLINE void ppomClassicPom(PpomPrism p, vec3 bary, vec3 pointObj, PpomMarchParams m, PPOM_INOUT(vec2) uv,
                                PPOM_INOUT(float) h)
{
    vec3 gu, gv;
    ppomUvGradients(p, gu, gv);
    vec3 n = normalize(bary.x * p.n[0] + bary.y * p.n[1] + bary.z * p.n[2]);
    vec3 d = normalize(pointObj - ppomCameraObj());
    float dn = dot(d, n);
    if (!(dn < -1e-4f)) return;  // grazing or from behind (and NaN): no offset
    float depth = p.whi - p.wlo;
    vec3 along = d * (depth / -dn);  // from the top to the bottom of the relief
    vec2 uvBottom = uv + vec2(dot(along, gu), dot(along, gv));
    int steps = 0;
    float s = ppomMarch(uv, p.whi, uvBottom, p.wlo, m, steps);  // engines' POM: always the march
    PPOM_COUNT(PPOM_COUNTER_MARCH_STEPS, uint(steps));
    if (s >= 0.0f) {
        uv = mix(uv, uvBottom, s);
        h = mix(p.whi, p.wlo, s);
    }
}

// The base-mesh baselines at point pointObj of triangle tri (barycentrics bary): the material
// with the height map's shading normal; classic POM under PPOM_USE_CLASSIC_POM. Not covered:
// cut away by MASK.
PPOM_INLINE PpomFragment ppomBaseFragment(vec3 pointObj, uint tri, vec3 bary, vec4 fragCoord)
{
    PPOM_COUNT(PPOM_COUNTER_FRAGMENT_INVOCATIONS, 1u);
    vec3 dPdx = PPOM_DDX(pointObj), dPdy = PPOM_DDY(pointObj);
    if (PPOM_HELPER_INVOCATION) return ppomDiscard();  // only for the derivatives (as in ppomPrismFragment)
    PpomPrism p = ppomLoadBaseTriangle(tri);
    PpomMarchParams m = ppomMarchParams(ppomFade(pointObj));
    vec2 uv = ppomPrismUv(p, bary);
    float h = ppomHeightAt(uv, m);
#ifdef PPOM_USE_CLASSIC_POM
    ppomClassicPom(p, bary, pointObj, m, uv, h);
    bary = ppomBaryOfUv(p, uv, bary);  // the material's textures move with the offset as well
#endif
    PPOM_COUNT(PPOM_COUNTER_SHADED_FRAGMENTS, 1u);
    PpomFragment f;
    f.covered = true;
#ifdef PPOM_COST_NO_SHADING
    f.color = vec4(uv, h, 1.0f);
    f.depth = fragCoord.z;
    return f;
#endif
    f.color = ppomShade(p, bary, uv, h, m, ppomPixelRotation(PPOM_XY(fragCoord)), pointObj, dPdx, dPdy, true, f.covered);
    f.depth = fragCoord.z;
    return f;
}

PPOM_CORE_END

#endif
