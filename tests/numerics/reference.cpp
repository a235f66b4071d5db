// reference.cpp - the double-precision reference, by methods other than the core's:
//  - ray/triangle by Pluecker coordinates (signed volumes of the ray with each edge) and the
//    plane equation, instead of Moller-Trumbore;
//  - ray/bilinear patch by projecting the patch along the ray onto the plane orthogonal to it
//    (a root is a zero of a 2D bilinear map F(u, v)), recursive subdivision of the parameter
//    square pruned by the convex hull of the projected corners, then Newton (Levenberg-Marquardt
//    where the Jacobian is singular) on (u, v) from each surviving cell, instead of the core's
//    quadratic in u and closest points of lines;
//  - the prism as every crossing with its five faces, first entry to last exit.
#include <algorithm>
#include <cmath>

#include "numerics.h"

namespace ppom_numerics {

double Dist::max() const
{
    double m = 0.0;
    for (double x : samples) m = std::max(m, x);
    return m;
}

double Dist::p99() const
{
    if (samples.empty()) return 0.0;
    std::vector<double> s = samples;
    size_t k = std::min(s.size() - 1, size_t(std::ceil(0.99 * double(s.size()))) - 1);
    std::nth_element(s.begin(), s.begin() + ptrdiff_t(k), s.end());
    return s[k];
}

RefTriangle refRayTriangle(dvec3 o, dvec3 d, dvec3 p0, dvec3 p1, dvec3 p2)
{
    RefTriangle r;
    dvec3 n = glm::cross(p1 - p0, p2 - p0);
    double nn = glm::dot(n, n);
    double dd = glm::dot(d, d);
    if (!(nn > 0.0) || !(dd > 0.0)) {
        r.degenerate = true;
        return r;
    }
    double dn = glm::dot(n, d);
    r.sinAngle = std::abs(dn) / std::sqrt(nn * dd);
    if (dn == 0.0) {
        r.degenerate = true;
        return r;
    }
    r.t = glm::dot(n, p0 - o) / dn;
    // Pluecker: the ray's signed volume with each edge is proportional to the barycentric of the
    // opposite corner.
    dvec3 a = p0 - o, b = p1 - o, c = p2 - o;
    double w0 = glm::dot(d, glm::cross(b, c));
    double w1 = glm::dot(d, glm::cross(c, a));
    double w2 = glm::dot(d, glm::cross(a, b));
    double s = w0 + w1 + w2;
    if (s == 0.0) {
        r.degenerate = true;
        return r;
    }
    r.bary = dvec3(w0, w1, w2) / s;
    return r;
}

namespace {

struct Patch2D {
    dvec2 c00, c10, c01, c11;
    dvec2 at(double u, double v) const
    {
        return (1 - v) * ((1 - u) * c00 + u * c10) + v * ((1 - u) * c01 + u * c11);
    }
    dvec2 du(double v) const { return (1 - v) * (c10 - c00) + v * (c11 - c01); }
    dvec2 dv(double u) const { return (1 - u) * (c01 - c00) + u * (c11 - c10); }
};

// Newton on F(u, v) = 0 from (u, v); Levenberg-Marquardt steps where the Jacobian is (nearly)
// singular, which is where double roots and degenerate patches live.
bool newton(const Patch2D& f, double scale, double& u, double& v)
{
    for (int it = 0; it < 200; ++it) {
        dvec2 F = f.at(u, v);
        double fn = glm::length(F);
        if (fn <= 1e-15 * scale) return true;
        dvec2 Fu = f.du(v), Fv = f.dv(u);
        double det = Fu.x * Fv.y - Fu.y * Fv.x;
        double su, sv;
        double jn = glm::dot(Fu, Fu) + glm::dot(Fv, Fv);
        if (!(jn > 0.0)) return false;
        if (std::abs(det) > 1e-10 * jn) {
            su = (F.x * Fv.y - F.y * Fv.x) / det;
            sv = (Fu.x * F.y - Fu.y * F.x) / det;
        } else {
            // (J^T J + lambda I) s = J^T F
            double lambda = 1e-12 * jn;
            double a = glm::dot(Fu, Fu) + lambda, b = glm::dot(Fu, Fv), c = glm::dot(Fv, Fv) + lambda;
            double gu = glm::dot(Fu, F), gv = glm::dot(Fv, F);
            double dt = a * c - b * b;
            if (!(dt > 0.0)) return false;
            su = (c * gu - b * gv) / dt;
            sv = (a * gv - b * gu) / dt;
        }
        // Damped: never jump further than the parameter square.
        double step = std::max(std::abs(su), std::abs(sv));
        if (step > 0.5) {
            su *= 0.5 / step;
            sv *= 0.5 / step;
        }
        u -= su;
        v -= sv;
        if (!(std::abs(u) < 3.0 && std::abs(v) < 3.0)) return false;
        if (step < 1e-17) break;
    }
    return glm::length(f.at(u, v)) <= 1e-11 * scale;
}

struct Subdivision {
    const Patch2D* f;
    double scale;
    double slack;
    int maxDepth;
    int leaves = 0;
    std::vector<dvec2> found;

    void run(double u0, double u1, double v0, double v1, int depth)
    {
        if (leaves > 1000) return;
        dvec2 a = f->at(u0, v0), b = f->at(u1, v0), c = f->at(u0, v1), e = f->at(u1, v1);
        dvec2 lo = glm::min(glm::min(a, b), glm::min(c, e)), hi = glm::max(glm::max(a, b), glm::max(c, e));
        if (lo.x > slack || lo.y > slack || hi.x < -slack || hi.y < -slack) return;
        if (depth == maxDepth) {
            ++leaves;
            double u = 0.5 * (u0 + u1), v = 0.5 * (v0 + v1);
            if (newton(*f, scale, u, v)) found.push_back(dvec2(u, v));
            return;
        }
        double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
        run(u0, um, v0, vm, depth + 1);
        run(um, u1, v0, vm, depth + 1);
        run(u0, um, vm, v1, depth + 1);
        run(um, u1, vm, v1, depth + 1);
    }
};

}  // namespace

RefPatch refRayPatch(dvec3 o, dvec3 d, dvec3 p00, dvec3 p10, dvec3 p01, dvec3 p11, double pad)
{
    RefPatch out;
    if (p01 == p00 && p11 == p10) {
        // No height: the patch is a segment, met (if at all) along a whole ruling of zero length.
        out.degenerate = true;
        return out;
    }
    dvec3 dn = glm::normalize(d);
    dvec3 helper = std::abs(dn.x) < 0.6 ? dvec3(1, 0, 0) : (std::abs(dn.y) < 0.6 ? dvec3(0, 1, 0) : dvec3(0, 0, 1));
    dvec3 e1 = glm::normalize(glm::cross(dn, helper));
    dvec3 e2 = glm::cross(dn, e1);
    auto proj = [&](dvec3 p) {
        dvec3 q = p - o;
        return dvec2(glm::dot(q, e1), glm::dot(q, e2));
    };
    Patch2D f{proj(p00), proj(p10), proj(p01), proj(p11)};
    double scale = std::max({glm::length(p00 - o), glm::length(p10 - o), glm::length(p01 - o), glm::length(p11 - o),
                             glm::length(p10 - p00), glm::length(p01 - p00), 1e-300});
    Subdivision s{&f, scale, 1e-13 * scale, 7};
    s.run(-pad, 1 + pad, -pad, 1 + pad, 0);
    if (s.leaves > 1000) out.degenerate = true;
    // Merge the roots found from neighbouring cells.
    std::vector<dvec2> roots;
    for (dvec2 r : s.found) {
        if (r.x < -pad || r.x > 1 + pad || r.y < -pad || r.y > 1 + pad) continue;
        bool dup = false;
        for (dvec2& q : roots)
            if (std::abs(q.x - r.x) < 1e-7 && std::abs(q.y - r.y) < 1e-7) dup = true;
        if (!dup) roots.push_back(r);
    }
    // A curve of roots (the ray in a planar patch, a patch of zero height) is not isolated.
    if (roots.size() > 2) out.degenerate = true;
    for (dvec2 r : roots) {
        RefPatchRoot root;
        root.u = r.x;
        root.v = r.y;
        dvec3 P = (1 - r.y) * ((1 - r.x) * p00 + r.x * p10) + r.y * ((1 - r.x) * p01 + r.x * p11);
        root.t = glm::dot(P - o, d) / glm::dot(d, d);
        dvec3 Pu = (1 - r.y) * (p10 - p00) + r.y * (p11 - p01);
        dvec3 Pv = (1 - r.x) * (p01 - p00) + r.x * (p11 - p10);
        dvec3 N = glm::cross(Pu, Pv);
        double nl = glm::length(N);
        root.sinAngle = nl > 0.0 ? std::abs(glm::dot(N, dn)) / nl : 0.0;
        if (!(nl > 0.0)) out.degenerate = true;
        out.roots.push_back(root);
    }
    std::sort(out.roots.begin(), out.roots.end(), [](const RefPatchRoot& a, const RefPatchRoot& b) { return a.t < b.t; });
    return out;
}

dvec3 refPrismPoint(const CorePrism& p, dvec3 bary, double w)
{
    dvec3 r(0.0);
    for (int k = 0; k < 3; ++k) r += bary[k] * (dv(p.v[k]) + w * dv(p.n[k]));
    return r;
}

double refPrismDepth(const CorePrism& p, dvec3 X)
{
    // Newton on P(b, w) = X for (b1, b2, w).
    dvec3 v[3], n[3];
    for (int k = 0; k < 3; ++k) {
        v[k] = dv(p.v[k]);
        n[k] = dv(p.n[k]);
    }
    double lo = std::min(p.wlo, p.whi), hi = std::max(p.wlo, p.whi);
    double b1 = 1.0 / 3.0, b2 = 1.0 / 3.0, w = 0.5 * (lo + hi);
    double scale = glm::length(v[1] - v[0]) + glm::length(v[2] - v[0]) + (hi - lo) + 1e-300;
    bool converged = false;
    for (int it = 0; it < 50; ++it) {
        dvec3 P = refPrismPoint(p, dvec3(1 - b1 - b2, b1, b2), w);
        dvec3 F = P - X;
        if (glm::length(F) <= 1e-14 * (scale + glm::length(X))) {
            converged = true;
            break;
        }
        dvec3 c1 = (v[1] + w * n[1]) - (v[0] + w * n[0]);
        dvec3 c2 = (v[2] + w * n[2]) - (v[0] + w * n[0]);
        dvec3 c3 = (1 - b1 - b2) * n[0] + b1 * n[1] + b2 * n[2];
        double det = glm::dot(c1, glm::cross(c2, c3));
        if (!(std::abs(det) > 0.0)) break;
        // Cramer's rule for [c1 c2 c3] s = F.
        double s1 = glm::dot(F, glm::cross(c2, c3)) / det;
        double s2 = glm::dot(c1, glm::cross(F, c3)) / det;
        double s3 = glm::dot(c1, glm::cross(c2, F)) / det;
        b1 -= s1;
        b2 -= s2;
        w -= s3;
        if (!(std::abs(b1) < 1e3 && std::abs(b2) < 1e3 && std::abs(w) < 1e3 * (scale + std::abs(hi)))) break;
        if (std::max({std::abs(s1), std::abs(s2), std::abs(s3) / scale}) < 1e-15) {
            converged = true;
            break;
        }
    }
    if (!converged) return -1e300;
    // Parameter margins to distances: barycentric k times the altitude over the opposite edge,
    // heights times the direction's length.
    double area2 = glm::length(glm::cross(v[1] - v[0], v[2] - v[0]));
    dvec3 bary(1 - b1 - b2, b1, b2);
    double depth = 1e300;
    for (int k = 0; k < 3; ++k) {
        double edge = glm::length(v[(k + 2) % 3] - v[(k + 1) % 3]);
        depth = std::min(depth, bary[k] * (edge > 0 ? area2 / edge : 0.0));
    }
    double nl = glm::length(bary.x * n[0] + bary.y * n[1] + bary.z * n[2]);
    depth = std::min({depth, (w - lo) * nl, (hi - w) * nl});
    return depth;
}

RefSegment refPrismSegment(const CorePrism& p, dvec3 o, dvec3 d, bool originMayBeInside)
{
    RefSegment seg;
    double lo = p.wlo, hi = p.whi;
    auto corner = [&](int k, double w) { return dv(p.v[k]) + w * dv(p.n[k]); };
    int caps = lo == hi ? 1 : 2;
    for (int cap = 0; cap < caps; ++cap) {
        double w = cap == 0 ? lo : hi;
        RefTriangle r = refRayTriangle(o, d, corner(0, w), corner(1, w), corner(2, w));
        if (r.degenerate) {
            // A zero-area cap is a segment; a ray in the cap's plane is not an isolated crossing.
            if (r.sinAngle == 0.0 && glm::length(glm::cross(corner(1, w) - corner(0, w), corner(2, w) - corner(0, w))) > 0.0)
                seg.degenerate = true;
            continue;
        }
        if (r.bary.x < 0.0 || r.bary.y < 0.0 || r.bary.z < 0.0) continue;
        seg.crossings.push_back({r.t, cap, r.bary, w, r.sinAngle});
    }
    if (lo != hi) {
        for (int k = 0; k < 3; ++k) {
            int k1 = (k + 1) % 3;
            RefPatch r = refRayPatch(o, d, corner(k, lo), corner(k1, lo), corner(k, hi), corner(k1, hi), 0.0);
            if (r.degenerate) seg.degenerate = true;
            for (const RefPatchRoot& q : r.roots) {
                if (q.u < 0.0 || q.u > 1.0 || q.v < 0.0 || q.v > 1.0) continue;
                dvec3 bary(0.0);
                bary[k] = 1.0 - q.u;
                bary[k1] = q.u;
                seg.crossings.push_back({q.t, 2 + k, bary, lo + q.v * (hi - lo), q.sinAngle});
            }
        }
    }
    std::sort(seg.crossings.begin(), seg.crossings.end(), [](const RefCrossing& a, const RefCrossing& b) { return a.t < b.t; });
    // An origin on a face (within rounding of the float origin, 1e-6 of the prism) starts on it:
    // that crossing counts as ahead, at t = 0, whichever side rounding put it on.
    double onFace = 0.0;
    if (originMayBeInside) {
        double size = glm::length(dv(p.v[1]) - dv(p.v[0])) + glm::length(dv(p.v[2]) - dv(p.v[0])) +
                      std::abs(hi - lo) * glm::length(dv(p.n[0]));
        onFace = 1e-6 * size / glm::length(d);
        for (RefCrossing& c : seg.crossings)
            if (std::abs(c.t) <= onFace) c.t = 0.0;
    }
    int ahead = 0;
    for (const RefCrossing& c : seg.crossings)
        if (c.t > 0.0 || (originMayBeInside && c.t == 0.0)) {
            if (ahead == 0) seg.in = c;
            seg.out = c;
            ++ahead;
        }
    if (ahead == 0) return seg;
    seg.hit = true;
    seg.entry = seg.in.t;
    seg.exit = seg.out.t;
    if (originMayBeInside && ahead % 2 == 1 && seg.in.t != 0.0) {
        seg.originInside = true;
        seg.entry = 0.0;
    }
    return seg;
}

}  // namespace ppom_numerics
