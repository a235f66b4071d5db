// cases.cpp - the hard cases of DESIGN section 4 as seeded distributions, each compared query by
// query with the double reference.
//
// How a query is judged. The core works in float and deliberately accepts parameters up to
// `slop` = 1e-5 outside a face (so that a ray through a shared edge hits at least one face). A
// query is judged only when its answer does not depend on rounding: the reference puts the
// crossing inside the face by more than r - slop, or outside by more than slop + r, where
// r = kRound * 2^-24 * S / L / sin(angle) is a generous bound on the core's rounding in parameter
// units (S: the largest coordinate or camera distance, L: the feature size). Queries in between
// are ambiguous: counted, not judged. Errors are measured on every query where both hit.
// A false hit is a judged query where the core claims a point that the reference says is not on
// the ray: outside the face by more than slop + r, or (prisms) a claimed entry or exit whose
// prism point is further than mDist from the ray point at the claimed t.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>

#include <ppom/format.h>

#include "cook.h"
#include "numerics.h"
#include "sample_scenes.h"

namespace ppom_numerics {
namespace {

constexpr double kEps = 1.0 / 16777216.0;  // 2^-24, one rounding of a float
constexpr double kPi = 3.14159265358979323846;

using Rng = std::mt19937_64;

double uni(Rng& g, double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
double logUni(Rng& g, double a, double b) { return std::exp(uni(g, std::log(a), std::log(b))); }

dvec3 randUnit(Rng& g)
{
    for (;;) {
        dvec3 v(uni(g, -1, 1), uni(g, -1, 1), uni(g, -1, 1));
        double l = glm::length(v);
        if (l > 0.1 && l <= 1.0) return v / l;
    }
}

void basis(dvec3 n, dvec3& e1, dvec3& e2)
{
    dvec3 h = std::abs(n.x) < 0.6 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    e1 = glm::normalize(glm::cross(h, n));
    e2 = glm::cross(n, e1);  // (e1, e2, n) right-handed
}

glm::vec3 f3(dvec3 v) { return glm::vec3(float(v.x), float(v.y), float(v.z)); }
// Normalised in float, as the cooker does.
glm::vec3 fnorm(glm::vec3 v) { return v / glm::length(v); }

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Distance of a claimed surface point from the ray's line: how far the ray misses it. (Not the
// distance to the ray point at the claimed t, which is ill-conditioned along grazing rays.)
double offRay(dvec3 P, dvec3 o, dvec3 d) { return glm::length(glm::cross(P - o, d)) / glm::length(d); }

// PPOM_NUMERICS_DEBUG=N: print the first N failing queries of each case to stderr.
int debugBudget = 0;
int debugLimit()
{
    static int limit = [] {
        const char* e = std::getenv("PPOM_NUMERICS_DEBUG");
        return e ? std::atoi(e) : 0;
    }();
    return limit;
}
bool debugOn() { return debugBudget > 0 && debugBudget-- > 0; }
void debugVec(const char* name, glm::vec3 v) { std::fprintf(stderr, " %s=(%.9g, %.9g, %.9g)", name, v.x, v.y, v.z); }

struct Judge {
    double L = 1.0;        // feature size
    double S = 1.0;        // largest coordinate or camera distance
    double slop = 1e-5;    // the core's parameter tolerance
    double kRound = 16.0;  // rounding bound, in roundings of S
    double r(double sinAngle = 1.0) const { return kRound * kEps * S / L / std::max(sinAngle, 1e-3); }
    // A claimed point this close to the ray is a touch within tolerance, not a false hit.
    double mDist() const { return (1e-4 + r()) * L; }
    double floor() const { return kEps * S / L; }
};

// "Wrong": a t error beyond 1e-2 L and beyond what rounding explains at that incidence (64
// roundings of the largest coordinate over the sine of the crossing angle).
double wrongLimit(const Judge& j, double sinAngle) { return std::max(1e-2, 64.0 * j.floor() / std::max(sinAngle, 1e-3)); }

CaseResult begin(const Judge& j)
{
    debugBudget = debugLimit();
    CaseResult r;
    r.floor = j.floor();
    return r;
}

// ---- ray / triangle ------------------------------------------------------------------------

struct TriQuery {
    glm::vec3 p[3];
    glm::vec3 o, d;
};

void judgeTriangle(const CoreApi& api, const TriQuery& q, const Judge& j, CaseResult& res)
{
    ++res.rays;
    glm::vec3 h;
    bool hit = api.rayTriangle(q.o, q.d, q.p[0], q.p[1], q.p[2], &h);
    if (hit && !finite3(h)) {
        ++res.nonFinite;
        return;
    }
    RefTriangle ref = refRayTriangle(dv(q.o), dv(q.d), dv(q.p[0]), dv(q.p[1]), dv(q.p[2]));
    if (ref.degenerate) {
        // Zero area or a ray in the plane: no isolated crossing. A hit must still lie on the ray.
        ++res.judged;
        if (hit) {
            dvec3 b(1.0 - h.y - h.z, h.y, h.z);
            dvec3 P = b.x * dv(q.p[0]) + b.y * dv(q.p[1]) + b.z * dv(q.p[2]);
            if (offRay(P, dv(q.o), dv(q.d)) > j.mDist()) ++res.falseHits;
        }
        return;
    }
    // Barycentrics are conditioned by the triangle's smallest altitude, not its size.
    dvec3 P0 = dv(q.p[0]), P1 = dv(q.p[1]), P2 = dv(q.p[2]);
    double maxEdge = std::max({glm::length(P1 - P0), glm::length(P2 - P1), glm::length(P0 - P2)});
    double cond = j.L / (glm::length(glm::cross(P1 - P0, P2 - P0)) / maxEdge);
    double r = j.r(ref.sinAngle) * cond;
    double minb = std::min({ref.bary.x, ref.bary.y, ref.bary.z});
    bool in = minb >= -j.slop + r, out = minb < -j.slop - r;
    if (hit && minb >= -j.slop - r) {
        double te = std::abs(double(h.x) - ref.t) / j.L;
        res.tErr.add(te);
        res.paramErr.add(std::max(std::abs(double(h.y) - ref.bary.y), std::abs(double(h.z) - ref.bary.z)));
        if (in && te > wrongLimit(j, ref.sinAngle) * cond) ++res.wrong;
    }
    if (!in && !out) return;
    ++res.judged;
    if (in && !hit) ++res.misses;
    if (out && hit) ++res.falseHits;
}

// ---- ray / bilinear patch --------------------------------------------------------------------

struct PatchQuery {
    glm::vec3 p00, p10, p01, p11;
    glm::vec3 o, d;
};

dvec3 patchPoint(const PatchQuery& q, double u, double v)
{
    return (1 - v) * ((1 - u) * dv(q.p00) + u * dv(q.p10)) + v * ((1 - u) * dv(q.p01) + u * dv(q.p11));
}

// PPOM_NUMERICS_DEBUG: the patch, the ray, the core's n hits h and the reference's roots.
void debugPatch(const PatchQuery& q, int n, const glm::vec3 h[2], const RefPatch& ref)
{
    debugVec("p00", q.p00);
    debugVec("p10", q.p10);
    debugVec("p01", q.p01);
    debugVec("p11", q.p11);
    debugVec("o", q.o);
    debugVec("d", q.d);
    std::fprintf(stderr, "\n core %d:", n);
    for (int i = 0; i < n; ++i) std::fprintf(stderr, " (t=%.9g u=%.9g v=%.9g)", h[i].x, h[i].y, h[i].z);
    std::fprintf(stderr, "\n ref:");
    for (const RefPatchRoot& root : ref.roots) std::fprintf(stderr, " (t=%.9g u=%.9g v=%.9g sin=%.3g)", root.t, root.u, root.v, root.sinAngle);
    std::fprintf(stderr, "\n");
}

// The core hit nearest in (u, v) to `root` among the n in h not yet claimed (-1: none), and its
// distance (|du| + |dv|).
int nearestUnclaimedHit(int n, const glm::vec3 h[2], const bool claimed[2], const RefPatchRoot& root, double& distance)
{
    int best = -1;
    distance = 1e300;
    for (int i = 0; i < n; ++i) {
        if (claimed[i]) continue;
        double dd = std::abs(double(h[i].y) - root.u) + std::abs(double(h[i].z) - root.v);
        if (dd < distance) {
            distance = dd;
            best = i;
        }
    }
    return best;
}

void judgePatch(const CoreApi& api, const PatchQuery& q, const Judge& j, CaseResult& res)
{
    ++res.rays;
    glm::vec3 h[2];
    int n = api.rayBilinearPatch(q.o, q.d, q.p00, q.p10, q.p01, q.p11, &h[0], &h[1]);
    for (int i = 0; i < n; ++i)
        if (!finite3(h[i])) {
            ++res.nonFinite;
            return;
        }
    RefPatch ref = refRayPatch(dv(q.o), dv(q.d), dv(q.p00), dv(q.p10), dv(q.p01), dv(q.p11), 0.05);
    // Match each core hit to the nearest reference root (parameters, then t).
    bool claimed[2] = {false, false};
    bool ambiguous = ref.degenerate;
    bool missed = false, wrong = false;
    for (size_t a = 0; a < ref.roots.size(); ++a) {
        const RefPatchRoot& root = ref.roots[a];
        // v is measured along the ruling at u: a short ruling (next to a zero direction) makes it
        // ill-conditioned by the ratio of the longest ruling to this one.
        double rulingHere = glm::length((1 - root.u) * (dv(q.p01) - dv(q.p00)) + root.u * (dv(q.p11) - dv(q.p10)));
        double rulingMax = std::max(glm::length(dv(q.p01) - dv(q.p00)), glm::length(dv(q.p11) - dv(q.p10)));
        double r = j.r(root.sinAngle), rv = r * std::min(1e6, rulingMax / std::max(rulingHere, 1e-300));
        auto inside = [&](double x, double m) { return x >= -j.slop + m && x <= 1.0 + j.slop - m; };
        auto outside = [&](double x, double m) { return x < -j.slop - m || x > 1.0 + j.slop + m; };
        bool in = inside(root.u, r) && inside(root.v, rv);
        bool out = outside(root.u, r) || outside(root.v, rv);
        // A double root (tangent ray) or two roots closer than the rounding are not isolated; nor
        // is a root on a collapsed ruling (zero direction): that ruling is a single point.
        bool tangent = root.sinAngle < 1e-3;
        if (rulingHere < 1e-3 * rulingMax) tangent = true;
        for (size_t b = 0; b < ref.roots.size(); ++b)
            if (b != a && std::abs(ref.roots[b].u - root.u) + std::abs(ref.roots[b].v - root.v) < 1e3 * r) tangent = true;
        double bestD;
        int best = nearestUnclaimedHit(n, h, claimed, root, bestD);
        bool matched = best >= 0 && bestD < 0.05 && !out;
        if (matched) {
            claimed[best] = true;
            double te = std::abs(double(h[best].x) - root.t) / j.L;
            res.tErr.add(te);
            res.paramErr.add(std::max(std::abs(double(h[best].y) - root.u), std::abs(double(h[best].z) - root.v)));
            if (in && !tangent && te > wrongLimit(j, root.sinAngle)) wrong = true;
        }
        if (tangent || (!in && !out)) {
            ambiguous = true;
            continue;
        }
        if (in && !matched) missed = true;
    }
    bool falseHit = false;
    for (int i = 0; i < n; ++i) {
        if (claimed[i]) continue;
        // Not a reference root: a false hit when the claimed point is off the ray.
        dvec3 P = patchPoint(q, double(h[i].y), double(h[i].z));
        if (offRay(P, dv(q.o), dv(q.d)) > j.mDist()) falseHit = true;
    }
    // With no isolated roots (a ray in a planar patch, a patch without height) only false hits
    // are judged: whatever the core reports must lie on the ray.
    if (ref.degenerate) {
        ++res.judged;
        res.falseHits += falseHit;
        return;
    }
    if (ambiguous && !falseHit) return;
    if ((missed || falseHit || wrong) && debugOn()) {
        std::fprintf(stderr, "patch: missed=%d false=%d wrong=%d", int(missed), int(falseHit), int(wrong));
        debugPatch(q, n, h, ref);
    }
    ++res.judged;
    res.misses += missed;
    res.falseHits += falseHit;
    res.wrong += wrong;
}

// ---- the prism's segment ----------------------------------------------------------------------

struct PrismQuery {
    CorePrism p;
    glm::vec3 o, d;
    bool originMayBeInside = false;
};

bool finitePoint(const CorePoint& e) { return std::isfinite(e.t) && finite3(e.bary) && std::isfinite(e.w); }

double edgeDistance(const RefCrossing& c, const CorePrism& p)
{
    if (c.face < 2) return std::min({c.bary.x, c.bary.y, c.bary.z});
    int k = c.face - 2, k1 = (k + 1) % 3;
    double u = c.bary[k1];
    double h = double(p.whi) - double(p.wlo);
    double v = h != 0.0 ? (c.w - p.wlo) / h : 0.5;
    (void)k;
    return std::min({u, 1.0 - u, v, 1.0 - v});
}

// Zero-volume prisms (zero height, zero-area base) are hit at a single point: entry == exit.
bool zeroVolume(const CorePrism& p)
{
    if (p.wlo == p.whi) return true;
    glm::dvec3 c = glm::cross(dv(p.v[1]) - dv(p.v[0]), dv(p.v[2]) - dv(p.v[0]));
    return c == glm::dvec3(0.0);
}

void debugPrism(const PrismQuery& q, bool hit, const CorePoint& e, const CorePoint& x, const RefSegment& ref)
{
    std::fprintf(stderr, "prism:");
    for (int k = 0; k < 3; ++k) {
        debugVec("v", q.p.v[k]);
        debugVec("n", q.p.n[k]);
    }
    std::fprintf(stderr, " wlo=%.9g whi=%.9g\n ", q.p.wlo, q.p.whi);
    debugVec("o", q.o);
    debugVec("d", q.d);
    std::fprintf(stderr, "\n core: hit=%d entry t=%.9g face=%d w=%.9g exit t=%.9g face=%d w=%.9g\n", int(hit), e.t, e.face, e.w, x.t,
                 x.face, x.w);
    std::fprintf(stderr, " ref: hit=%d inside=%d entry=%.9g exit=%.9g crossings:", int(ref.hit), int(ref.originInside), ref.entry,
                 ref.exit);
    for (const RefCrossing& c : ref.crossings) std::fprintf(stderr, " [t=%.9g face=%d w=%.9g sin=%.3g]", c.t, c.face, c.w, c.sinAngle);
    std::fprintf(stderr, "\n");
}

void judgePrism(const CoreApi& api, const PrismQuery& q, const Judge& j, CaseResult& res)
{
    ++res.rays;
    CorePoint e, x;
    bool hit = api.prismSegment(q.p, q.o, q.d, &e, &x);
    if (hit && (!finitePoint(e) || !finitePoint(x))) {
        ++res.nonFinite;
        return;
    }
    RefSegment ref = refPrismSegment(q.p, dv(q.o), dv(q.d), q.originMayBeInside);
    if (ref.degenerate) return;
    dvec3 o = dv(q.o), d = dv(q.d);
    auto residual = [&](const CorePoint& c) { return offRay(refPrismPoint(q.p, dv(c.bary), c.w), o, d); };
    double mDist = j.mDist();
    bool flat = zeroVolume(q.p);
    if (ref.hit) {
        bool ambiguous = false;
        if (flat) {
            ambiguous = edgeDistance(ref.in, q.p) < j.slop + j.r(ref.in.sinAngle);
        } else {
            ambiguous = ref.exit - ref.entry < mDist;
            // Where rounding exceeds the slop (far from the origin), a crossing nearer a face's
            // edge than the rounding may fall on either side of both faces there.
            for (const RefCrossing* c : {&ref.in, &ref.out})
                if ((c != &ref.in || !ref.originInside) && edgeDistance(*c, q.p) < j.r(c->sinAngle) - j.slop) ambiguous = true;
        }
        // A ray nearly tangent to the face it starts on: in or out is decided by rounding.
        for (const RefCrossing& c : ref.crossings)
            if (q.originMayBeInside && std::abs(c.t) < 1e-2 * j.L && c.sinAngle < 1e-2) ambiguous = true;
        if (hit) {
            double te = std::max(std::abs(double(e.t) - ref.entry), std::abs(double(x.t) - ref.exit)) / j.L;
            res.tErr.add(te);
            if (!ref.originInside) {
                double h = std::abs(double(q.p.whi) - double(q.p.wlo));
                double wScale = h > 0.0 ? h : j.L;
                double be = 0.0;
                for (int k = 0; k < 3; ++k)
                    be = std::max({be, std::abs(double(e.bary[k]) - ref.in.bary[k]), std::abs(double(x.bary[k]) - ref.out.bary[k])});
                be = std::max({be, std::abs(double(e.w) - ref.in.w) / wScale, std::abs(double(x.w) - ref.out.w) / wScale});
                res.paramErr.add(be);
            }
            // With the origin inside, the entry's (b, w) must be the origin's: P(b, w) = o.
            bool wrongStart = ref.originInside && glm::length(refPrismPoint(q.p, dv(e.bary), e.w) - o) > mDist;
            if (ref.originInside) res.paramErr.add(glm::length(refPrismPoint(q.p, dv(e.bary), e.w) - o) / j.L);
            if (!ambiguous && (wrongStart || te > wrongLimit(j, std::min(ref.in.sinAngle, ref.out.sinAngle)))) ++res.wrong;
        }
        if (ambiguous) return;
        ++res.judged;
        if (!hit) ++res.misses;
        if ((!hit || std::max(std::abs(double(e.t) - ref.entry), std::abs(double(x.t) - ref.exit)) >
                         wrongLimit(j, std::min(ref.in.sinAngle, ref.out.sinAngle)) * j.L) &&
            debugOn())
            debugPrism(q, hit, e, x, ref);
        return;
    }
    if (hit) {
        // The reference has no segment: tolerated only within the core's slop of the prism.
        if (std::max(residual(e), residual(x)) > mDist) {
            ++res.judged;
            ++res.falseHits;
            if (debugOn()) debugPrism(q, hit, e, x, ref);
        }
        return;
    }
    ++res.judged;
}

// ---- generators ------------------------------------------------------------------------------

// A small triangle on a sphere of radius R around `centre`, size ~ `size`, with radial
// directions (every slab planar), counter-clockwise seen from outside.
CorePrism sphereTriangle(Rng& g, double R, double size, dvec3 centre, double lo, double hi)
{
    dvec3 c = randUnit(g), e1, e2;
    basis(c, e1, e2);
    double a0 = uni(g, 0, 2 * kPi);
    CorePrism p;
    for (int k = 0; k < 3; ++k) {
        double a = a0 + k * 2 * kPi / 3 + uni(g, -0.3, 0.3), rad = size * uni(g, 0.6, 1.0);
        dvec3 dir = glm::normalize(c + rad / R * (std::cos(a) * e1 + std::sin(a) * e2));
        p.v[k] = f3(centre + R * dir);
        p.n[k] = fnorm(f3(dir));
        p.t[k] = glm::vec2(float(uni(g, 0, 1)), float(uni(g, 0, 1)));
    }
    p.wlo = float(lo);
    p.whi = float(hi);
    return p;
}

// A triangle on a cylinder along y with radial directions: edge 0 -> 1 is vertical, so its slab
// is a parallelogram (both directions bit-identical).
CorePrism cylinderTriangle(Rng& g, double R, double size, dvec3 centre, double lo, double hi)
{
    double th = uni(g, 0, 2 * kPi), y = uni(g, -1, 1) * size * 4;
    double th2 = th + size / R * uni(g, 0.6, 1.0);
    dvec3 pos[3] = {{R * std::cos(th), y, R * std::sin(th)},
                    {R * std::cos(th), y + size, R * std::sin(th)},
                    {R * std::cos(th2), y + size * uni(g, 0.0, 1.0), R * std::sin(th2)}};
    CorePrism p;
    for (int k = 0; k < 3; ++k) {
        p.v[k] = f3(centre + pos[k]);
        p.n[k] = fnorm(f3(dvec3(pos[k].x, 0, pos[k].z)));
        p.t[k] = glm::vec2(float(uni(g, 0, 1)), float(uni(g, 0, 1)));
    }
    dvec3 nrm = glm::cross(pos[1] - pos[0], pos[2] - pos[0]);
    if (glm::dot(nrm, dvec3(pos[0].x, 0, pos[0].z)) < 0) {
        std::swap(p.v[1], p.v[2]);
        std::swap(p.n[1], p.n[2]);
        std::swap(p.t[1], p.t[2]);
    }
    p.wlo = float(lo);
    p.whi = float(hi);
    return p;
}

// A triangle in a random plane whose directions deviate from its normal by ~`perturb`
// (twisted, curved slabs).
CorePrism twistedTriangle(Rng& g, double size, double perturb, dvec3 centre, double lo, double hi)
{
    dvec3 c = randUnit(g), e1, e2;
    basis(c, e1, e2);
    double a0 = uni(g, 0, 2 * kPi);
    CorePrism p;
    for (int k = 0; k < 3; ++k) {
        double a = a0 + k * 2 * kPi / 3 + uni(g, -0.3, 0.3), rad = size * uni(g, 0.6, 1.0);
        p.v[k] = f3(centre + rad * (std::cos(a) * e1 + std::sin(a) * e2));
        p.n[k] = fnorm(f3(c + perturb * randUnit(g)));
        p.t[k] = glm::vec2(float(uni(g, 0, 1)), float(uni(g, 0, 1)));
    }
    p.wlo = float(lo);
    p.whi = float(hi);
    return p;
}

// A concave region: directions converge on a focus at height f above the triangle, and the
// range goes past it, so the top triangle folds over (inverted beyond the focus).
CorePrism foldedTriangle(Rng& g, double size)
{
    CorePrism p = twistedTriangle(g, size, 0.0, dvec3(0.0), 0.0, 0.0);
    dvec3 c = glm::normalize(glm::cross(dv(p.v[1]) - dv(p.v[0]), dv(p.v[2]) - dv(p.v[0])));
    dvec3 centroid = (dv(p.v[0]) + dv(p.v[1]) + dv(p.v[2])) / 3.0;
    double f = size * uni(g, 0.5, 2.0);
    dvec3 focus = centroid + f * c + size * 0.2 * randUnit(g);
    double reach = 0.0;
    for (int k = 0; k < 3; ++k) {
        p.n[k] = fnorm(f3(focus - dv(p.v[k])));
        reach = std::max(reach, glm::length(focus - dv(p.v[k])));
    }
    p.wlo = float(-0.1 * f);
    p.whi = float(reach * uni(g, 1.1, 2.0));
    return p;
}

double prismRadius(const CorePrism& p)
{
    double r = 0.0;
    dvec3 c = (dv(p.v[0]) + dv(p.v[1]) + dv(p.v[2])) / 3.0;
    for (int k = 0; k < 3; ++k)
        for (double w : {double(p.wlo), double(p.whi)}) r = std::max(r, glm::length(dv(p.v[k]) + w * dv(p.n[k]) - c));
    return r;
}

dvec3 prismNormal(const CorePrism& p)
{
    dvec3 n = glm::cross(dv(p.v[1]) - dv(p.v[0]), dv(p.v[2]) - dv(p.v[0]));
    double l = glm::length(n);
    return l > 0 ? n / l : glm::normalize(dv(p.n[0]) + dv(p.n[1]) + dv(p.n[2]));
}

// Barycentrics in the simplex grown by `grow` on every side.
dvec3 randBary(Rng& g, double grow)
{
    double a = uni(g, 0, 1), b = uni(g, 0, 1);
    if (a + b > 1) {
        a = 1 - a;
        b = 1 - b;
    }
    dvec3 bary(1 - a - b, a, b);
    return (1.0 + 3.0 * grow) * bary - dvec3(grow);
}

enum class RayKind { Random, Grazing, AlongDirections, FromSlab, FromInside };

// A ray toward a random point of (or near) the prism.
PrismQuery prismRay(Rng& g, const CorePrism& p, RayKind kind)
{
    PrismQuery q;
    q.p = p;
    double h = double(p.whi) - double(p.wlo);
    double R = prismRadius(p);
    dvec3 N = prismNormal(p);
    if (kind == RayKind::FromSlab || kind == RayKind::FromInside) {
        dvec3 X;
        if (kind == RayKind::FromSlab) {
            int k = int(uni(g, 0, 3)) % 3, k1 = (k + 1) % 3;
            double u = uni(g, 0.05, 0.95), v = uni(g, 0.05, 0.95);
            dvec3 bary(0.0);
            bary[k] = 1 - u;
            bary[k1] = u;
            X = refPrismPoint(p, bary, p.wlo + v * h);
        } else {
            dvec3 bary = randBary(g, 0.0) * 0.7 + dvec3(0.1);
            X = refPrismPoint(p, bary, p.wlo + uni(g, 0.1, 0.9) * h);
        }
        q.o = f3(X);
        q.d = fnorm(f3(randUnit(g)));
        q.originMayBeInside = true;
        return q;
    }
    dvec3 bary = randBary(g, 0.15);
    double w = p.wlo + uni(g, -0.15, 1.15) * h;
    dvec3 dir;
    if (kind == RayKind::Random) {
        dir = randUnit(g);
    } else if (kind == RayKind::Grazing) {
        dvec3 e1, e2;
        basis(N, e1, e2);
        double a = uni(g, 0, 2 * kPi), el = logUni(g, 1e-3, 3e-2) * (uni(g, 0, 1) < 0.5 ? -1 : 1);
        dir = std::cos(el) * (std::cos(a) * e1 + std::sin(a) * e2) + std::sin(el) * N;
    } else {
        // Along the interpolated direction at a point just inside or outside one slab: parallel
        // (or nearly) to that slab's rulings, and to its plane where it is planar.
        int k = int(uni(g, 0, 3)) % 3;
        double off = logUni(g, 1e-6, 1e-2) * (uni(g, 0, 1) < 0.5 ? -1 : 1);
        bary = randBary(g, 0.0);
        double lost = bary[k] - off;
        bary[k] = off;
        bary[(k + 1) % 3] += 0.5 * lost;
        bary[(k + 2) % 3] += 0.5 * lost;
        dvec3 n = bary.x * dv(p.n[0]) + bary.y * dv(p.n[1]) + bary.z * dv(p.n[2]);
        dir = -glm::normalize(n);
    }
    dvec3 X = refPrismPoint(p, bary, w);
    double D = 4.0 * R + 1e-30;
    q.o = f3(X - D * dir);
    q.d = fnorm(f3(dir));
    return q;
}

struct PrismSpec {
    std::function<CorePrism(Rng&)> make;
    std::vector<RayKind> rays;
    int prisms = 400;
    int raysPerPrism = 20;
    double L = 1.0;  // feature size for the judge (and the error unit)
    double S = 1.0;  // largest coordinate or distance
};

CaseResult runPrisms(const CoreApi& api, const PrismSpec& s, uint64_t seed)
{
    Judge j;
    j.L = s.L;
    j.S = s.S;
    CaseResult res = begin(j);
    Rng g(seed);
    for (int i = 0; i < s.prisms; ++i) {
        CorePrism p = s.make(g);
        for (int r = 0; r < s.raysPerPrism; ++r) judgePrism(api, prismRay(g, p, s.rays[size_t(r) % s.rays.size()]), j, res);
    }
    return res;
}

// A slab as the core's ppomPrismSegment builds it: corners in float, a + w * n.
PatchQuery slab(glm::vec3 a, glm::vec3 b, glm::vec3 na, glm::vec3 nb, float lo, float hi)
{
    PatchQuery q;
    q.p00 = a + lo * na;
    q.p10 = b + lo * nb;
    q.p01 = a + hi * na;
    q.p11 = b + hi * nb;
    return q;
}

double patchSize(const PatchQuery& q)
{
    return std::max({glm::length(dv(q.p10) - dv(q.p00)), glm::length(dv(q.p01) - dv(q.p00)), glm::length(dv(q.p11) - dv(q.p00)),
                     glm::length(dv(q.p11) - dv(q.p10))});
}

enum class PatchRay { Random, ParallelToRuling, Tangent, NearTangent, FromPatch, NearEdge, ParallelOffPlane };

void aimPatch(Rng& g, PatchQuery& q, PatchRay kind)
{
    double size = patchSize(q);
    dvec3 dir, X;
    auto Pu = [&](double v) { return (1 - v) * (dv(q.p10) - dv(q.p00)) + v * (dv(q.p11) - dv(q.p01)); };
    auto Pv = [&](double u) { return (1 - u) * (dv(q.p01) - dv(q.p00)) + u * (dv(q.p11) - dv(q.p10)); };
    switch (kind) {
    case PatchRay::Random:
        X = patchPoint(q, uni(g, -0.1, 1.1), uni(g, -0.1, 1.1));
        dir = randUnit(g);
        break;
    case PatchRay::ParallelToRuling: {
        double u0 = uni(g, 0, 1), u1 = uni(g, 0, 1);
        while (std::abs(u1 - u0) < 0.1) u1 = uni(g, 0, 1);
        dir = glm::normalize(Pv(u0)) * (uni(g, 0, 1) < 0.5 ? 1.0 : -1.0);
        X = patchPoint(q, u1, uni(g, 0.02, 0.98));
        break;
    }
    case PatchRay::ParallelOffPlane: {
        // Planar patch, rulings all parallel: a ray along them, off the plane by a little.
        double u0 = uni(g, 0, 1);
        dir = glm::normalize(Pv(u0));
        dvec3 n = glm::normalize(glm::cross(Pu(0.5), Pv(u0)));
        X = patchPoint(q, uni(g, -0.1, 1.1), uni(g, 0.0, 1.0)) + logUni(g, 1e-6, 1e-1) * size * n * (uni(g, 0, 1) < 0.5 ? 1.0 : -1.0);
        break;
    }
    case PatchRay::Tangent:
    case PatchRay::NearTangent: {
        double u = uni(g, 0.1, 0.9), v = uni(g, 0.1, 0.9);
        dvec3 a = glm::normalize(Pu(v)), b = glm::normalize(Pv(u));
        double phi = uni(g, 0.2, kPi / 2 - 0.2) * (uni(g, 0, 1) < 0.5 ? 1 : -1);
        dir = glm::normalize(std::cos(phi) * a + std::sin(phi) * b);
        X = patchPoint(q, u, v);
        if (kind == PatchRay::NearTangent) {
            dvec3 n = glm::normalize(glm::cross(a, b));
            X += logUni(g, 1e-4, 1e-2) * size * n * (uni(g, 0, 1) < 0.5 ? 1.0 : -1.0);
        }
        break;
    }
    case PatchRay::FromPatch: {
        X = patchPoint(q, uni(g, 0.0, 1.0), uni(g, 0.0, 1.0));
        q.o = f3(X);
        q.d = fnorm(f3(randUnit(g)));
        return;
    }
    case PatchRay::NearEdge: {
        // Roots with u (or v) at 0 or 1 or within 1e-12 .. 1e-6 of it.
        double e = uni(g, 0, 1) < 0.25 ? 0.0 : logUni(g, 1e-12, 1e-6);
        double s = uni(g, 0, 1);
        int side = int(uni(g, 0, 4)) % 4;
        double u = side == 0 ? e : side == 1 ? 1 - e : s, v = side == 2 ? e : side == 3 ? 1 - e : s;
        X = patchPoint(q, u, v);
        dir = randUnit(g);
        break;
    }
    }
    double D = 4.0 * size;
    q.o = f3(X - D * dir);
    q.d = fnorm(f3(dir));
}

struct PatchSpec {
    std::function<PatchQuery(Rng&)> make;
    std::vector<PatchRay> rays;
    int patches = 1000;
    int raysPerPatch = 10;
    double L = 1.0, S = 1.0;
};

CaseResult runPatches(const CoreApi& api, const PatchSpec& s, uint64_t seed)
{
    Judge j;
    j.L = s.L;
    j.S = s.S;
    CaseResult res = begin(j);
    Rng g(seed);
    for (int i = 0; i < s.patches; ++i) {
        PatchQuery q = s.make(g);
        for (int r = 0; r < s.raysPerPatch; ++r) {
            aimPatch(g, q, s.rays[size_t(r) % s.rays.size()]);
            judgePatch(api, q, j, res);
        }
    }
    return res;
}

// Slab makers: the slab over the first edge of a generated prism.
PatchQuery slabOf(const CorePrism& p) { return slab(p.v[0], p.v[1], p.n[0], p.n[1], p.wlo, p.whi); }

// ---- triangles -------------------------------------------------------------------------------

struct TriSpec {
    std::function<std::array<glm::vec3, 3>(Rng&)> make;
    bool grazing = false;
    int triangles = 2000;
    int raysPerTriangle = 5;
    double L = 1.0, S = 1.0;
};

CaseResult runTriangles(const CoreApi& api, const TriSpec& s, uint64_t seed)
{
    Judge j;
    j.L = s.L;
    j.S = s.S;
    CaseResult res = begin(j);
    Rng g(seed);
    for (int i = 0; i < s.triangles; ++i) {
        std::array<glm::vec3, 3> t = s.make(g);
        TriQuery q{{t[0], t[1], t[2]}, {}, {}};
        dvec3 P[3] = {dv(t[0]), dv(t[1]), dv(t[2])};
        double size = std::max({glm::length(P[1] - P[0]), glm::length(P[2] - P[0]), glm::length(P[2] - P[1])});
        dvec3 N = glm::cross(P[1] - P[0], P[2] - P[0]);
        N = glm::length(N) > 0 ? glm::normalize(N) : randUnit(g);
        for (int r = 0; r < s.raysPerTriangle; ++r) {
            dvec3 b = randBary(g, 0.2);
            dvec3 X = b.x * P[0] + b.y * P[1] + b.z * P[2];
            dvec3 dir = randUnit(g);
            if (s.grazing) {
                dvec3 e1, e2;
                basis(N, e1, e2);
                double a = uni(g, 0, 2 * kPi), el = logUni(g, 1e-4, 1e-2);
                dir = std::cos(el) * (std::cos(a) * e1 + std::sin(a) * e2) + std::sin(el) * N;
            }
            q.o = f3(X - 4.0 * size * dir);
            q.d = fnorm(f3(dir));
            judgeTriangle(api, q, j, res);
        }
    }
    return res;
}

std::array<glm::vec3, 3> triangleAt(Rng& g, double size, dvec3 centre, double aspect)
{
    // aspect: height of the triangle over its longest edge (1 for a regular-ish one).
    dvec3 n = randUnit(g), e1, e2;
    basis(n, e1, e2);
    double a = uni(g, 0, 2 * kPi);
    dvec3 x = std::cos(a) * e1 + std::sin(a) * e2, y = glm::cross(n, x);
    dvec3 p0 = centre - 0.5 * size * x, p1 = centre + 0.5 * size * x;
    dvec3 p2 = centre + uni(g, -0.3, 0.3) * size * x + aspect * size * y;
    return {f3(p0), f3(p1), f3(p2)};
}

// ---- uv gradients ------------------------------------------------------------------------------

CaseResult runGradients(const CoreApi& api, double aspect, dvec3 centre, bool zeroUv, uint64_t seed)
{
    Judge j;
    j.L = 1.0;
    j.S = std::max(1.0, glm::length(centre));
    CaseResult res = begin(j);
    Rng g(seed);
    for (int i = 0; i < 4000; ++i) {
        std::array<glm::vec3, 3> t = triangleAt(g, 1.0, centre, aspect);
        if (aspect == 0.0) {
            // Exactly collinear in float (dyadic coordinates, p2 the midpoint).
            glm::vec3 p0(float(int(uni(g, -8, 8))) * 0.125f, float(int(uni(g, -8, 8))) * 0.125f, 0.25f);
            glm::vec3 e(float(int(uni(g, 1, 8))) * 0.25f, float(int(uni(g, -8, 8))) * 0.25f, float(int(uni(g, -8, 8))) * 0.25f);
            t = {p0, p0 + 2.0f * e, p0 + e};
        }
        CorePrism p;
        for (int k = 0; k < 3; ++k) {
            p.v[k] = t[size_t(k)];
            p.n[k] = glm::vec3(0, 0, 1);
        }
        if (zeroUv) {
            glm::vec2 a(float(uni(g, 0, 1)), float(uni(g, 0, 1))), b(float(uni(g, 0, 1)), float(uni(g, 0, 1)));
            p.t[0] = a;
            p.t[1] = b;
            p.t[2] = a + 0.5f * (b - a);
        } else {
            for (int k = 0; k < 3; ++k) p.t[k] = glm::vec2(float(uni(g, 0, 1)), float(uni(g, 0, 1)));
        }
        ++res.rays;
        glm::vec3 gu, gv;
        api.uvGradients(p, &gu, &gv);
        if (!finite3(gu) || !finite3(gv)) {
            ++res.nonFinite;
            continue;
        }
        if (zeroUv) {
            // The march over a zero-area UV footprint (entry and exit at one uv) stays finite.
            int steps = 0;
            float s = api.march(p.t[0], 0.9f, p.t[0], 0.1f, &steps);
            if (!std::isfinite(s) || steps > 200) ++res.nonFinite;
        }
        // Reference: the 2x2 Gram system gu.e1 = du1, gu.e2 = du2 (gu in the plane), in double.
        dvec3 e1 = dv(p.v[1]) - dv(p.v[0]), e2 = dv(p.v[2]) - dv(p.v[0]);
        double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
        double nn = g11 * g22 - g12 * g12;
        if (!(nn > 0.0) || glm::cross(e1, e2) == dvec3(0.0)) {
            // Zero area: the core must give zero gradients.
            ++res.judged;
            if (gu != glm::vec3(0.0f) || gv != glm::vec3(0.0f)) ++res.wrong;
            continue;
        }
        dvec2 du1 = dvec2(p.t[1]) - dvec2(p.t[0]), du2 = dvec2(p.t[2]) - dvec2(p.t[0]);
        dvec3 ru = ((g22 * du1.x - g12 * du2.x) * e1 + (g11 * du2.x - g12 * du1.x) * e2) / nn;
        dvec3 rv = ((g22 * du1.y - g12 * du2.y) * e1 + (g11 * du2.y - g12 * du1.y) * e2) / nn;
        double scale = std::max(glm::length(ru), glm::length(rv));
        if (!(scale > 0.0)) continue;
        double err = std::max(glm::length(dv(gu) - ru), glm::length(dv(gv) - rv)) / scale;
        ++res.judged;
        res.paramErr.add(err);
        if (err > 1e-2) ++res.wrong;
    }
    return res;
}

// ---- slab twist symmetry -----------------------------------------------------------------------

CaseResult runTwist(const CoreApi& api, double size, dvec3 centre, double perturb, uint64_t seed)
{
    Judge j;
    j.L = size;
    j.S = std::max(size, glm::length(centre));
    CaseResult res = begin(j);
    Rng g(seed);
    for (int i = 0; i < 20000; ++i) {
        dvec3 c = randUnit(g);
        glm::vec3 a = f3(centre + size * randUnit(g)), b = f3(centre + size * randUnit(g));
        glm::vec3 na = fnorm(f3(c + perturb * randUnit(g))), nb = fnorm(f3(c + perturb * randUnit(g)));
        float t1 = api.slabTwist(a, b, na, nb), t2 = api.slabTwist(b, a, nb, na);
        ++res.rays;
        ++res.judged;
        if (!std::isfinite(t1)) ++res.nonFinite;
        // Contract: bit-identical on both sides of the edge.
        if (std::memcmp(&t1, &t2, 4) != 0) ++res.misses;
        // Sign against double where the slab is clearly twisted.
        dvec3 A = dv(a), B = dv(b), NA = dv(na), NB = dv(nb);
        double ref = glm::dot(NB - NA, glm::cross(B - A, NA + NB));
        double bound = 64.0 * kEps * (glm::length(B - A) + kEps * glm::length(A)) * 4.0;
        if (std::abs(ref) > bound && (ref > 0) != (t1 > 0)) ++res.wrong;
        if (std::abs(ref) > bound) res.paramErr.add(std::abs(double(t1) - ref) / std::abs(ref));
    }
    return res;
}

// ---- watertightness over cooked shells ---------------------------------------------------------

struct CookedMesh {
    std::vector<CorePrism> prisms;
    std::vector<std::array<int, 3>> neighbor;  // prism across edge k, or -1
    std::vector<std::array<glm::dvec3, 2>> box;
    double L = 1.0;      // mean edge length
    double extent = 1.0;
    double S = 1.0;
    double hmax = 0.0;   // largest |w|
};

CookedMesh cookMesh(const ppom::samples::Mesh& m, double heightScale, double heightOffset, uint32_t seed, dvec3 translate,
                    double normalJitter)
{
    ppom::cook::Geometry geo{m.positions, m.normals, m.uvs, m.indices};
    for (auto& p : geo.positions) p = f3(dv(p) + translate);
    if (normalJitter > 0.0) {
        // Perturb per position (so the weld keeps one direction per position): twisted slabs.
        Rng g(seed * 7 + 1);
        std::map<std::array<float, 3>, glm::vec3> perturb;
        for (size_t v = 0; v < geo.positions.size(); ++v) {
            std::array<float, 3> key{geo.positions[v].x, geo.positions[v].y, geo.positions[v].z};
            auto it = perturb.find(key);
            if (it == perturb.end()) it = perturb.emplace(key, f3(normalJitter * randUnit(g))).first;
            geo.normals[v] = fnorm(geo.normals[v] + it->second);
        }
    }
    ppom::cook::MipLevel level{16, 16, std::vector<uint16_t>(256)};
    Rng g(seed);
    for (auto& t : level.texels) t = uint16_t(uni(g, 0, 65535.99));
    ppom::cook::ShellParams params;
    params.level0 = &level;
    params.valueScale = heightScale;
    params.valueOffset = heightOffset;
    params.flatTolerance = 0.0;
    params.skipDegenerate = true;
    params.threads = 1;
    std::vector<std::string> warnings;
    ppom::cook::Shell shell = ppom::cook::buildShell(geo, params, "numerics", warnings);
    CookedMesh out;
    double edges = 0.0;
    dvec3 lo(1e300), hi(-1e300);
    for (size_t p = 0; p < shell.prismTriangles.size(); ++p) {
        uint32_t tri = shell.prismTriangles[p];
        CorePrism q;
        for (int k = 0; k < 3; ++k) {
            uint32_t v = geo.indices[tri * 3 + uint32_t(k)];
            q.v[k] = geo.positions[v];
            q.n[k] = shell.extrusion[v];
            q.t[k] = geo.uvs[v];
        }
        // As the runtime (tests/cpu_trace.h) turns the bounds into heights.
        float w0 = ppom::format::heightOfTexel(float(heightScale), float(heightOffset), shell.bounds[p].lo);
        float w1 = ppom::format::heightOfTexel(float(heightScale), float(heightOffset), shell.bounds[p].hi);
        q.wlo = std::min(w0, w1);
        q.whi = std::max(w0, w1);
        out.prisms.push_back(q);
        std::array<int, 3> nb{-1, -1, -1};
        for (int k = 0; k < 3; ++k) {
            uint32_t link = shell.neighbors[p * 3 + size_t(k)];
            if (ppom::format::isNeighborLink(link)) nb[size_t(k)] = int(ppom::format::neighborPrism(link));
        }
        out.neighbor.push_back(nb);
        dvec3 blo(1e300), bhi(-1e300);
        for (int k = 0; k < 3; ++k)
            for (float w : {q.wlo, q.whi}) {
                dvec3 c = dv(q.v[k]) + double(w) * dv(q.n[k]);
                blo = glm::min(blo, c);
                bhi = glm::max(bhi, c);
            }
        out.box.push_back({blo, bhi});
        lo = glm::min(lo, blo);
        hi = glm::max(hi, bhi);
        edges += glm::length(dv(q.v[1]) - dv(q.v[0]));
        out.hmax = std::max({out.hmax, std::abs(double(q.wlo)), std::abs(double(q.whi))});
    }
    out.L = edges / double(std::max<size_t>(1, out.prisms.size()));
    out.extent = glm::length(hi - lo);
    out.S = std::max(glm::length(hi), glm::length(lo)) + 2.0 * out.extent;
    for (auto& b : out.box) {
        b[0] -= dvec3(1e-3 * out.L);
        b[1] += dvec3(1e-3 * out.L);
    }
    return out;
}

bool rayBox(dvec3 o, dvec3 d, const std::array<glm::dvec3, 2>& b)
{
    double t0 = 0.0, t1 = 1e300;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < b[0][a] || o[a] > b[1][a]) return false;
            continue;
        }
        double ta = (b[0][a] - o[a]) / d[a], tb = (b[1][a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

// A ray's stretch [a, b] (in t) inside one prism.
struct Interval {
    int prism;
    double a, b;
};

// A watertightness ray, as the core gets it (float) and in double for the reference.
struct WatertightRay {
    glm::vec3 o, d;
    dvec3 od, dd;
};

// Where a ray was aimed, for the debug lines: prisms p and q share edge k of p; u along the edge,
// height w.
struct SlabTarget {
    size_t p;
    int q, k;
    double u, w;
};

// Heights at which rays cross the slab prisms A and B share: both prisms' bottoms and tops (the
// cap edges) and two random heights within the union of their ranges.
std::vector<double> slabHeights(const CorePrism& A, const CorePrism& B, Rng& g)
{
    std::vector<double> ws = {A.wlo, A.whi, B.wlo, B.whi};
    double wl = std::min(A.wlo, B.wlo), wh = std::max(A.whi, B.whi);
    ws.push_back(uni(g, wl, wh));
    ws.push_back(uni(g, wl, wh));
    return ws;
}

// A ray through slab point X (slab direction n there), from outside the whole mesh: grazing rays
// 1e-3 .. 3e-2 rad off the surface, others 0.1 .. 1.5 rad.
WatertightRay aimThroughSlab(const CookedMesh& mesh, dvec3 X, dvec3 n, bool grazing, Rng& g)
{
    dvec3 e1, e2;
    basis(n, e1, e2);
    double el = grazing ? logUni(g, 1e-3, 3e-2) : uni(g, 0.1, 1.5);
    double az = uni(g, 0, 2 * kPi);
    dvec3 dir = -(std::sin(el) * n) + std::cos(el) * (std::cos(az) * e1 + std::sin(az) * e2);
    double D = std::max(2.0 * mesh.extent, 4.0 * mesh.hmax / std::sin(el));
    WatertightRay ray;
    ray.o = f3(X - D * dir);
    ray.d = fnorm(f3(dir));
    ray.od = dv(ray.o);
    ray.dd = dv(ray.d);
    return ray;
}

// The core's and the reference's segment of every prism whose box the ray meets; counts
// non-finite answers and the t error where both hit.
void traceAllPrisms(const CoreApi& api, const CookedMesh& mesh, const WatertightRay& ray, CaseResult& res,
                    std::vector<Interval>& core, std::vector<Interval>& ref)
{
    for (size_t c = 0; c < mesh.prisms.size(); ++c) {
        if (!rayBox(ray.od, ray.dd, mesh.box[c])) continue;
        CorePoint ce, cx;
        bool hit = api.prismSegment(mesh.prisms[c], ray.o, ray.d, &ce, &cx);
        if (hit && (!finitePoint(ce) || !finitePoint(cx))) {
            ++res.nonFinite;
            hit = false;
        }
        RefSegment rs = refPrismSegment(mesh.prisms[c], ray.od, ray.dd, false);
        if (hit) core.push_back({int(c), ce.t, cx.t});
        if (rs.hit) ref.push_back({int(c), rs.entry, rs.exit});
        if (hit && rs.hit) {
            res.tErr.add(std::max(std::abs(ce.t - rs.entry), std::abs(cx.t - rs.exit)) / mesh.L);
        }
    }
}

// Gaps: stretches of the reference union that no core interval covers, judged by how deep they
// lie inside the prism the reference puts there (a stretch at a boundary is rounding of where two
// segments meet). The deepest, in units of L.
double deepestGap(const CookedMesh& mesh, const WatertightRay& ray, const std::vector<Interval>& core,
                  const std::vector<Interval>& ref)
{
    std::vector<Interval> merged = core;
    std::sort(merged.begin(), merged.end(), [](const Interval& x, const Interval& y) { return x.a < y.a; });
    double gapWidth = 0.0;
    auto judgeGap = [&](const Interval& iv, double a, double b) {
        if (b <= a) return;
        double depth = refPrismDepth(mesh.prisms[size_t(iv.prism)], ray.od + 0.5 * (a + b) * ray.dd);
        gapWidth = std::max(gapWidth, depth / mesh.L);
    };
    for (const Interval& iv : ref) {
        double at = iv.a;
        for (const Interval& c : merged) {
            if (c.b <= at) continue;
            if (c.a >= iv.b) break;
            if (c.a > at) judgeGap(iv, at, c.a);
            at = std::max(at, c.b);
            if (at >= iv.b) break;
        }
        if (at < iv.b) judgeGap(iv, at, iv.b);
    }
    return gapWidth;
}

// Double hits: a stretch two core segments share beyond what their reference segments share,
// judged by how far it lies outside the prism that should not claim it. The furthest, in units of L.
double furthestOverlap(const CookedMesh& mesh, const WatertightRay& ray, const std::vector<Interval>& core,
                       const std::vector<Interval>& ref)
{
    double overlapWidth = 0.0;
    for (size_t x = 0; x < core.size(); ++x)
        for (size_t y = x + 1; y < core.size(); ++y) {
            double a = std::max(core[x].a, core[y].a), b = std::min(core[x].b, core[y].b);
            if (b <= a) continue;
            const Interval *rx = nullptr, *ry = nullptr;
            for (const Interval& iv : ref) {
                if (iv.prism == core[x].prism) rx = &iv;
                if (iv.prism == core[y].prism) ry = &iv;
            }
            // The part of [a, b] outside the reference overlap: its longest piece.
            double ra = 0.0, rb = 0.0;
            if (rx && ry) {
                ra = std::max(rx->a, ry->a);
                rb = std::min(rx->b, ry->b);
            }
            double pa = a, pb = b;
            if (rb > ra) {
                if (ra - a >= b - rb) {
                    pb = std::min(b, ra);
                } else {
                    pa = std::max(a, rb);
                }
            }
            if (pb <= pa) continue;
            dvec3 m = ray.od + 0.5 * (pa + pb) * ray.dd;
            double outside = -std::min(refPrismDepth(mesh.prisms[size_t(core[x].prism)], m),
                                       refPrismDepth(mesh.prisms[size_t(core[y].prism)], m));
            overlapWidth = std::max(overlapWidth, std::min(outside, 1e3 * mesh.L) / mesh.L);
        }
    return overlapWidth;
}

void debugIntervals(const char* label, const std::vector<Interval>& intervals)
{
    std::fprintf(stderr, "%s", label);
    for (const Interval& iv : intervals) std::fprintf(stderr, " %d[%.9g, %.9g]", iv.prism, iv.a, iv.b);
}

// PPOM_NUMERICS_DEBUG: a failing watertightness ray, both interval lists, and every prism of
// `shown` whose interval differs from its counterpart in `other` (gaps show the reference's
// prisms, double hits the core's).
void debugWatertightRay(const char* what, double width, const SlabTarget& at, const CoreApi& api, const CookedMesh& mesh,
                        const WatertightRay& ray, const std::vector<Interval>& core, const std::vector<Interval>& ref,
                        const std::vector<Interval>& shown, const std::vector<Interval>& other)
{
    std::fprintf(stderr, "%s %.3g (prisms %zu|%d edge %d u=%g w=%g):", what, width, at.p, at.q, at.k, at.u, at.w);
    debugVec("o", ray.o);
    debugVec("d", ray.d);
    debugIntervals("\n  core:", core);
    debugIntervals("\n  ref: ", ref);
    std::fprintf(stderr, "\n");
    for (const Interval& iv : shown) {
        const Interval* c = nullptr;
        for (const Interval& x : other)
            if (x.prism == iv.prism) c = &x;
        if (c && std::abs(c->a - iv.a) + std::abs(c->b - iv.b) < 1e-3 * mesh.L) continue;
        CorePoint ce, cx;
        bool hit = api.prismSegment(mesh.prisms[size_t(iv.prism)], ray.o, ray.d, &ce, &cx);
        PrismQuery pq{mesh.prisms[size_t(iv.prism)], ray.o, ray.d, false};
        debugPrism(pq, hit, ce, cx, refPrismSegment(pq.p, ray.od, ray.dd, false));
    }
}

// One ray against every prism: a gap or a double hit deeper than tauWidth (units of L) counts.
void judgeWatertightRay(const CoreApi& api, const CookedMesh& mesh, const WatertightRay& ray, const SlabTarget& at,
                        double tauWidth, CaseResult& res)
{
    std::vector<Interval> core, ref;
    traceAllPrisms(api, mesh, ray, res, core, ref);
    ++res.rays;
    ++res.judged;
    double gapWidth = deepestGap(mesh, ray, core, ref);
    res.worstGap = std::max(res.worstGap, gapWidth);
    if (gapWidth > tauWidth) ++res.gaps;
    if (gapWidth > tauWidth && debugOn()) debugWatertightRay("gap", gapWidth, at, api, mesh, ray, core, ref, ref, core);
    double overlapWidth = furthestOverlap(mesh, ray, core, ref);
    res.worstOverlap = std::max(res.worstOverlap, overlapWidth);
    if (overlapWidth > tauWidth) ++res.doubleHits;
    if (overlapWidth > tauWidth && debugOn())
        debugWatertightRay("double hit", overlapWidth, at, api, mesh, ray, core, ref, core, ref);
}

// Rays through the slab over edge k of prism p, shared with prism q: 9 points along the edge (the
// end ones on the shared vertices' rulings) at every height of slabHeights, dirsPerTarget rays each.
void raysThroughSharedSlab(const CoreApi& api, const CookedMesh& mesh, size_t p, int k, int dirsPerTarget, bool grazingOnly,
                           double tauWidth, Rng& g, CaseResult& res)
{
    int q = mesh.neighbor[p][size_t(k)];
    const CorePrism& A = mesh.prisms[p];
    const CorePrism& B = mesh.prisms[size_t(q)];
    int k1 = (k + 1) % 3;
    dvec3 va = dv(A.v[k]), vb = dv(A.v[k1]), na = dv(A.n[k]), nb = dv(A.n[k1]);
    std::vector<double> ws = slabHeights(A, B, g);
    for (int iu = 0; iu <= 8; ++iu) {
        double u = iu / 8.0;
        for (double w : ws) {
            dvec3 X = (1 - u) * (va + w * na) + u * (vb + w * nb);
            dvec3 n = glm::normalize((1 - u) * na + u * nb);
            for (int r = 0; r < dirsPerTarget; ++r) {
                bool grazing = grazingOnly || r % 3 == 2;
                judgeWatertightRay(api, mesh, aimThroughSlab(mesh, X, n, grazing, g), {p, q, k, u, w}, tauWidth, res);
            }
        }
    }
}

// Rays through the shared slabs (u in 0..1 along the edge: u = 0, 1 are the shared vertices'
// rulings) at heights spanning both prisms' ranges, including each range's ends (the cap edges).
CaseResult runWatertight(const CoreApi& api, const CookedMesh& mesh, int dirsPerTarget, bool grazingOnly, uint64_t seed)
{
    Judge j;
    j.L = mesh.L;
    j.S = mesh.S;
    CaseResult res = begin(j);
    Rng g(seed);
    // A gap counts when the uncovered stretch reaches deeper than this into its prism (in units of
    // L), a double hit when the doubly claimed stretch lies further than this outside one of the
    // two prisms: the core's tolerance is 1e-5 of the triangle and rounding at the distances used
    // here (D / L < 500) is ~1e-5 L, while a prism that loses its entry leaves a stretch as deep
    // as half its chord.
    // Far from the origin the float grid itself is coarser: 16 roundings of the coordinates.
    const double tauWidth = std::max(1e-4, j.kRound * j.floor());
    for (size_t p = 0; p < mesh.prisms.size(); ++p)
        for (int k = 0; k < 3; ++k) {
            int q = mesh.neighbor[p][size_t(k)];
            if (q < int(p)) continue;  // each shared edge once (and not boundaries)
            raysThroughSharedSlab(api, mesh, p, k, dirsPerTarget, grazingOnly, tauWidth, g, res);
        }
    return res;
}

// ---- the case list -------------------------------------------------------------------------------

std::vector<CaseDef> makeCases()
{
    std::vector<CaseDef> c;
    auto add = [&](std::string name, Kind kind, std::string what, std::function<CaseResult(const CoreApi&)> run) {
        c.push_back({std::move(name), kind, std::move(what), std::move(run)});
    };
    const dvec3 far4(7071.3, -5210.9, 4632.2), far6(707130.7, -521093.1, 463224.9);

    // Ray / triangle (rayTriangle).
    add("triangle/regular", Kind::Triangle, "edge ~1 at the origin, random rays from 4 edge lengths away", [](const CoreApi& a) {
        return runTriangles(a, {[](Rng& g) { return triangleAt(g, 1.0, dvec3(0.0), uni(g, 0.5, 1.0)); }, false, 2000, 5, 1.0, 5.0}, 11);
    });
    add("triangle/grazing", Kind::Triangle, "rays 1e-4 .. 1e-2 rad off the plane", [](const CoreApi& a) {
        return runTriangles(a, {[](Rng& g) { return triangleAt(g, 1.0, dvec3(0.0), uni(g, 0.5, 1.0)); }, true, 2000, 5, 1.0, 5.0}, 12);
    });
    add("triangle/sliver-1e-3", Kind::Triangle, "height / longest edge = 1e-3", [](const CoreApi& a) {
        return runTriangles(a, {[](Rng& g) { return triangleAt(g, 1.0, dvec3(0.0), 1e-3); }, false, 2000, 5, 1.0, 5.0}, 13);
    });
    add("triangle/sliver-1e-6", Kind::Triangle, "height / longest edge = 1e-6", [](const CoreApi& a) {
        return runTriangles(a, {[](Rng& g) { return triangleAt(g, 1.0, dvec3(0.0), 1e-6); }, false, 2000, 5, 1.0, 5.0}, 14);
    });
    add("triangle/zero-area", Kind::Triangle, "exactly collinear corners (p2 = midpoint, exact in float)", [](const CoreApi& a) {
        return runTriangles(a,
                            {[](Rng& g) {
                                 glm::vec3 p0(float(int(uni(g, -8, 8))) * 0.125f, float(int(uni(g, -8, 8))) * 0.125f, 0.25f);
                                 glm::vec3 e(float(int(uni(g, 1, 8))) * 0.25f, float(int(uni(g, -8, 8))) * 0.25f,
                                             float(int(uni(g, -8, 8))) * 0.25f);
                                 return std::array<glm::vec3, 3>{p0, p0 + 2.0f * e, p0 + e};
                             },
                             false, 2000, 5, 1.0, 5.0},
                            15);
    });
    add("triangle/tiny-1e-4", Kind::Triangle, "edge 1e-4 at the origin", [](const CoreApi& a) {
        return runTriangles(a, {[](Rng& g) { return triangleAt(g, 1e-4, dvec3(0.0), uni(g, 0.5, 1.0)); }, false, 2000, 5, 1e-4, 5e-4}, 16);
    });
    add("triangle/large-1e6", Kind::Triangle, "edge 1e6 at the origin (scale invariance)", [](const CoreApi& a) {
        return runTriangles(a, {[](Rng& g) { return triangleAt(g, 1e6, dvec3(0.0), uni(g, 0.5, 1.0)); }, false, 2000, 5, 1e6, 5e6}, 17);
    });
    add("triangle/far-1e4", Kind::Triangle, "edge 1 at 1e4 from the origin", [far4](const CoreApi& a) {
        return runTriangles(a, {[far4](Rng& g) { return triangleAt(g, 1.0, far4, uni(g, 0.5, 1.0)); }, false, 2000, 5, 1.0, 1e4}, 18);
    });
    add("triangle/far-1e6", Kind::Triangle, "edge 100 at 1e6 from the origin", [far6](const CoreApi& a) {
        return runTriangles(a, {[far6](Rng& g) { return triangleAt(g, 100.0, far6, uni(g, 0.5, 1.0)); }, false, 2000, 5, 100.0, 1e6}, 19);
    });

    // Ray / bilinear patch (rayBilinearPatch) on slabs built as the core builds them.
    auto sphereSlab = [](double R, double size, dvec3 centre, double lo, double hi) {
        return [=](Rng& g) { return slabOf(sphereTriangle(g, R, size, centre, lo, hi)); };
    };
    auto twistedSlab = [](double size, double perturb, dvec3 centre, double lo, double hi) {
        return [=](Rng& g) { return slabOf(twistedTriangle(g, size, perturb, centre, lo, hi)); };
    };
    auto cylinderSlab = [](double R, double size, dvec3 centre, double lo, double hi) {
        return [=](Rng& g) { return slabOf(cylinderTriangle(g, R, size, centre, lo, hi)); };
    };
    using PR = PatchRay;
    add("patch/planar-trapezoid", Kind::Patch, "sphere slab, radial directions (A = 0 up to rounding)", [=](const CoreApi& a) {
        return runPatches(a, {sphereSlab(1.0, 0.2, dvec3(0.0), -0.02, 0.05), {PR::Random}, 1000, 10, 0.2, 1.0}, 21);
    });
    add("patch/parallelogram", Kind::Patch, "cylinder's vertical edge: equal directions (A = B = 0)", [=](const CoreApi& a) {
        return runPatches(a, {cylinderSlab(1.0, 0.2, dvec3(0.0), -0.02, 0.05), {PR::Random}, 1000, 10, 0.2, 1.0}, 22);
    });
    add("patch/nearly-planar", Kind::Patch, "directions off the normal by 1e-5", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(0.2, 1e-5, dvec3(0.0), 0.0, 0.05), {PR::Random}, 1000, 10, 0.2, 1.0}, 23);
    });
    add("patch/twisted", Kind::Patch, "directions off the normal by 0.5 (curved)", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(0.2, 0.5, dvec3(0.0), -0.05, 0.15), {PR::Random}, 1000, 10, 0.2, 1.0}, 24);
    });
    add("patch/parallel-to-ruling", Kind::Patch, "twisted slab, ray along one ruling, through another", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(0.2, 0.5, dvec3(0.0), -0.05, 0.15), {PR::ParallelToRuling}, 1000, 10, 0.2, 1.0}, 25);
    });
    add("patch/parallel-off-plane", Kind::Patch, "parallelogram, ray along the rulings 1e-6 .. 1e-1 off its plane", [=](const CoreApi& a) {
        return runPatches(a, {cylinderSlab(1.0, 0.2, dvec3(0.0), -0.02, 0.05), {PR::ParallelOffPlane}, 1000, 10, 0.2, 1.0}, 26);
    });
    add("patch/tangent", Kind::Patch, "ray in the tangent plane of a twisted slab (double root)", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(0.2, 0.5, dvec3(0.0), -0.05, 0.15), {PR::Tangent}, 1000, 10, 0.2, 1.0}, 27);
    });
    add("patch/near-tangent", Kind::Patch, "tangent ray moved 1e-4 .. 1e-2 off the slab (two close roots or none)", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(0.2, 0.5, dvec3(0.0), -0.05, 0.15), {PR::NearTangent}, 1000, 10, 0.2, 1.0}, 28);
    });
    add("patch/start-on-slab", Kind::Patch, "origin on the slab (t ~ 0)", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(0.2, 0.3, dvec3(0.0), -0.05, 0.15), {PR::FromPatch}, 1000, 10, 0.2, 1.0}, 29);
    });
    add("patch/roots-at-edges", Kind::Patch, "roots with u or v in {0, 1} or within 1e-12 .. 1e-6 of them", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(0.2, 0.3, dvec3(0.0), -0.05, 0.15), {PR::NearEdge}, 1000, 10, 0.2, 1.0}, 30);
    });
    add("patch/roots-at-edges-planar", Kind::Patch, "as above on sphere slabs", [=](const CoreApi& a) {
        return runPatches(a, {sphereSlab(1.0, 0.2, dvec3(0.0), -0.02, 0.05), {PR::NearEdge}, 1000, 10, 0.2, 1.0}, 31);
    });
    add("patch/zero-height", Kind::Patch, "top = bottom (a segment)", [=](const CoreApi& a) {
        return runPatches(a, {sphereSlab(1.0, 0.2, dvec3(0.0), 0.03, 0.03), {PR::Random}, 1000, 10, 0.2, 1.0}, 32);
    });
    add("patch/zero-direction-corner", Kind::Patch, "one corner's direction is (0, 0, 0) (a triangle)", [=](const CoreApi& a) {
        return runPatches(a,
                          {[](Rng& g) {
                               CorePrism p = twistedTriangle(g, 0.2, 0.3, dvec3(0.0), -0.05, 0.15);
                               p.n[0] = glm::vec3(0.0f);
                               return slabOf(p);
                           },
                           {PR::Random, PR::NearEdge},
                           1000,
                           10,
                           0.2,
                           1.0},
                          33);
    });
    add("patch/tiny-1e-4", Kind::Patch, "twisted slab of edge 1e-4 at the origin", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(1e-4, 0.3, dvec3(0.0), -2e-5, 5e-5), {PR::Random}, 1000, 10, 1e-4, 5e-4}, 34);
    });
    add("patch/huge-height", Kind::Patch, "sphere slab of edge 0.2, height 1e3", [=](const CoreApi& a) {
        return runPatches(a, {sphereSlab(1.0, 0.2, dvec3(0.0), 0.0, 1e3), {PR::Random}, 1000, 10, 0.2, 1e4}, 35);
    });
    add("patch/huge-height-twisted", Kind::Patch, "twisted slab of edge 0.2, height 1e3", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(0.2, 0.05, dvec3(0.0), 0.0, 1e3), {PR::Random}, 1000, 10, 0.2, 1e4}, 36);
    });
    add("patch/far-1e4", Kind::Patch, "twisted slab of edge 1 at 1e4", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(1.0, 0.3, far4, -0.2, 0.5), {PR::Random}, 1000, 10, 1.0, 1e4}, 37);
    });
    add("patch/far-1e6", Kind::Patch, "twisted slab of edge 100 at 1e6", [=](const CoreApi& a) {
        return runPatches(a, {twistedSlab(100.0, 0.3, far6, -20.0, 50.0), {PR::Random}, 1000, 10, 100.0, 1e6}, 38);
    });
    add("patch/far-1e6-planar", Kind::Patch, "sphere slab (R 1e3, edge 100) at 1e6", [=](const CoreApi& a) {
        return runPatches(a, {sphereSlab(1e3, 100.0, far6, -5.0, 20.0), {PR::Random}, 1000, 10, 100.0, 1e6}, 39);
    });

    // The prism's segment (ppomPrismSegment).
    using RK = RayKind;
    auto sphere = [](double R, double size, dvec3 centre, double lo, double hi) {
        return [=](Rng& g) { return sphereTriangle(g, R, size, centre, lo, hi); };
    };
    auto twisted = [](double size, double perturb, dvec3 centre, double lo, double hi) {
        return [=](Rng& g) { return twistedTriangle(g, size, perturb, centre, lo, hi); };
    };
    add("prism/sphere", Kind::Prism, "sphere triangles, radial directions (planar slabs)", [=](const CoreApi& a) {
        return runPrisms(a, {sphere(1.0, 0.2, dvec3(0.0), -0.02, 0.05), {RK::Random}, 400, 20, 0.2, 1.0}, 41);
    });
    add("prism/sphere-along-directions", Kind::Prism, "rays along -n next to a slab (parallel to its rulings and plane)",
        [=](const CoreApi& a) { return runPrisms(a, {sphere(1.0, 0.2, dvec3(0.0), -0.02, 0.05), {RK::AlongDirections}, 400, 20, 0.2, 1.0}, 42); });
    add("prism/cylinder", Kind::Prism, "cylinder triangles (one parallelogram slab)", [=](const CoreApi& a) {
        return runPrisms(a, {[](Rng& g) { return cylinderTriangle(g, 1.0, 0.2, dvec3(0.0), -0.02, 0.05); }, {RK::Random}, 400, 20, 0.2, 1.0}, 43);
    });
    add("prism/cylinder-along-directions", Kind::Prism, "radial rays next to the parallelogram slab", [=](const CoreApi& a) {
        return runPrisms(a, {[](Rng& g) { return cylinderTriangle(g, 1.0, 0.2, dvec3(0.0), -0.02, 0.05); }, {RK::AlongDirections}, 400, 20, 0.2, 1.0}, 44);
    });
    add("prism/nearly-planar", Kind::Prism, "directions off the normal by 1e-5", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(0.2, 1e-5, dvec3(0.0), 0.0, 0.05), {RK::Random, RK::AlongDirections}, 400, 20, 0.2, 1.0}, 45);
    });
    add("prism/twisted", Kind::Prism, "directions off the normal by 0.5 (curved slabs)", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(0.2, 0.5, dvec3(0.0), -0.05, 0.15), {RK::Random, RK::AlongDirections}, 400, 20, 0.2, 1.0}, 46);
    });
    add("prism/grazing", Kind::Prism, "rays 1e-3 .. 3e-2 rad off the base plane (silhouettes)", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(0.2, 0.2, dvec3(0.0), -0.02, 0.05), {RK::Grazing}, 400, 20, 0.2, 1.0}, 47);
    });
    add("prism/start-on-slab", Kind::Prism, "origin on a slab, random direction (in or out)", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(0.2, 0.3, dvec3(0.0), -0.05, 0.15), {RK::FromSlab}, 400, 20, 0.2, 1.0}, 48);
    });
    add("prism/origin-inside", Kind::Prism, "origin inside the prism (camera in the shell)", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(0.2, 0.3, dvec3(0.0), -0.05, 0.15), {RK::FromInside}, 400, 20, 0.2, 1.0}, 49);
    });
    add("prism/zero-height", Kind::Prism, "heightMin == heightMax (0.03 and 0)", [=](const CoreApi& a) {
        return runPrisms(a,
                         {[](Rng& g) {
                              double w = uni(g, 0, 1) < 0.5 ? 0.0 : 0.03;
                              return sphereTriangle(g, 1.0, 0.2, dvec3(0.0), w, w);
                          },
                          {RK::Random, RK::Grazing},
                          400,
                          20,
                          0.2,
                          1.0},
                         50);
    });
    add("prism/folded", Kind::Prism, "concave: directions meet at a focus inside the range (top folds over)", [=](const CoreApi& a) {
        return runPrisms(a, {[](Rng& g) { return foldedTriangle(g, 0.2); }, {RK::Random}, 400, 20, 0.2, 1.0}, 51);
    });
    add("prism/inverted", Kind::Prism, "clockwise winding, and heightMin > heightMax", [=](const CoreApi& a) {
        return runPrisms(a,
                         {[](Rng& g) {
                              CorePrism p = twistedTriangle(g, 0.2, 0.3, dvec3(0.0), -0.05, 0.15);
                              if (uni(g, 0, 1) < 0.5) {
                                  std::swap(p.v[1], p.v[2]);
                                  std::swap(p.n[1], p.n[2]);
                              } else {
                                  std::swap(p.wlo, p.whi);
                              }
                              return p;
                          },
                          {RK::Random},
                          400,
                          20,
                          0.2,
                          1.0},
                         52);
    });
    add("prism/non-unit-directions", Kind::Prism, "directions scaled by 0.2 .. 5", [=](const CoreApi& a) {
        return runPrisms(a,
                         {[](Rng& g) {
                              CorePrism p = twistedTriangle(g, 0.2, 0.3, dvec3(0.0), -0.05, 0.15);
                              for (auto& n : p.n) n *= float(logUni(g, 0.2, 5.0));
                              return p;
                          },
                          {RK::Random},
                          400,
                          20,
                          0.2,
                          1.0},
                         53);
    });
    add("prism/zero-direction", Kind::Prism, "one corner's direction is (0, 0, 0)", [=](const CoreApi& a) {
        return runPrisms(a,
                         {[](Rng& g) {
                              CorePrism p = twistedTriangle(g, 0.2, 0.3, dvec3(0.0), -0.05, 0.15);
                              p.n[int(uni(g, 0, 3)) % 3] = glm::vec3(0.0f);
                              return p;
                          },
                          {RK::Random},
                          400,
                          20,
                          0.2,
                          1.0},
                         54);
    });
    add("prism/zero-area", Kind::Prism, "collinear base corners (a wall of zero volume)", [=](const CoreApi& a) {
        return runPrisms(a,
                         {[](Rng& g) {
                              CorePrism p = twistedTriangle(g, 0.2, 0.3, dvec3(0.0), -0.05, 0.15);
                              glm::vec3 e(float(int(uni(g, 1, 8))) * 0.03125f, float(int(uni(g, -8, 8))) * 0.03125f, 0.0f);
                              p.v[0] = glm::vec3(0.125f, -0.25f, 0.0f);
                              p.v[1] = p.v[0] + 2.0f * e;
                              p.v[2] = p.v[0] + e;
                              return p;
                          },
                          {RK::Random},
                          400,
                          20,
                          0.2,
                          1.0},
                         55);
    });
    add("prism/sliver", Kind::Prism, "base height / longest edge = 1e-4", [=](const CoreApi& a) {
        return runPrisms(a,
                         {[](Rng& g) {
                              std::array<glm::vec3, 3> t = triangleAt(g, 0.2, dvec3(0.0), 1e-4);
                              CorePrism p = twistedTriangle(g, 0.2, 0.1, dvec3(0.0), -0.02, 0.05);
                              for (int k = 0; k < 3; ++k) p.v[k] = t[size_t(k)];
                              return p;
                          },
                          {RK::Random},
                          400,
                          20,
                          0.2,
                          1.0},
                         56);
    });
    add("prism/tiny-1e-4", Kind::Prism, "edge 1e-4 at the origin", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(1e-4, 0.3, dvec3(0.0), -2e-5, 5e-5), {RK::Random, RK::Grazing}, 400, 20, 1e-4, 5e-4}, 57);
    });
    add("prism/large-1e6", Kind::Prism, "sphere of radius 1e6, edge 2e5", [=](const CoreApi& a) {
        return runPrisms(a, {sphere(1e6, 2e5, dvec3(0.0), -2e4, 5e4), {RK::Random}, 400, 20, 2e5, 5e6}, 58);
    });
    add("prism/far-1e4", Kind::Prism, "edge 1 at 1e4 from the origin", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(1.0, 0.3, far4, -0.1, 0.25), {RK::Random}, 400, 20, 1.0, 1e4}, 59);
    });
    add("prism/far-1e6", Kind::Prism, "edge 100 at 1e6 from the origin", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(100.0, 0.3, far6, -10.0, 25.0), {RK::Random}, 400, 20, 100.0, 1e6}, 60);
    });
    add("prism/far-1e6-unit", Kind::Prism, "edge 1, height 0.1 at 1e6 (below the float grid: error only)", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(1.0, 0.3, far6, 0.0, 0.1), {RK::Random}, 400, 20, 1.0, 1e6}, 61);
    });
    add("prism/huge-height", Kind::Prism, "edge 0.2, height 1e3 (planar slabs)", [=](const CoreApi& a) {
        return runPrisms(a, {sphere(1.0, 0.2, dvec3(0.0), 0.0, 1e3), {RK::Random}, 400, 20, 0.2, 1e4}, 62);
    });
    add("prism/huge-height-twisted", Kind::Prism, "edge 0.2, height 1e3, directions off by 0.05", [=](const CoreApi& a) {
        return runPrisms(a, {twisted(0.2, 0.05, dvec3(0.0), 0.0, 1e3), {RK::Random}, 400, 20, 0.2, 1e4}, 63);
    });

    // UV gradients (shading frame, horizon distances).
    add("gradients/regular", Kind::Gradients, "ppomUvGradients on regular triangles", [](const CoreApi& a) {
        return runGradients(a, 0.8, dvec3(0.0), false, 71);
    });
    add("gradients/sliver-1e-2", Kind::Gradients, "height / longest edge = 1e-2", [](const CoreApi& a) {
        return runGradients(a, 1e-2, dvec3(0.0), false, 72);
    });
    add("gradients/sliver-1e-3", Kind::Gradients, "height / longest edge = 1e-3", [](const CoreApi& a) {
        return runGradients(a, 1e-3, dvec3(0.0), false, 73);
    });
    add("gradients/sliver-1e-4", Kind::Gradients, "height / longest edge = 1e-4", [](const CoreApi& a) {
        return runGradients(a, 1e-4, dvec3(0.0), false, 74);
    });
    add("gradients/far-1e4", Kind::Gradients, "edge 1 at 1e4", [far4](const CoreApi& a) { return runGradients(a, 0.8, far4, false, 75); });
    add("gradients/zero-area-uv", Kind::Gradients, "collinear UVs (and the march over one uv)", [](const CoreApi& a) {
        return runGradients(a, 0.8, dvec3(0.0), true, 76);
    });
    add("gradients/zero-area", Kind::Gradients, "exactly collinear corners: gradients must be 0", [](const CoreApi& a) {
        return runGradients(a, 0.0, dvec3(0.0), false, 77);
    });

    // Slab twist (diagonal bits): both sides of an edge must agree bit for bit.
    add("twist/random", Kind::Twist, "slabTwist(a,b,na,nb) vs (b,a,nb,na), random slabs", [](const CoreApi& a) {
        return runTwist(a, 1.0, dvec3(0.0), 0.5, 81);
    });
    add("twist/nearly-planar-far", Kind::Twist, "directions within 1e-5, at 1e4", [far4](const CoreApi& a) {
        return runTwist(a, 1.0, far4, 1e-5, 82);
    });

    // Watertightness of cooked shells (ppom::cook::buildShell over ppom::samples meshes).
    add("watertight/sphere", Kind::Watertight, "uvSphere(12, 6), radial directions, random bounds", [](const CoreApi& a) {
        static const CookedMesh m = cookMesh(ppom::samples::uvSphere(12, 6, 1.0f), 0.08, -0.03, 91, dvec3(0.0), 0.0);
        return runWatertight(a, m, 3, false, 91);
    });
    add("watertight/cylinder", Kind::Watertight, "cylinder(12, 4), parallel directions on vertical edges", [](const CoreApi& a) {
        static const CookedMesh m = cookMesh(ppom::samples::cylinder(12, 4, 0.5f, 1.0f), 0.05, -0.02, 92, dvec3(0.0), 0.0);
        return runWatertight(a, m, 3, false, 92);
    });
    add("watertight/plane-twisted", Kind::Watertight, "plane(6) with directions jittered by 0.3 per position", [](const CoreApi& a) {
        static const CookedMesh m = cookMesh(ppom::samples::plane(6, 1.0f), 0.1, -0.03, 93, dvec3(0.0), 0.3);
        return runWatertight(a, m, 3, false, 93);
    });
    add("watertight/cube", Kind::Watertight, "cube: welded diagonal directions across hard edges", [](const CoreApi& a) {
        static const CookedMesh m = cookMesh(ppom::samples::cube(1.0f), 0.1, -0.05, 94, dvec3(0.0), 0.0);
        return runWatertight(a, m, 6, false, 94);
    });
    add("watertight/sphere-grazing", Kind::Watertight, "sphere, only rays 1e-3 .. 3e-2 rad off the surface", [](const CoreApi& a) {
        static const CookedMesh m = cookMesh(ppom::samples::uvSphere(12, 6, 1.0f), 0.08, -0.03, 95, dvec3(0.0), 0.0);
        return runWatertight(a, m, 2, true, 95);
    });
    add("watertight/sphere-far-1e4", Kind::Watertight, "sphere moved to 1e4 from the origin", [far4](const CoreApi& a) {
        static const CookedMesh m = cookMesh(ppom::samples::uvSphere(12, 6, 1.0f), 0.08, -0.03, 96, far4, 0.0);
        return runWatertight(a, m, 3, false, 96);
    });
    return c;
}

}  // namespace

const std::vector<CaseDef>& allCases()
{
    static const std::vector<CaseDef> cases = makeCases();
    return cases;
}

const char* kindName(Kind kind)
{
    switch (kind) {
    case Kind::Triangle: return "triangle";
    case Kind::Patch: return "patch";
    case Kind::Prism: return "prism";
    case Kind::Watertight: return "watertight";
    case Kind::Gradients: return "gradients";
    case Kind::Twist: return "twist";
    }
    return "?";
}

}  // namespace ppom_numerics
