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
//   float ppomSampleHeight(vec2 uv);          bilinear sample of level 0, 0..1
//   float ppomFetchMaxHeight(vec2 uv, int k); max-mip level k texel containing uv, 0..1
//   float ppomFilteredMaxHeight(vec2 uv, int k); level k sampled bilinearly (horizons), 0..1
#ifndef PPOM_CORE_H
#define PPOM_CORE_H

#include "ppom_lang.h"

PPOM_CORE_BEGIN

// Provided by the entry point (declared here so the core compiles before their definitions).
float ppomSampleHeight(vec2 uv);
float ppomFetchMaxHeight(vec2 uv, int level);
float ppomFilteredMaxHeight(vec2 uv, int level);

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
// margin: the smallest barycentric before clamping (negative: accepted by the tolerance).
PPOM_INLINE bool rayTriangleMargin(vec3 o, vec3 d, vec3 p0, vec3 p1, vec3 p2, PPOM_OUT(vec3) hit, PPOM_OUT(float) margin)
{
    hit = PPOM_VEC3(0.0f);
    margin = -1.0f;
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
    b1 = clamp(b1, 0.0f, 1.0f);
    b2 = clamp(b2, 0.0f, 1.0f - b1);
    hit = vec3(dot(e2, qv) * inv, b1, b2);
    return true;
}

PPOM_INLINE bool rayTriangle(vec3 o, vec3 d, vec3 p0, vec3 p1, vec3 p2, PPOM_OUT(vec3) hit)
{
    float margin;
    return rayTriangleMargin(o, d, p0, p1, p2, hit, margin);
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
// the hits' margins (rayRulingMargin).
PPOM_INLINE int rayBilinearPatchTouch(vec3 o, vec3 d, vec3 p00, vec3 p10, vec3 p01, vec3 p11, PPOM_OUT(vec3) h0,
                                      PPOM_OUT(vec3) h1, PPOM_OUT(bool) touch, PPOM_OUT(float) m0, PPOM_OUT(float) m1)
{
    touch = false;
    m0 = -1.0f;
    m1 = -1.0f;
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
    vec3 hit;
    if (A != 0.0f && disc <= 1e-5f * (B * B + abs(4.0f * A * C))) {
        if (!rayRulingMargin(o, d, p00, p10, p01, p11, -0.5f * B / A, hit, m)) return 0;
        touch = true;
        h0 = hit;
        m0 = m;
        return 1;
    }
    float q = -0.5f * (B + (B < 0.0f ? -sqrt(disc) : sqrt(disc)));
    int count = 0;
    if (q != 0.0f && rayRulingMargin(o, d, p00, p10, p01, p11, C / q, hit, m)) {
        h0 = hit;
        m0 = m;
        count = 1;
    }
    if (A != 0.0f && rayRulingMargin(o, d, p00, p10, p01, p11, q / A, hit, m)) {
        if (count == 0) {
            h0 = hit;
            m0 = m;
            count = 1;
        } else if (abs(hit.x - h0.x) > 1e-7f * (abs(hit.x) + abs(h0.x))) {
            if (hit.x < h0.x) {
                h1 = h0;
                m1 = m0;
                h0 = hit;
                m0 = m;
            } else {
                h1 = hit;
                m1 = m;
            }
            count = 2;
        }
    }
    return count;
}

PPOM_INLINE int rayBilinearPatch(vec3 o, vec3 d, vec3 p00, vec3 p10, vec3 p01, vec3 p11, PPOM_OUT(vec3) h0,
                                 PPOM_OUT(vec3) h1)
{
    bool touch;
    float m0;
    float m1;
    return rayBilinearPatchTouch(o, d, p00, p10, p01, p11, h0, h1, touch, m0, m1);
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

// The crossings of a ray with the prism's faces, and the side each crosses to.
struct PpomCrossings {
    PpomPoint at[8];
    float facing[8];  // d . outward normal: < 0 entering, > 0 leaving, 0 tangent (neither)
    float margin[8];  // how far inside its face (rayTriangleMargin, rayRulingMargin)
    int count;
};

// Keep a crossing that lies ahead of the origin; one within tTol behind it is the face the ray
// starts on (rounding puts it on either side), taken at t = 0.
PPOM_INLINE void ppomAddCrossing(float t, float tTol, vec3 bary, float w, int face, float facing, float margin,
                                 PPOM_INOUT(PpomCrossings) c)
{
    if (!(t > -tTol) || c.count >= 8) return;
    c.at[c.count].t = max(t, 0.0f);
    c.at[c.count].bary = bary;
    c.at[c.count].w = w;
    c.at[c.count].face = face;
    c.facing[c.count] = facing;
    c.margin[c.count] = margin;
    c.count += 1;
}

// Index of the entering (side < 0) or leaving (side > 0) crossing with the smallest (pick < 0) or
// largest (pick > 0) t within [lo, hi]; -1 if none.
PPOM_INLINE int ppomPickCrossing(PpomCrossings c, float side, float pick, float lo, float hi)
{
    int best = -1;
    for (int i = 0; i < c.count; ++i) {
        float t = c.at[i].t;
        if (!(c.facing[i] * side > 0.0f) || t < lo || t > hi) continue;
        if (best < 0 || (pick < 0.0f ? t < c.at[best].t : t > c.at[best].t)) best = i;
    }
    return best;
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

// The segment from the crossings. Those well inside their faces (margin >= minMargin, and not
// touching) are trusted: the nearest and the furthest of them bound the segment, as the true
// prism's first entry and last exit. Crossings near face edges, which rounding and the faces'
// tolerances may put on either side, only close ends the trusted ones leave open: an entry for a
// nearest trusted crossing that leaves (the last entering crossing before it, or the origin when
// it is inside the prism), an exit for a furthest one that enters (the first leaving crossing
// after it). So a near-edge crossing just before the true entry or just behind the true exit (a
// grazing ray leaving through a twisted slab and passing just outside a cap edge or a vertex)
// cannot stretch the segment into the neighbour's. With no trusted crossing, the segment runs
// from the last entering crossing before the first leaving one to the first leaving one after
// the last entering one; where nothing pairs up (degenerate prisms), nearest to furthest.
PPOM_INLINE bool ppomSegmentOfCrossings(PpomPrism p, vec3 o, float tTol, PpomCrossings c, float minMargin,
                                        PPOM_OUT(PpomPoint) entry, PPOM_OUT(PpomPoint) exit)
{
    entry.t = 0.0f;
    entry.bary = PPOM_VEC3(0.0f);
    entry.w = 0.0f;
    entry.face = -1;
    exit = entry;
    if (c.count == 0) return false;
    const float inf = 3.0e38f;
    int nearest = 0;
    int furthest = 0;
    int near_ = -1;  // nearest and furthest trusted crossings
    int far_ = -1;
    for (int i = 0; i < c.count; ++i) {
        float t = c.at[i].t;
        if (t < c.at[nearest].t) nearest = i;
        if (t > c.at[furthest].t) furthest = i;
        if (c.facing[i] == 0.0f || c.margin[i] < minMargin) continue;
        if (near_ < 0 || t < c.at[near_].t) near_ = i;
        if (far_ < 0 || t > c.at[far_].t) far_ = i;
    }
    int in_ = ppomPickCrossing(c, -1.0f, -1.0f, -inf, inf);
    int out_ = ppomPickCrossing(c, 1.0f, -1.0f, -inf, inf);
    if (in_ < 0 && out_ < 0) return false;  // only touching rays
    if (near_ < 0) {
        int firstIn = ppomPickCrossing(c, -1.0f, -1.0f, -inf, inf);
        int firstOut = ppomPickCrossing(c, 1.0f, -1.0f, firstIn >= 0 ? c.at[firstIn].t - tTol : -inf, inf);
        if (firstOut >= 0 && firstIn >= 0)
            in_ = ppomPickCrossing(c, -1.0f, 1.0f, -inf, max(c.at[firstOut].t + tTol, c.at[firstIn].t));
        near_ = firstOut >= 0 && (firstIn < 0 || c.at[firstOut].t < c.at[firstIn].t - tTol) ? firstOut : in_;
        int lastIn = ppomPickCrossing(c, -1.0f, 1.0f, -inf, inf);
        far_ = lastIn >= 0 ? lastIn : firstOut;
        if (near_ < 0 || far_ < 0) {
            near_ = nearest;
            far_ = furthest;
        }
    }
    // The entry.
    if (c.facing[near_] < 0.0f) {
        entry = c.at[near_];
    } else if (c.facing[near_] > 0.0f && ppomOriginInside(p, o, entry)) {
    } else {
        in_ = ppomPickCrossing(c, -1.0f, 1.0f, -inf, c.at[near_].t + tTol);
        entry = c.at[in_ >= 0 ? in_ : nearest];
    }
    // The exit.
    if (c.facing[far_] > 0.0f && far_ != near_) {
        out_ = far_;
    } else {
        out_ = ppomPickCrossing(c, 1.0f, -1.0f, max(c.at[far_].t - tTol, entry.t - tTol), inf);
        if (out_ < 0) out_ = furthest;
    }
    exit = c.at[out_];
    exit.t = max(exit.t, entry.t);
    return true;
}

// Entry and exit of the ray o + t d (t > 0) through the true prism: top and bottom triangles and
// the three bilinear slabs. Returns false when the ray misses it. A ray that leaves and re-enters
// a twisted prism is taken from its first entry to its last exit; an origin inside the prism (a
// camera in the shell) is the entry, at t = 0.
//
// Each crossing is classified as entering or leaving by its face's outward normal, and the exit
// is the first leaving crossing after the last entering one. The faces' tolerances (which keep
// rays through shared edges from slipping between neighbours) accept crossings just outside a
// face; without the classification such a crossing behind the true exit (a grazing ray that
// leaves through a twisted slab and passes just outside a cap edge) stretched the segment into
// the neighbour's, which then claimed the same stretch.
PPOM_INLINE bool ppomPrismSegment(PpomPrism prism, vec3 o, vec3 d, PPOM_OUT(PpomPoint) entry, PPOM_OUT(PpomPoint) exit)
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
    // Outward is away from the opposite side: along +n at the top (w = whi), -n at the bottom, for
    // either winding and either order of wlo and whi; a slab's away from the opposite corner.
    vec3 nsum = p.n[0] + p.n[1] + p.n[2];
    float up = p.whi >= p.wlo ? 1.0f : -1.0f;
    PpomCrossings c;
    c.count = 0;
    vec3 hit;
    vec3 hit2;
    for (int cap = 0; cap < 2; ++cap) {
        float w = cap == 0 ? p.wlo : p.whi;
        vec3 c0 = p.v[0] + w * p.n[0];
        vec3 c1 = p.v[1] + w * p.n[1];
        vec3 c2 = p.v[2] + w * p.n[2];
        float margin;
        if (rayTriangleMargin(os, d, c0, c1, c2, hit, margin)) {
            vec3 nc = cross(c1 - c0, c2 - c0);
            float out_ = (cap == 0 ? -up : up) * (dot(nc, nsum) >= 0.0f ? 1.0f : -1.0f);
            ppomAddCrossing(t0 + hit.x, tTol, vec3(1.0f - hit.y - hit.z, hit.y, hit.z), w, cap, out_ * dot(d, nc), margin, c);
        }
    }
    for (int k = 0; k < 3; ++k) {
        int k1 = k == 2 ? 0 : k + 1;
        int k2 = k == 0 ? 2 : k - 1;
        vec3 a0 = p.v[k] + p.wlo * p.n[k];
        vec3 b0 = p.v[k1] + p.wlo * p.n[k1];
        vec3 a1 = p.v[k] + p.whi * p.n[k];
        vec3 b1 = p.v[k1] + p.whi * p.n[k1];
        bool touch;
        float m0;
        float m1;
        int hits = rayBilinearPatchTouch(os, d, a0, b0, a1, b1, hit, hit2, touch, m0, m1);
        vec3 ba = ppomCornerBary(k);
        vec3 bb = ppomCornerBary(k1);
        for (int h = 0; h < hits; ++h) {
            vec3 r = h == 0 ? hit : hit2;
            float w = mix(p.wlo, p.whi, r.z);
            vec3 nrm = cross(mix(b0 - a0, b1 - a1, r.z), mix(a1 - a0, b1 - b0, r.y));
            vec3 inward = (p.v[k2] + w * p.n[k2]) - mix(mix(a0, b0, r.y), mix(a1, b1, r.y), r.z);
            float out_ = touch ? 0.0f : (dot(nrm, inward) <= 0.0f ? 1.0f : -1.0f);
            ppomAddCrossing(t0 + r.x, tTol, mix(ba, bb, r.y), w, 2 + k, out_ * dot(d, nrm), h == 0 ? m0 : m1, c);
        }
    }
    // Crossings near their faces' edges (rounding may put them on either side) pair up only
    // where the crossings well inside their faces leave an end open.
    return ppomSegmentOfCrossings(p, ol, tTol, c, 1e-3f, entry, exit);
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
    int maxMipSkip;       // 1: skip empty space with the max-mip chain
    int mipLevels;
    float hitTolerance;   // object units: a sample this close above the surface counts as a hit
};

PPOM_INLINE float ppomHeightAt(vec2 uv, PpomMarchParams m)
{
    return m.heightScale * ppomSampleHeight(uv) + m.heightOffset;
}

// Upper bound of the height over the level-k texel containing uv, in object units (heightScale
// >= 0; with a negative scale the max-mip chain bounds the depth, and skipping is off).
PPOM_INLINE float ppomMaxHeightAt(vec2 uv, int level, PpomMarchParams m)
{
    return m.heightScale * ppomFetchMaxHeight(uv, level) + m.heightOffset;
}

// First crossing of the segment (uv0, w0) -> (uv1, w1) with the surface w = H(uv), the segment
// taken linear in texture space and height (the paper's constant texture-space gradient).
// Returns the crossing's parameter s in [0, 1], or -1 for none. `steps` counts height samples.
PPOM_INLINE float ppomMarch(vec2 uv0, float w0, vec2 uv1, float w1, PpomMarchParams m, PPOM_INOUT(int) steps)
{
    vec2 footprint = (uv1 - uv0) * m.texSize;
    float texels = max(abs(footprint.x), abs(footprint.y));
    float n = clamp(ceil(texels * m.stepsPerTexel), m.minSteps, m.maxSteps);
    float ds = 1.0f / n;
    float prevF = w0 - ppomHeightAt(uv0, m);
    steps += 1;
    if (prevF <= m.hitTolerance) return 0.0f;  // entered at or below the surface
    float s = 0.0f;
    int i = 0;
    int limit = int(n) + 64;  // skipping may take extra iterations near the surface
    while (s < 1.0f && i < limit) {
        i += 1;
        float next = min(s + ds, 1.0f);
        if (m.maxMipSkip != 0 && m.heightScale > 0.0f) {
            // Jump a whole level-k cell when the ray stays above that cell's maximum over the
            // span (quadtree displacement mapping). The span is at most one cell long, so it
            // touches at most the start cell, the end cell and the two cells at their corners;
            // all four are tested. Levels above the segment's own footprint are not tried.
            int top = min(m.mipLevels - 1, int(ceil(log2(max(texels, 1.0f)))));
            for (int k = top; k >= 1; --k) {
                float cell = exp2(float(k)) / max(m.texSize.x, m.texSize.y);
                float span = min(1.0f - s, cell / max(length(uv1 - uv0), 1e-20f));
                if (span <= ds) break;  // no better than a plain step
                vec2 a = mix(uv0, uv1, s);
                vec2 b = mix(uv0, uv1, s + span);
                float bound = max(max(ppomMaxHeightAt(a, k, m), ppomMaxHeightAt(b, k, m)),
                                  max(ppomMaxHeightAt(vec2(a.x, b.y), k, m), ppomMaxHeightAt(vec2(b.x, a.y), k, m)));
                steps += 4;
                if (min(mix(w0, w1, s), mix(w0, w1, s + span)) > bound) {
                    next = s + span;
                    break;
                }
            }
        }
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
