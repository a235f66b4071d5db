// ppom_core.h - all of prism POM's math, written once: the cooker (slab diagonals), the runtime's
// CPU tests and the GLSL and HLSL entry points compile this same file through ppom_lang.h.
//
// References
//  [1] Dachsbacher, Tatarchuk 2007, Prism Parallax Occlusion Mapping with Accurate Silhouette
//      Generation (the method: prisms, constant texture-space gradient, horizon shadows and AO).
//  [2] Ramsey, Potter, Hansen 2004, Ray Bilinear Patch Intersections (the slabs).
//  [3] Tatarchuk 2006, Dynamic Parallax Occlusion Mapping (the march and its refinement).
//
// The entry point defines, before including this file (C++: anywhere in namespace ppom::core):
//   float ppomSampleHeight(vec2 uv);             bilinear sample of level 0, 0..1
//   float ppomFilteredMaxHeight(vec2 uv, int k); level k sampled bilinearly (horizons), 0..1
//   vec4 ppomPatchTexels(ivec2 c);               level-0 texels c, c + (1,0), c + (0,1), c + (1,1), wrapped, 0..1
//   float ppomBoundTexel(ivec2 texel, int k);    max-mip level k (>= 1) texel, wrapped, 0..1
//   ivec2 ppomLevelSize(int k);                  level k size in texels
#ifndef PPOM_CORE_H
#define PPOM_CORE_H

#include "ppom_lang.h"

PPOM_CORE_BEGIN

// Provided by the entry point (declared here so the core compiles before their definitions).
float ppomSampleHeight(vec2 uv);
float ppomFilteredMaxHeight(vec2 uv, int level);
vec4 ppomPatchTexels(ivec2 corner);           // the bilinear patch with level-0 texel `corner` at its (0, 0)
float ppomBoundTexel(ivec2 texel, int level);  // level >= 1
ivec2 ppomLevelSize(int level);                // size of level `level` in texels
#if defined(PPOM_USE_COUNTERS)
void ppomCountWork(int cellTests, int patchSolves);  // the exact hit's work, into the frame's counters
#endif

// ---- slab diagonals (used by the cooker) ----------------------------------------------------

// Twist of the slab over base edge a -> b with extrusion directions na, nb, seen from the prism
// whose base triangle winds a -> b counter-clockwise.
//
// The slab is the bilinear patch between bottom corners a + lo*na, b + lo*nb and top corners
// a + hi*na, b + hi*nb. The patch lies inside the tetrahedron of its four corners, whose boundary
// is the two possible triangulations; the crease of diagonal bottom(a) -> top(b) sits at
// (hi - lo) * (nb - na) / 4 from the patch centre. The value returned is that offset's component
// along the slab's outward direction (b - a) x (na + nb): positive means the crease of the
// bottom(a) -> top(b) split points out of the prism, so that split bounds the patch from outside
// ([2]; the paper's "pointing outwards").
//
// Symmetry the shell relies on: the neighbour across the edge evaluates slabTwist(b, a, nb, na)
// and gets the bit-identical value (each factor flips sign exactly), so both sides agree on the
// geometry and each takes the split that is outward for itself.
PPOM_INLINE float slabTwist(vec3 a, vec3 b, vec3 na, vec3 nb)
{
    return dot(nb - na, cross(b - a, na + nb));
}

// True when slab a -> b should be split along bottom(a) -> top(b). A planar slab (twist exactly
// zero) takes bottom(b) -> top(a); both splits lie on the plane then.
PPOM_INLINE bool slabSplitsBottomStartToTopEnd(vec3 a, vec3 b, vec3 na, vec3 nb)
{
    return slabTwist(a, b, na, nb) > 0.0f;
}

// ---- the prism ----------------------------------------------------------------------------

// One prism in object space: base corners, welded extrusion directions, height-map UVs (with
// the material's uvTransform applied) and the height range [wlo, whi] in object units.
struct PpomPrism {
    vec3 v[3];
    vec3 n[3];
    vec2 t[3];
    float wlo;
    float whi;
    uint tri;  // its base triangle (set by the frame layer's loaders; the material reads its streams by it)
};

// A point of the prism: ray parameter, barycentrics on the base triangle and height.
struct PpomPoint {
    float t;
    vec3 bary;
    float w;
    int face;  // 0 bottom, 1 top, 2 + k slab over edge k (corner k -> k + 1)
};

// P(b, w) = sum_k b_k (v_k + w n_k)  (schemas/PPOM_prism_shell/README.md, "The prism").
PPOM_INLINE vec3 prismPoint(vec3 v0, vec3 v1, vec3 v2, vec3 n0, vec3 n1, vec3 n2, vec3 bary, float w)
{
    return bary.x * (v0 + w * n0) + bary.y * (v1 + w * n1) + bary.z * (v2 + w * n2);
}

PPOM_INLINE vec3 ppomPrismPoint(PpomPrism p, vec3 bary, float w)
{
    return prismPoint(p.v[0], p.v[1], p.v[2], p.n[0], p.n[1], p.n[2], bary, w);
}

PPOM_INLINE vec2 ppomPrismUv(PpomPrism p, vec3 bary)
{
    return bary.x * p.t[0] + bary.y * p.t[1] + bary.z * p.t[2];
}

PPOM_INLINE vec3 ppomCornerBary(int k)
{
    return vec3(k == 0 ? 1.0f : 0.0f, k == 1 ? 1.0f : 0.0f, k == 2 ? 1.0f : 0.0f);
}

// ---- ray / triangle and ray / bilinear patch ----------------------------------------------------

// Double-sided ray/triangle test (Moller-Trumbore). hit = (t, b1, b2) with b0 = 1 - b1 - b2;
// margin: the smallest barycentric before clamping (negative: accepted by the tolerance); side:
// d . ((p1 - p0) x (p2 - p0)), the side the ray crosses to (the determinant, negated).
PPOM_INLINE bool rayTriangleMargin(vec3 o, vec3 d, vec3 p0, vec3 p1, vec3 p2, PPOM_OUT(vec3) hit, PPOM_OUT(float) margin,
                                   PPOM_OUT(float) side)
{
    hit = PPOM_VEC3(0.0f);
    margin = -1.0f;
    side = 0.0f;
    vec3 e1 = p1 - p0;
    vec3 e2 = p2 - p0;
    vec3 pv = cross(d, e2);
    float det = dot(e1, pv);
    // The ray lies in the triangle's plane, or the triangle has no area: det is rounding noise
    // (below 1e-6 of |e1| |e2| |d|), and so would the barycentrics be.
    if (!(det * det > 1e-12f * dot(e1, e1) * dot(e2, e2) * dot(d, d))) return false;
    float inv = 1.0f / det;
    vec3 tv = o - p0;
    float b1 = dot(tv, pv) * inv;
    vec3 qv = cross(tv, e1);
    float b2 = dot(d, qv) * inv;
    // A sliver of tolerance, then clamped back: a ray through a shared edge or vertex must hit at
    // least one of the faces that meet there (the rasterizer sent it here because it does).
    const float eps = 1e-5f;
    if (b1 < -eps || b2 < -eps || b1 + b2 > 1.0f + eps) return false;
    margin = min(min(b1, b2), 1.0f - b1 - b2);
    side = -det;
    b1 = clamp(b1, 0.0f, 1.0f);
    b2 = clamp(b2, 0.0f, 1.0f - b1);
    hit = vec3(dot(e2, qv) * inv, b1, b2);
    return true;
}

PPOM_INLINE bool rayTriangle(vec3 o, vec3 d, vec3 p0, vec3 p1, vec3 p2, PPOM_OUT(vec3) hit)
{
    float margin;
    float side;
    return rayTriangleMargin(o, d, p0, p1, p2, hit, margin, side);
}

// Where the ray meets the ruling of the patch at parameter u, if it does within the patch:
// hit = (t, u, v). The ruling runs from bottom(u) to top(u); closest points of two lines.
// margin: the smallest of u, 1 - u, v, 1 - v before clamping.
PPOM_INLINE bool rayRulingMargin(vec3 o, vec3 d, vec3 p00, vec3 p10, vec3 p01, vec3 p11, float u, PPOM_OUT(vec3) hit,
                                 PPOM_OUT(float) margin)
{
    hit = PPOM_VEC3(0.0f);
    margin = -1.0f;
    if (!(u >= -1e-5f && u <= 1.0f + 1e-5f)) return false;
    float uMargin = min(u, 1.0f - u);
    u = clamp(u, 0.0f, 1.0f);
    vec3 base = mix(p00, p10, u);
    vec3 ruling = mix(p01, p11, u) - base;
    vec3 w0 = o - base;
    // Closest points of the two lines, in Lagrange's form: |d x r|^2 instead of
    // |d|^2 |r|^2 - (d.r)^2, which cancels to rounding noise for a ray (nearly) parallel to the
    // ruling and let that noise through as a hit.
    vec3 n = cross(d, ruling);
    float denom = dot(n, n);
    float rr = dot(ruling, ruling);
    if (!(denom > 1e-12f * dot(d, d) * rr)) return false;  // ray parallel to the ruling
    // The quadratic makes the ruling and the ray coplanar, but a root of a ray parallel to some
    // ruling (or a rounded root) gives skew lines: their distance |w0 . n| / |n| must be small
    // against the patch (~2e-5 of its size) and the rounding of its coordinates (1e-6 of them).
    vec3 edge = p10 - p00;
    float miss = dot(w0, n);
    if (miss * miss > denom * (3e-10f * (rr + dot(edge, edge)) + 1e-12f * dot(base, base))) return false;
    float t = dot(n, cross(ruling, w0)) / denom;
    float v = dot(n, cross(d, w0)) / denom;
    if (!(v >= -1e-5f && v <= 1.0f + 1e-5f)) return false;
    margin = min(uMargin, min(v, 1.0f - v));
    hit = vec3(t, u, clamp(v, 0.0f, 1.0f));
    return true;
}

PPOM_INLINE bool rayRuling(vec3 o, vec3 d, vec3 p00, vec3 p10, vec3 p01, vec3 p11, float u, PPOM_OUT(vec3) hit)
{
    float margin;
    return rayRulingMargin(o, d, p00, p10, p01, p11, u, hit, margin);
}

// Ray / bilinear patch P(u, v) = mix(mix(p00, p10, u), mix(p01, p11, u), v) [2]: the ray meets the
// ruling at u when bottom(u) - o, the ruling and d are coplanar, a quadratic A u^2 + B u + C = 0.
// Solved in the cancellation-free form, so the planar patches of spheres and cylinders (where A
// or even B vanish) lose no precision: with A = 0 the second root is -C / B, the linear solution.
// Returns the number of hits (0, 1 or 2), nearest first. `touch`: the one hit is a double root, a
// ray tangent to the patch (or within rounding of it) that touches it without crossing. m0, m1:
// the hits' margins (rayRulingMargin). s0, s1: the side each hit crosses to, d . (Pu x Pv): the
// quadratic's derivative at the root (the triple product it is made of differentiates to it),
// +-sqrt(disc), so no normal needs computing.
PPOM_INLINE int rayBilinearPatchTouch(vec3 o, vec3 d, vec3 p00, vec3 p10, vec3 p01, vec3 p11, PPOM_OUT(vec3) h0,
                                      PPOM_OUT(vec3) h1, PPOM_OUT(bool) touch, PPOM_OUT(float) m0, PPOM_OUT(float) m1,
                                      PPOM_OUT(float) s0, PPOM_OUT(float) s1)
{
    touch = false;
    m0 = -1.0f;
    m1 = -1.0f;
    s0 = 0.0f;
    s1 = 0.0f;
    float m;
    h0 = PPOM_VEC3(0.0f);
    h1 = PPOM_VEC3(0.0f);
    vec3 q0 = p00 - o;
    vec3 q1 = p10 - p00;
    vec3 r0 = p01 - p00;
    vec3 r1 = (p11 - p01) - q1;
    float A = dot(cross(q1, r1), d);
    float B = dot(cross(q0, r1) + cross(q1, r0), d);
    float C = dot(cross(q0, r0), d);
    float disc = B * B - 4.0f * A * C;
    // A tangent ray (double root) may come out slightly negative after rounding.
    if (disc < 0.0f && disc > -1e-6f * (B * B + abs(4.0f * A * C))) disc = 0.0f;
    if (disc < 0.0f) return 0;
    // A double root, or two roots closer than about 3e-3 of the patch: the ray touches the patch
    // (or passes in and out within a stretch the faces' tolerance covers). One point, which
    // rounding cannot put on the wrong side of the other, at the mean root.
    touch = A != 0.0f && disc <= 1e-5f * (B * B + abs(4.0f * A * C));
    float root = B < 0.0f ? -sqrt(disc) : sqrt(disc);
    float q = -0.5f * (B + root);
    vec3 hit;
    int count = 0;
    // The derivative 2 A u + B is root at u = C / q and -root at u = q / A (B at A = 0).
    if ((touch || q != 0.0f) && rayRulingMargin(o, d, p00, p10, p01, p11, touch ? -0.5f * B / A : C / q, hit, m)) {
        h0 = hit;
        m0 = m;
        s0 = touch ? 0.0f : root;
        count = 1;
    }
    if (!touch && A != 0.0f && rayRulingMargin(o, d, p00, p10, p01, p11, q / A, hit, m)) {
        if (count == 0) {
            h0 = hit;
            m0 = m;
            s0 = -root;
            count = 1;
        } else if (abs(hit.x - h0.x) > 1e-7f * (abs(hit.x) + abs(h0.x))) {
            if (hit.x < h0.x) {
                h1 = h0;
                m1 = m0;
                s1 = s0;
                h0 = hit;
                m0 = m;
                s0 = -root;
            } else {
                h1 = hit;
                m1 = m;
                s1 = -root;
            }
            count = 2;
        }
    }
    touch = touch && count == 1;
    return count;
}

PPOM_INLINE int rayBilinearPatch(vec3 o, vec3 d, vec3 p00, vec3 p10, vec3 p01, vec3 p11, PPOM_OUT(vec3) h0,
                                 PPOM_OUT(vec3) h1)
{
    bool touch;
    float m0;
    float m1;
    float s0;
    float s1;
    return rayBilinearPatchTouch(o, d, p00, p10, p01, p11, h0, h1, touch, m0, m1, s0, s1);
}

// ---- the ray's segment inside the prism ---------------------------------------------------------

// Where P(b, w) = x, by Newton on (b1, b2, w) from the prism's centre: the parameters of a point
// inside the prism (a camera in the shell). Returns false when it does not converge or x is not
// inside the prism within `tol` (barycentrics; heights: tol of the height range).
PPOM_INLINE bool ppomPrismParameters(PpomPrism p, vec3 x, float tol, PPOM_OUT(vec3) bary, PPOM_OUT(float) w)
{
    float b1 = 1.0f / 3.0f;
    float b2 = 1.0f / 3.0f;
    w = 0.5f * (p.wlo + p.whi);
    // Offsets from the first corner: coordinates of the prism's size, not of its distance.
    vec3 X = x - p.v[0];
    vec3 e1 = p.v[1] - p.v[0];
    vec3 e2 = p.v[2] - p.v[0];
    for (int it = 0; it < 8; ++it) {
        vec3 c1 = e1 + w * (p.n[1] - p.n[0]);
        vec3 c2 = e2 + w * (p.n[2] - p.n[0]);
        vec3 c3 = (1.0f - b1 - b2) * p.n[0] + b1 * p.n[1] + b2 * p.n[2];
        vec3 F = b1 * c1 + b2 * c2 + w * p.n[0] - X;  // P(b, w) - x
        vec3 c23 = cross(c2, c3);
        float det = dot(c1, c23);
        if (!(abs(det) > 0.0f)) break;
        // Cramer's rule for [c1 c2 c3] s = F.
        b1 -= dot(F, c23) / det;
        b2 -= dot(c1, cross(F, c3)) / det;
        w -= dot(c1, cross(c2, F)) / det;
    }
    bary = vec3(1.0f - b1 - b2, b1, b2);
    vec3 residual = b1 * (e1 + w * (p.n[1] - p.n[0])) + b2 * (e2 + w * (p.n[2] - p.n[0])) + w * p.n[0] - X;
    float size = length(e1) + length(e2) + abs(p.whi - p.wlo) * length(p.n[0]);
    float lo = min(p.wlo, p.whi);
    float hi = max(p.wlo, p.whi);
    float wTol = tol * (hi - lo);
    return dot(residual, residual) <= 1e-8f * size * size && min(bary.x, min(bary.y, bary.z)) >= -tol &&
           w >= lo - wTol && w <= hi + wTol;
}

// A crossing of the ray with one of the prism's faces, classified by the side it crosses to.
struct PpomPick {
    PpomPoint at;
    float facing;  // d . outward normal: < 0 entering, > 0 leaving, 0 touching (neither)
    bool found;
};

// One scan over the prism's faces: the ends of all crossings and of the trusted ones (margin >=
// minMargin: well inside their faces; and not touching), the first and last entering and the
// first leaving crossing, and two queries: the entering (side < 0) or leaving (side > 0)
// crossing with the smallest (pick < 0) or largest (pick > 0) t within [lo, hi] (side 0: none).
// Everything is kept as the faces are tested: no list of crossings, which shader compilers keep
// in memory (3.7x the frame time on llvmpipe).
struct PpomScan {
    PpomPick nearest;
    PpomPick furthest;
    PpomPick near_;  // trusted
    PpomPick far_;
    PpomPick firstIn;
    PpomPick lastIn;
    PpomPick firstOut;
    bool crosses;  // some crossing enters or leaves
    vec4 query0;  // side, pick, lo, hi
    vec4 query1;
    PpomPick answer0;
    PpomPick answer1;
};

PPOM_INLINE PpomPick ppomNoPick()
{
    PpomPick none;
    none.at.t = 0.0f;
    none.at.bary = PPOM_VEC3(0.0f);
    none.at.w = 0.0f;
    none.at.face = -1;
    none.facing = 0.0f;
    none.found = false;
    return none;
}

PPOM_INLINE PpomScan ppomNewScan(vec4 query0, vec4 query1)
{
    PpomScan s;
    s.nearest = ppomNoPick();
    s.furthest = s.nearest;
    s.near_ = s.nearest;
    s.far_ = s.nearest;
    s.firstIn = s.nearest;
    s.lastIn = s.nearest;
    s.firstOut = s.nearest;
    s.crosses = false;
    s.query0 = query0;
    s.query1 = query1;
    s.answer0 = s.nearest;
    s.answer1 = s.nearest;
    return s;
}

// x replaces best if it is the smaller (pick < 0) or larger (pick > 0) t.
PPOM_INLINE void ppomKeep(PpomPick x, float pick, PPOM_INOUT(PpomPick) best)
{
    if (!best.found || (pick < 0.0f ? x.at.t < best.at.t : x.at.t > best.at.t)) best = x;
}

// The sign of the cross-section at height w, N(w) = e1(w) x e2(w), against the directions: +1
// where it winds counter-clockwise about them. It tells which way the faces at that height point:
// a cap's N is outward at the top (w = whi; the bottom's is inward), a slab's Pu x Pv =
// (whi - wlo) e x n is outward where (whi - wlo) and N . n agree (e x N points out of the
// cross-section). Taken at each crossing's own height: a prism whose base has no area (a wall)
// turns over at w = 0. 0 where the cross-section is too thin for its sign to mean anything (below
// 1e-4 of its size along the directions: slivers, a wall near w = 0).
PPOM_INLINE float ppomCrossSectionSign(PpomPrism p, float w)
{
    vec3 c0 = p.v[0] + w * p.n[0];
    vec3 e1 = (p.v[1] + w * p.n[1]) - c0;
    vec3 e2 = (p.v[2] + w * p.n[2]) - c0;
    vec3 nsum = p.n[0] + p.n[1] + p.n[2];
    float side = dot(cross(e1, e2), nsum);
    if (!(abs(side) > 1e-4f * (dot(e1, e1) + dot(e2, e2)) * length(nsum))) return 0.0f;
    return side > 0.0f ? 1.0f : -1.0f;
}

// Which way slab k's Pu x Pv points at (u, v), where the cross-section cannot tell: +1 outward
// (away from the opposite corner at that height), -1 inward.
PPOM_INLINE float ppomSlabOrientationAt(PpomPrism p, int k, float u, float v)
{
    int k1 = k == 2 ? 0 : k + 1;
    int k2 = k == 0 ? 2 : k - 1;
    vec3 a0 = p.v[k] + p.wlo * p.n[k];
    vec3 b0 = p.v[k1] + p.wlo * p.n[k1];
    vec3 a1 = p.v[k] + p.whi * p.n[k];
    vec3 b1 = p.v[k1] + p.whi * p.n[k1];
    vec3 nrm = cross(mix(b0 - a0, b1 - a1, v), mix(a1 - a0, b1 - b0, u));
    vec3 inward = (p.v[k2] + mix(p.wlo, p.whi, v) * p.n[k2]) - mix(mix(a0, b0, u), mix(a1, b1, u), v);
    return dot(nrm, inward) <= 0.0f ? 1.0f : -1.0f;
}

// A crossing into the scan.
PPOM_INLINE void ppomNoteCrossing(float t, float tTol, vec3 bary, float w, int face, float facing, float margin,
                                  float minMargin, bool full, PPOM_INOUT(PpomScan) s)
{
    if (!(t > -tTol)) return;  // behind the origin (within tTol: the face the ray starts on)
    PpomPick x;
    x.at.t = max(t, 0.0f);
    x.at.bary = bary;
    x.at.w = w;
    x.at.face = face;
    x.facing = facing;
    x.found = true;
    s.crosses = s.crosses || facing != 0.0f;
    if (facing != 0.0f && margin >= minMargin) {
        ppomKeep(x, -1.0f, s.near_);
        ppomKeep(x, 1.0f, s.far_);
    }
    if (!full) return;
    ppomKeep(x, -1.0f, s.nearest);
    ppomKeep(x, 1.0f, s.furthest);
    if (facing < 0.0f) {
        ppomKeep(x, -1.0f, s.firstIn);
        ppomKeep(x, 1.0f, s.lastIn);
    }
    if (facing > 0.0f) ppomKeep(x, -1.0f, s.firstOut);
    vec4 q = s.query0;
    if (facing * q.x > 0.0f && x.at.t >= q.z && x.at.t <= q.w) ppomKeep(x, q.y, s.answer0);
    q = s.query1;
    if (facing * q.x > 0.0f && x.at.t >= q.z && x.at.t <= q.w) ppomKeep(x, q.y, s.answer1);
}

// Every crossing of the ray os + t d with the prism's five faces (t0 + t along the caller's ray),
// but face `skip` (-1: none), whose crossing the caller knows.
PPOM_INLINE void ppomScanPrism(PpomPrism p, vec3 os, vec3 d, float t0, float tTol, float minMargin, bool full, int skip,
                               PPOM_INOUT(PpomScan) s)
{
    float up = p.whi >= p.wlo ? 1.0f : -1.0f;
    vec3 hit;
    vec3 hit2;
    for (int cap = 0; cap < 2; ++cap) {
        if (cap == skip) continue;
        float w = cap == 0 ? p.wlo : p.whi;
        vec3 c0 = p.v[0] + w * p.n[0];
        vec3 c1 = p.v[1] + w * p.n[1];
        vec3 c2 = p.v[2] + w * p.n[2];
        float margin;
        float side;
        if (rayTriangleMargin(os, d, c0, c1, c2, hit, margin, side)) {
            float sign_ = ppomCrossSectionSign(p, w);
            float facing = (cap == 1 ? up : -up) * (sign_ != 0.0f ? sign_ : 1.0f) * side;
            ppomNoteCrossing(t0 + hit.x, tTol, vec3(1.0f - hit.y - hit.z, hit.y, hit.z), w, cap, facing, margin, minMargin, full, s);
        }
    }
    for (int k = 0; k < 3; ++k) {
        if (2 + k == skip) continue;
        int k1 = k == 2 ? 0 : k + 1;
        vec3 a0 = p.v[k] + p.wlo * p.n[k];
        vec3 b0 = p.v[k1] + p.wlo * p.n[k1];
        vec3 a1 = p.v[k] + p.whi * p.n[k];
        vec3 b1 = p.v[k1] + p.whi * p.n[k1];
        bool touch;
        float m0;
        float m1;
        float s0;
        float s1;
        int hits = rayBilinearPatchTouch(os, d, a0, b0, a1, b1, hit, hit2, touch, m0, m1, s0, s1);
        if (hits == 0) continue;
        vec3 ba = ppomCornerBary(k);
        vec3 bb = ppomCornerBary(k1);
        for (int h = 0; h < 2; ++h) {
            if (h >= hits) continue;
            vec3 r = h == 0 ? hit : hit2;
            float sign_ = up * ppomCrossSectionSign(p, mix(p.wlo, p.whi, r.z));
            if (sign_ == 0.0f) sign_ = ppomSlabOrientationAt(p, k, r.y, r.z);
            float facing = sign_ * (h == 0 ? s0 : s1);
            ppomNoteCrossing(t0 + r.x, tTol, mix(ba, bb, r.y), mix(p.wlo, p.whi, r.z), 2 + k, facing, h == 0 ? m0 : m1, minMargin,
                             full, s);
        }
    }
}

// True when the origin is inside the prism, given that the nearest crossing leaves it; then
// entry is the origin, at t = 0 (a camera in the shell).
PPOM_INLINE bool ppomOriginInside(PpomPrism p, vec3 o, PPOM_INOUT(PpomPoint) entry)
{
    vec3 bary;
    float w;
    if (!ppomPrismParameters(p, o, 1e-4f, bary, w)) return false;
    entry.t = 0.0f;
    entry.bary = bary;
    entry.w = w;
    entry.face = -1;
    return true;
}

// Entry and exit of the ray o + t d (t > 0) through the true prism: top and bottom triangles and
// the three bilinear slabs. Returns false when the ray misses it. A ray that leaves and re-enters
// a twisted prism is taken from its first entry to its last exit; an origin inside the prism (a
// camera in the shell) is the entry, at t = 0.
//
// Crossings well inside their faces are trusted: the nearest and the furthest of them bound the
// segment, as the true prism's first entry and last exit. Crossings near face edges, which
// rounding and the faces' tolerances may put on either side, only close ends the trusted ones
// leave open: an entry for a nearest trusted crossing that leaves (the last entering crossing
// before it, or the origin when it is inside the prism), an exit for a furthest one that enters
// (the first leaving crossing after it). So a near-edge crossing just before the true entry or
// just behind the true exit (a grazing ray leaving through a twisted slab and passing just
// outside a cap edge or a vertex) cannot stretch the segment into the neighbour's. With no
// trusted crossing, the ends are the first entering crossing (or a leaving one before it) and the
// last entering one (closed as above); where nothing pairs up, the nearest and the furthest.
// Open ends take more scans of the faces (about 1 % of a sphere's fragments, 16 % of a
// 7,000-triangle cylinder's at 512^2).
//
// `known` (face >= 0): the ray enters through that face there (the walk's previous prism left
// through the shared slab at that point, which is the same bilinear surface): the face is not
// tested again, the point counts as a trusted entering crossing, and only the new exit is found.
// Neighbouring segments then meet exactly.
PPOM_INLINE bool ppomPrismSegmentFrom(PpomPrism prism, vec3 o, vec3 d, PpomPoint known, PPOM_OUT(PpomPoint) entry,
                                      PPOM_OUT(PpomPoint) exit)
{
    // Work in coordinates relative to the base triangle's first corner, with the origin moved along
    // the ray to the point nearest it: the face tests then see offsets of the prism's size instead
    // of its distance from the object's origin and from the camera, whose rounding would otherwise
    // push roots at shared edges and vertices past the tolerance (1e-3 of an edge at 1e4 units).
    // The corners' differences are exact where they are within a factor of two of each other.
    PpomPrism p = prism;
    p.v[0] = PPOM_VEC3(0.0f);
    p.v[1] = prism.v[1] - prism.v[0];
    p.v[2] = prism.v[2] - prism.v[0];
    vec3 ol = o - prism.v[0];
    float t0 = -dot(ol, d) / dot(d, d);
    vec3 os = ol + t0 * d;
    float tTol = 1e-5f * (length(p.v[1] - p.v[0]) + length(p.v[2] - p.v[0]) + abs(p.whi - p.wlo) * length(p.n[0])) /
                 length(d);
    const float minMargin = 1e-3f;
    const float inf = 3.0e38f;
    const vec4 none = PPOM_VEC4(0.0f);
    PpomPick near_;
    PpomPick far_;
    {
        // The common case, compiled on its own: the trusted ends, one entering and one leaving.
        PpomScan q = ppomNewScan(none, none);
        if (known.face >= 0) ppomNoteCrossing(known.t, tTol, known.bary, known.w, known.face, -1.0f, 1.0f, minMargin, false, q);
        ppomScanPrism(p, os, d, t0, tTol, minMargin, false, known.face, q);
        entry = q.near_.at;
        exit = q.far_.at;
        if (!q.crosses) return false;  // no crossing, or only touching ones
        if (q.near_.found && q.near_.facing < 0.0f && q.far_.facing > 0.0f) {
            exit.t = max(exit.t, entry.t);
            return true;
        }
        near_ = q.near_;
        far_ = q.far_;
    }
    // Near-edge crossings decide an end (rare). At most two more scans, in one loop so the face
    // tests are compiled once more, not once per scan: all crossings (only when none is trusted),
    // then the crossings that close the open ends.
    bool closeEnds = near_.found;
    bool entered = false;
    bool leaves = false;
    vec4 query0 = none;
    vec4 query1 = none;
    for (int pass = 0; pass < 2; ++pass) {
        if (closeEnds) {
            entered = near_.facing < 0.0f;
            if (entered) {
                entry = near_.at;
            } else if (near_.facing > 0.0f) {
                entered = ppomOriginInside(p, ol, entry);
            }
            leaves = far_.facing > 0.0f;
            if (leaves) exit = far_.at;
            if (entered && leaves) break;
            // One scan answers both: the last entering crossing before near_, the first leaving
            // one after far_.
            query0 = entered ? none : vec4(-1.0f, 1.0f, -inf, near_.at.t + tTol);
            query1 = leaves ? none : vec4(1.0f, -1.0f, (entered ? max(far_.at.t, entry.t) : far_.at.t) - tTol, inf);
        }
        // (A known entry was kept by the first scan as the trusted near end: these scans only close the exit.)
        PpomScan q = ppomNewScan(query0, query1);
        ppomScanPrism(p, os, d, t0, tTol, minMargin, true, known.face, q);
        if (closeEnds) {
            if (!entered) entry = q.answer0.found ? q.answer0.at : q.nearest.at;
            if (!leaves) exit = q.answer1.found && q.answer1.at.t >= entry.t - tTol ? q.answer1.at : q.furthest.at;
            break;
        }
        // Only near-edge crossings: near_ is the first entering crossing (or a leaving one before
        // it), far_ the last entering one (or the first leaving one).
        PpomPick firstOut = q.firstOut;
        near_ = firstOut.found && (!q.firstIn.found || firstOut.at.t < q.firstIn.at.t - tTol) ? firstOut : q.firstIn;
        far_ = q.lastIn.found ? q.lastIn : firstOut;
        if (!near_.found || !far_.found) {  // nothing pairs up (degenerate prisms)
            near_ = q.nearest;
            far_ = q.furthest;
        }
        closeEnds = true;
    }
    exit.t = max(exit.t, entry.t);
    return true;
}

// The segment with every face tested.
PPOM_INLINE bool ppomPrismSegment(PpomPrism prism, vec3 o, vec3 d, PPOM_OUT(PpomPoint) entry, PPOM_OUT(PpomPoint) exit)
{
    PpomPoint none;
    none.t = 0.0f;
    none.bary = PPOM_VEC3(0.0f);
    none.w = 0.0f;
    none.face = -1;
    return ppomPrismSegmentFrom(prism, o, d, none, entry, exit);
}

// ---- marching the height field ------------------------------------------------------------------

struct PpomMarchParams {
    float heightScale;   // object units per unit of stored height
    float heightOffset;  // object units
    vec2 texSize;        // level-0 size in texels
    float minSteps;
    float maxSteps;
    float stepsPerTexel;  // samples per texel of the segment's footprint
    int refineSteps;      // secant refinement steps after the linear search
    int mipLevels;
    float hitTolerance;   // object units: a sample this close above the surface counts as a hit
    int linearMarch;      // C++ only (the CPU tracer): 1 ppomMarch, 0 ppomExactHit; shaders: PPOM_USE_LINEAR_MARCH
};

PPOM_INLINE float ppomHeightAt(vec2 uv, PpomMarchParams m)
{
    return m.heightScale * ppomSampleHeight(uv) + m.heightOffset;
}

// First crossing of the segment (uv0, w0) -> (uv1, w1) with the surface w = H(uv), the segment
// taken linear in texture space and height (the paper's constant texture-space gradient).
// Returns the crossing's parameter s in [0, 1], or -1 for none. `steps` counts height samples.
PPOM_INLINE float ppomMarch(vec2 uv0, float w0, vec2 uv1, float w1, PpomMarchParams m, PPOM_INOUT(int) steps)
{
    vec2 footprint = (uv1 - uv0) * m.texSize;
    float texels = max(abs(footprint.x), abs(footprint.y));
    float n = clamp(ceil(texels * m.stepsPerTexel), m.minSteps, m.maxSteps);
    float prevF = w0 - ppomHeightAt(uv0, m);
    steps += 1;
    if (prevF <= m.hitTolerance) return 0.0f;  // entered at or below the surface
    float s = 0.0f;
    int i = 0;
    int limit = int(n);
    while (s < 1.0f && i < limit) {
        i += 1;
        float next = min(float(i) / n, 1.0f);  // exactly 1 at i = n
        vec2 uv = mix(uv0, uv1, next);
        float f = mix(w0, w1, next) - ppomHeightAt(uv, m);
        steps += 1;
        // The tolerance matters where the surface touches the prism's bottom (bounds are tight:
        // the lowest texel is exactly the bottom): rounding must not let such rays through.
        if (f <= m.hitTolerance) {
            // Secant refinement between the last sample above and the first below [3].
            float sa = s;
            float fa = prevF;
            float sb = next;
            float fb = f;
            for (int r = 0; r < m.refineSteps; ++r) {
                float sm = sa + (sb - sa) * fa / (fa - fb);
                float fm = mix(w0, w1, sm) - ppomHeightAt(mix(uv0, uv1, sm), m);
                steps += 1;
                if (fm > 0.0f) {
                    sa = sm;
                    fa = fm;
                } else {
                    sb = sm;
                    fb = fm;
                }
            }
            return (fa - fb) != 0.0f ? clamp(sa + (sb - sa) * fa / (fa - fb), sa, sb) : sb;
        }
        prevF = f;
        s = next;
    }
    return -1.0f;
}

// ---- the exact first hit ------------------------------------------------------------------------
// Maximum mipmaps (Tevs, Ihrke, Seidel, I3D 2008) over the bilinear height field: the segment's
// texture-space line is walked through the cells of the max-mip chain, skipping a cell it passes
// above and descending where it dips below the cell's bound; in the cells of level 1 (the finest
// level that bounds the filtered surface, as the cooker builds it) the segment is intersected
// exactly with each bilinear patch it crosses (between four texel centres the height is bilinear,
// so along the segment it is a quadratic in s). Nothing the segment crosses is missed; the cost
// follows the cells the segment passes near. `steps` counts texel fetches.

// Parameter along p + dp * s where the segment leaves unit cell `cell` (integer corner).
PPOM_INLINE float ppomCellExit(vec2 p, vec2 dp, vec2 cell)
{
    float t = 1e30f;
    if (dp.x > 0.0f) t = min(t, (cell.x + 1.0f - p.x) / dp.x);
    if (dp.x < 0.0f) t = min(t, (cell.x - p.x) / dp.x);
    if (dp.y > 0.0f) t = min(t, (cell.y + 1.0f - p.y) / dp.y);
    if (dp.y < 0.0f) t = min(t, (cell.y - p.y) / dp.y);
    return t;
}

// The cell that p + dp * s lies in, or enters at s (a point on a cell border belongs to the cell
// the segment goes on into).
PPOM_INLINE vec2 ppomCellAt(vec2 p, vec2 dp, float s)
{
    vec2 q = p + dp * s;
    vec2 nudge = vec2(dp.x > 0.0f ? 1e-4f : (dp.x < 0.0f ? -1e-4f : 0.0f), dp.y > 0.0f ? 1e-4f : (dp.y < 0.0f ? -1e-4f : 0.0f));
    return floor(q + nudge);
}

// Smallest t in [0, tMax] with c + b t + a t^2 <= 0, given c > 0; -1 for none.
PPOM_INLINE float ppomFirstRoot(float a, float b, float c, float tMax)
{
    if (abs(a) < 1e-12f) {
        if (b >= 0.0f) return -1.0f;
        float t = -c / b;
        return t <= tMax ? t : -1.0f;
    }
    float disc = b * b - 4.0f * a * c;
    if (disc < 0.0f) return -1.0f;
    float q = -0.5f * (b + (b >= 0.0f ? sqrt(disc) : -sqrt(disc)));
    float r0 = q / a, r1 = q != 0.0f ? c / q : r0;
    float lo = min(r0, r1), hi = max(r0, r1);
    if (lo >= 0.0f && lo <= tMax) return lo;
    if (hi >= 0.0f && hi <= tMax) return hi;
    return -1.0f;
}

// First crossing, for s in [s, sExit], of the segment with the bilinear patch of level-0 texels h
// (h00, h10, h01, h11) whose (0, 0) corner is `cell` in patch space (q = uv * size - 1/2); -1 for
// none. Along the segment the patch height is a quadratic in s.
PPOM_INLINE float ppomPatchCrossing(vec4 h, vec2 cell, vec2 q, vec2 dq, float w0, float w1, float s, float sExit,
                                    PpomMarchParams m)
{
    vec2 ab = q + dq * s - cell;
    float ex = h.y - h.x, ey = h.z - h.x, exy = h.x - h.y - h.z + h.w;
    float h0 = h.x + ex * ab.x + ey * ab.y + exy * ab.x * ab.y;
    float h1 = ex * dq.x + ey * dq.y + exy * (ab.x * dq.y + ab.y * dq.x);
    float h2 = exy * dq.x * dq.y;
    float c0 = mix(w0, w1, s) - (m.heightScale * h0 + m.heightOffset) - m.hitTolerance;
    if (c0 <= 0.0f) return s;  // at or below the surface where the segment enters the patch
#if defined(PPOM_COST_NO_PATCH_SOLVE)
    // Cost probe (ppom_fragment.h): the crossing of the chord between the patch's two ends, not
    // the quadratic's root (misses a dip in and out within one patch).
    float T = sExit - s, cEnd = c0 + ((w1 - w0) - m.heightScale * h1) * T - m.heightScale * h2 * T * T;
    return cEnd <= 0.0f ? s + T * c0 / (c0 - cEnd) : -1.0f;
#endif
    float t = ppomFirstRoot(-m.heightScale * h2, (w1 - w0) - m.heightScale * h1, c0, sExit - s);
    return t >= 0.0f ? s + t : -1.0f;
}

// The segment's first crossing with the surface, as ppomMarch returns it (s in [0, 1], or -1),
// exact. One loop whose iteration either tests a cell of the chain or intersects one patch:
// nested loops cost a software rasterizer the inner loop's worst lane on every outer step.
// Cells are skipped only with a positive height scale (the chain bounds heights from above);
// otherwise every patch is intersected, still exactly. A one-level map has no bounds: its cells
// are patched directly.
PPOM_INLINE float ppomExactHit(vec2 uv0, float w0, vec2 uv1, float w1, PpomMarchParams m, PPOM_INOUT(int) steps)
{
    int top = m.mipLevels - 1;
    int finest = min(top, 1);  // the finest level that bounds the filtered surface
    bool bounded = m.heightScale > 0.0f;
    vec2 footprint = (uv1 - uv0) * m.texSize;
    // From the finest bounding level up, not down from the level that spans the segment: the
    // segment starts at the prism's top (the triangle's highest texel) or at the height where it
    // left the neighbour, under the bounds of the coarse cells around it, so the descent to its
    // start was a test per level that skipped nothing (11 to 24 % of the cell tests on the
    // speed-versus-error scenes, with the same patches and hits). Skipped cells climb as before.
    int k = finest;
    vec2 q = uv0 * m.texSize - PPOM_VEC2(0.5f), dq = footprint;  // patch space: texel centres at integers
    float s = 0.0f;
    float patchEnd = 0.0f;  // while s < patchEnd, the patches of the current finest cell are intersected
    int cellTests = 0, patchSolves = 0;  // counted in the counters' variants only
    for (int i = 0; i < 4096 && s < 1.0f; ++i) {
        if (s < patchEnd) {
            vec2 cell = ppomCellAt(q, dq, s);
            float sExit = min(ppomCellExit(q, dq, cell), patchEnd);
            vec4 h = ppomPatchTexels(ivec2(cell));
            steps += 4;
            patchSolves += 1;
            float hit = ppomPatchCrossing(h, cell, q, dq, w0, w1, s, sExit, m);
            if (hit >= 0.0f) {
#if defined(PPOM_USE_COUNTERS)
                ppomCountWork(cellTests, patchSolves);
#endif
                return hit;
            }
            s = sExit;
            if (s >= patchEnd && bounded) k = min(k + 1, top);  // climb again after the cell
        } else {
            ivec2 levelSize = ppomLevelSize(k);
            vec2 p = uv0 * vec2(levelSize), dp = (uv1 - uv0) * vec2(levelSize);
            vec2 cell = ppomCellAt(p, dp, s);
            float sExit = min(ppomCellExit(p, dp, cell), 1.0f);
            bool above = false;
            if (k > 0 && bounded) {
                float bound = m.heightScale * ppomBoundTexel(ivec2(cell), k) + m.heightOffset;
                steps += 1;
                cellTests += 1;
                above = min(mix(w0, w1, s), mix(w0, w1, sExit)) - m.hitTolerance > bound;
            }
            if (above) {
                s = sExit;  // above the whole cell: skip it, and try the coarser level next
                k = min(k + 1, top);
            } else if (k > finest) {
                k -= 1;
            } else {
                patchEnd = sExit;
            }
        }
    }
#if defined(PPOM_USE_COUNTERS)
    ppomCountWork(cellTests, patchSolves);
#endif
    return -1.0f;
}

// The first hit by the method of the shader variant: the exact hit, or the linear march under
// PPOM_USE_LINEAR_MARCH. A compile-time choice: a branch on a uniform costs a software rasterizer
// both methods' code on every fragment (llvmpipe: 1.8x to 2.3x the frame, docs/renderer-notes.md).
// The C++ build (the CPU tracer) reads the frame block's flag instead, to run either.
PPOM_INLINE float ppomFirstHit(vec2 uv0, float w0, vec2 uv1, float w1, PpomMarchParams m, PPOM_INOUT(int) steps)
{
#if defined(__cplusplus)
    if (m.linearMarch != 0) return ppomMarch(uv0, w0, uv1, w1, m, steps);
    return ppomExactHit(uv0, w0, uv1, w1, m, steps);
#elif defined(PPOM_COST_NO_CELL_WALK)
    // Cost probe (ppom_fragment.h): neither cells nor patches, the segment's two ends only.
    float f0 = w0 - ppomHeightAt(uv0, m) - m.hitTolerance, f1 = w1 - ppomHeightAt(uv1, m) - m.hitTolerance;
    steps += 2;
    return f0 <= 0.0f ? 0.0f : (f1 <= 0.0f ? f0 / (f0 - f1) : -1.0f);
#elif defined(PPOM_USE_LINEAR_MARCH)
    return ppomMarch(uv0, w0, uv1, w1, m, steps);
#else
    return ppomExactHit(uv0, w0, uv1, w1, m, steps);
#endif
}

// ---- shading ------------------------------------------------------------------------------------

// Surface gradients of u and v on the base triangle (gu . dP = du): they turn texture-space
// distances into object units per triangle, and give the tangent frame for normals.
PPOM_INLINE void ppomUvGradients(PpomPrism p, PPOM_OUT(vec3) gu, PPOM_OUT(vec3) gv)
{
    vec3 e1 = p.v[1] - p.v[0];
    vec3 e2 = p.v[2] - p.v[0];
    vec2 d1 = p.t[1] - p.t[0];
    vec2 d2 = p.t[2] - p.t[0];
    // gu = a e1 + b e2 with gu.e1 = du1, gu.e2 = du2, solved with the dual basis of (e1, e2) in the
    // triangle's plane, (e2 x n, n x e1) / |n|^2 with n = e1 x e2: the same solution as the 2x2 Gram
    // system, without its cancellations on slivers (g11 g22 - g12^2 and the numerators).
    vec3 nrm = cross(e1, e2);
    float det = dot(nrm, nrm);
    gu = PPOM_VEC3(0.0f);
    gv = PPOM_VEC3(0.0f);
    if (!(det > 0.0f)) return;
    float inv = 1.0f / det;
    vec3 b1 = cross(e2, nrm) * inv;
    vec3 b2 = cross(nrm, e1) * inv;
    gu = d1.x * b1 + d2.x * b2;
    gv = d1.y * b1 + d2.y * b2;
}

// Normal of the displaced surface at uv: the base frame bent by the height gradient (central
// differences one texel apart). n is the interpolated extrusion direction.
PPOM_INLINE vec3 ppomDisplacedNormal(vec3 n, vec3 gu, vec3 gv, vec2 uv, PpomMarchParams m)
{
    vec2 du = vec2(1.0f / m.texSize.x, 0.0f);
    vec2 dv = vec2(0.0f, 1.0f / m.texSize.y);
    float hu = (ppomHeightAt(uv + du, m) - ppomHeightAt(uv - du, m)) / (2.0f * du.x);
    float hv = (ppomHeightAt(uv + dv, m) - ppomHeightAt(uv - dv, m)) / (2.0f * dv.y);
    // Surface gradient of the height, removed from the normal (bump mapping's first-order form).
    vec3 bent = n - (hu * gu + hv * gv);
    float len = length(bent);
    return len > 0.0f ? bent / len : n;
}

// Largest horizon slope (rise over run, object units) seen from (uv, h0) along the tangent
// direction dir (object space, unit, in the base plane): sample k at 2^k texels from the max-mip
// chain, so distant small features drop out ([1] section 2). Deviation from the paper, measured
// in the sample renders: the sample at 2^k texels reads level k - 1, not k, because a level-k
// texel around a point 2^k texels away can contain the shading point itself, which then shadows
// itself; and it reads the level filtered, not texel by texel, so shadow edges do not come out
// as blocks of 2^k texels.
PPOM_INLINE float ppomHorizonSlope(vec2 uv, float h0, vec3 dir, vec3 gu, vec3 gv, int samples, PpomMarchParams m)
{
    vec2 uvPerUnit = vec2(dot(dir, gu), dot(dir, gv));
    float texelsPerUnit = length(uvPerUnit * m.texSize);
    if (!(texelsPerUnit > 0.0f)) return -1.0e30f;
    float unitsPerTexel = 1.0f / texelsPerUnit;
    float slope = -1.0e30f;
    for (int k = 0; k < samples; ++k) {
        float texels = exp2(float(k));
        vec2 at = uv + uvPerUnit * (texels * unitsPerTexel);
        int level = min(max(k - 1, 0), m.mipLevels - 1);
        float rise = m.heightScale * ppomFilteredMaxHeight(at, level) + m.heightOffset - h0;
        slope = max(slope, rise / (texels * unitsPerTexel));
    }
    return slope;
}

// Soft horizon shadow toward light direction l (object space, unit): 1 lit, 0 shadowed, with a
// penumbra of `softness` radians around the horizon angle.
PPOM_INLINE float ppomHorizonShadow(vec2 uv, float h0, vec3 n, vec3 l, vec3 gu, vec3 gv, int samples, float softness,
                                    PpomMarchParams m)
{
    float ln = dot(l, n);
    vec3 tangent = l - ln * n;
    float lt = length(tangent);
    if (lt < 1e-6f) return ln > 0.0f ? 1.0f : 0.0f;
    float horizon = atan(ppomHorizonSlope(uv, h0, tangent / lt, gu, gv, samples, m));
    float elevation = atan(ln / lt);
    return clamp((elevation - horizon) / max(softness, 1e-4f) + 0.5f, 0.0f, 1.0f);
}

// Ambient occlusion from horizons in `directions` directions splitting the hemisphere into equal
// sectors, rotated by `rotation` (radians, per pixel) to hide the pattern ([1] section 2).
PPOM_INLINE float ppomHorizonOcclusion(vec2 uv, float h0, vec3 n, vec3 gu, vec3 gv, int directions, float rotation,
                                       int samples, PpomMarchParams m)
{
    vec3 t = gu - dot(gu, n) * n;
    float tl = length(t);
    if (!(tl > 0.0f)) return 1.0f;
    t = t / tl;
    vec3 b = cross(n, t);
    float open = 0.0f;
    for (int i = 0; i < directions; ++i) {
        float angle = rotation + 6.2831853f * float(i) / float(directions);
        vec3 dir = cos(angle) * t + sin(angle) * b;
        float slope = max(ppomHorizonSlope(uv, h0, dir, gu, gv, samples, m), 0.0f);
        open += 1.0f - slope * inversesqrt(1.0f + slope * slope);  // 1 - sin(horizon angle)
    }
    return open / float(max(directions, 1));
}

PPOM_CORE_END

#endif
