// cases_queries.cpp - single-primitive queries against the double reference: ray/triangle,
// ray/bilinear patch, the prism's segment, UV gradients and the slab-twist symmetry; the shapes
// and rays they are drawn from. See case_kit.h for how a query is judged.
#include "case_kit.h"

namespace ppom_numerics::kit {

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

}  // namespace ppom_numerics::kit
