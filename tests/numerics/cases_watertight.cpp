// cases_watertight.cpp - watertightness over cooked shells: rays aimed through shared slabs must
// meet the union of the prisms with no gap and no double hit. See case_kit.h for the judge.
#include "case_kit.h"

namespace ppom_numerics::kit {

// ---- watertightness over cooked shells ---------------------------------------------------------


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

}  // namespace ppom_numerics::kit
