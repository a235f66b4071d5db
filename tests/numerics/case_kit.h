// case_kit.h - what the numerics cases share (internal to tests/numerics): seeded sampling, the
// judge, debug output, the query and spec types, and the makers and runners the case list uses.
// cases_queries.cpp judges single primitives (triangles, patches, prisms, gradients, twist),
// cases_watertight.cpp whole cooked shells, cases.cpp lists the cases.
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
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <ppom/format.h>

#include "cook.h"
#include "numerics.h"
#include "sample_scenes.h"

namespace ppom_numerics::kit {

constexpr double kEps = 1.0 / 16777216.0;  // 2^-24, one rounding of a float
constexpr double kPi = 3.14159265358979323846;

using Rng = std::mt19937_64;

inline double uni(Rng& g, double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
inline double logUni(Rng& g, double a, double b) { return std::exp(uni(g, std::log(a), std::log(b))); }

inline dvec3 randUnit(Rng& g)
{
    for (;;) {
        dvec3 v(uni(g, -1, 1), uni(g, -1, 1), uni(g, -1, 1));
        double l = glm::length(v);
        if (l > 0.1 && l <= 1.0) return v / l;
    }
}

inline void basis(dvec3 n, dvec3& e1, dvec3& e2)
{
    dvec3 h = std::abs(n.x) < 0.6 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    e1 = glm::normalize(glm::cross(h, n));
    e2 = glm::cross(n, e1);  // (e1, e2, n) right-handed
}

inline glm::vec3 f3(dvec3 v) { return glm::vec3(float(v.x), float(v.y), float(v.z)); }
// Normalised in float, as the cooker does.
inline glm::vec3 fnorm(glm::vec3 v) { return v / glm::length(v); }

inline bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Distance of a claimed surface point from the ray's line: how far the ray misses it. (Not the
// distance to the ray point at the claimed t, which is ill-conditioned along grazing rays.)
inline double offRay(dvec3 P, dvec3 o, dvec3 d) { return glm::length(glm::cross(P - o, d)) / glm::length(d); }

// PPOM_NUMERICS_DEBUG=N: print the first N failing queries of each case to stderr.
inline int debugBudget = 0;
inline int debugLimit()
{
    static int limit = [] {
        const char* e = std::getenv("PPOM_NUMERICS_DEBUG");
        return e ? std::atoi(e) : 0;
    }();
    return limit;
}
inline bool debugOn() { return debugBudget > 0 && debugBudget-- > 0; }
inline void debugVec(const char* name, glm::vec3 v) { std::fprintf(stderr, " %s=(%.9g, %.9g, %.9g)", name, v.x, v.y, v.z); }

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
inline double wrongLimit(const Judge& j, double sinAngle) { return std::max(1e-2, 64.0 * j.floor() / std::max(sinAngle, 1e-3)); }

inline CaseResult begin(const Judge& j)
{
    debugBudget = debugLimit();
    CaseResult r;
    r.floor = j.floor();
    return r;
}

inline bool finitePoint(const CorePoint& e) { return std::isfinite(e.t) && finite3(e.bary) && std::isfinite(e.w); }

struct PatchQuery {
    glm::vec3 p00, p10, p01, p11;
    glm::vec3 o, d;
};

struct PrismQuery {
    CorePrism p;
    glm::vec3 o, d;
    bool originMayBeInside = false;
};

enum class RayKind { Random, Grazing, AlongDirections, FromSlab, FromInside };

enum class PatchRay { Random, ParallelToRuling, Tangent, NearTangent, FromPatch, NearEdge, ParallelOffPlane };

struct PrismSpec {
    std::function<CorePrism(Rng&)> make;
    std::vector<RayKind> rays;
    int prisms = 400;
    int raysPerPrism = 20;
    double L = 1.0;  // feature size for the judge (and the error unit)
    double S = 1.0;  // largest coordinate or distance
};

struct PatchSpec {
    std::function<PatchQuery(Rng&)> make;
    std::vector<PatchRay> rays;
    int patches = 1000;
    int raysPerPatch = 10;
    double L = 1.0, S = 1.0;
};

struct TriSpec {
    std::function<std::array<glm::vec3, 3>(Rng&)> make;
    bool grazing = false;
    int triangles = 2000;
    int raysPerTriangle = 5;
    double L = 1.0, S = 1.0;
};

struct CookedMesh {
    std::vector<CorePrism> prisms;
    std::vector<std::array<int, 3>> neighbor;  // prism across edge k, or -1
    std::vector<std::array<glm::dvec3, 2>> box;
    double L = 1.0;      // mean edge length
    double extent = 1.0;
    double S = 1.0;
    double hmax = 0.0;   // largest |w|
};

// Makers and runners the case list (cases.cpp) builds from; cases_queries.cpp and
// cases_watertight.cpp define them.
PatchQuery slab(glm::vec3 a, glm::vec3 b, glm::vec3 na, glm::vec3 nb, float lo, float hi);
PatchQuery slabOf(const CorePrism& p);
CorePrism sphereTriangle(Rng& g, double R, double size, dvec3 centre, double lo, double hi);
CorePrism cylinderTriangle(Rng& g, double R, double size, dvec3 centre, double lo, double hi);
CorePrism twistedTriangle(Rng& g, double size, double perturb, dvec3 centre, double lo, double hi);
CorePrism foldedTriangle(Rng& g, double size);
std::array<glm::vec3, 3> triangleAt(Rng& g, double size, dvec3 centre, double aspect);
CaseResult runTriangles(const CoreApi& api, const TriSpec& s, uint64_t seed);
CaseResult runPatches(const CoreApi& api, const PatchSpec& s, uint64_t seed);
CaseResult runPrisms(const CoreApi& api, const PrismSpec& s, uint64_t seed);
CaseResult runGradients(const CoreApi& api, double aspect, dvec3 centre, bool zeroUv, uint64_t seed);
CaseResult runTwist(const CoreApi& api, double size, dvec3 centre, double perturb, uint64_t seed);
CookedMesh cookMesh(const ppom::samples::Mesh& m, double heightScale, double heightOffset, uint32_t seed, dvec3 translate,
                    double normalJitter);
CaseResult runWatertight(const CoreApi& api, const CookedMesh& mesh, int dirsPerTarget, bool grazingOnly, uint64_t seed);
void debugPrism(const PrismQuery& q, bool hit, const CorePoint& e, const CorePoint& x, const RefSegment& ref);

}  // namespace ppom_numerics::kit
