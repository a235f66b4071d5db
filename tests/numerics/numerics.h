// numerics.h - the numerical hard cases of the shared shader core (docs DESIGN section 4),
// measured against a double-precision reference written independently of the core.
//
// Three parts, in three kinds of translation units:
//  - core_variant.cpp: the core itself (shaders/core/ppom_core.h) in float, compiled with the
//    floating-point flags under test (FMA contraction on or off) and exposed as a CoreApi of
//    plain function pointers. Its namespace is renamed per variant, so two variants can live in
//    one program (the report) without sharing inline functions.
//  - reference.cpp: ray/triangle (Pluecker coordinates), ray/bilinear patch (subdivision of the
//    patch projected along the ray, then Newton on the patch parameters) and the prism segment,
//    all in double on the same float inputs the core gets.
//  - cases.cpp: seeded distributions of prisms and rays per hard case, the comparison and the
//    statistics (miss rate, false-hit rate, error distribution, gaps and double hits).
// Nothing here includes a ppom header, so the variant TU can rename the core's namespace.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ppom_numerics {

// ---- the core under test -------------------------------------------------------------------

struct CorePrism {
    glm::vec3 v[3]{};
    glm::vec3 n[3]{};
    glm::vec2 t[3]{};
    float wlo = 0.0f;
    float whi = 0.0f;
};

struct CorePoint {
    float t = 0.0f;
    glm::vec3 bary{0.0f};
    float w = 0.0f;
    int face = -1;
};

struct CoreApi {
    const char* name = "";   // "fma", "no-fma" or "default"
    const char* flags = "";  // the compiler flags of the variant
    bool (*rayTriangle)(glm::vec3 o, glm::vec3 d, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3* hit) = nullptr;
    int (*rayBilinearPatch)(glm::vec3 o, glm::vec3 d, glm::vec3 p00, glm::vec3 p10, glm::vec3 p01, glm::vec3 p11,
                            glm::vec3* h0, glm::vec3* h1) = nullptr;
    bool (*prismSegment)(const CorePrism& p, glm::vec3 o, glm::vec3 d, CorePoint* entry, CorePoint* exit) = nullptr;
    void (*uvGradients)(const CorePrism& p, glm::vec3* gu, glm::vec3* gv) = nullptr;
    float (*slabTwist)(glm::vec3 a, glm::vec3 b, glm::vec3 na, glm::vec3 nb) = nullptr;
    // ppomMarch over a procedural height field (heightScale 1, offset 0, 64 x 64 texels).
    float (*march)(glm::vec2 uv0, float w0, glm::vec2 uv1, float w1, int* steps) = nullptr;
};

// Defined by core_variant.cpp under the name its build gives it (one per variant).
CoreApi numericsCore();
CoreApi numericsCoreFma();
CoreApi numericsCoreNoFma();

// ---- the double-precision reference ----------------------------------------------------------

using dvec2 = glm::dvec2;
using dvec3 = glm::dvec3;

struct RefTriangle {
    bool degenerate = false;  // zero area, or the ray parallel to the plane
    double t = 0.0;
    dvec3 bary{0.0};          // (b0, b1, b2), summing to 1
    double sinAngle = 0.0;    // |sin| of the angle between the ray and the plane
};
RefTriangle refRayTriangle(dvec3 o, dvec3 d, dvec3 p0, dvec3 p1, dvec3 p2);

struct RefPatchRoot {
    double t = 0.0, u = 0.0, v = 0.0;
    double sinAngle = 0.0;  // between the ray and the patch's tangent plane at the root
};
struct RefPatch {
    bool degenerate = false;  // the ray lies in the patch or the patch is a curve: roots are not isolated
    std::vector<RefPatchRoot> roots;  // every root with u, v in [-pad, 1 + pad], any t
};
// P(u, v) = mix(mix(p00, p10, u), mix(p01, p11, u), v), the core's convention.
RefPatch refRayPatch(dvec3 o, dvec3 d, dvec3 p00, dvec3 p10, dvec3 p01, dvec3 p11, double pad);

struct RefCrossing {
    double t = 0.0;
    int face = 0;  // 0 bottom, 1 top, 2 + k slab k (as the core)
    dvec3 bary{0.0};
    double w = 0.0;
    double sinAngle = 0.0;
};
struct RefSegment {
    bool hit = false;           // the ray has a segment ahead (t >= 0) in the prism
    bool originInside = false;  // entry is the origin itself
    double entry = 0.0, exit = 0.0;
    RefCrossing in, out;        // the crossings at entry and exit (in is meaningless when originInside)
    std::vector<RefCrossing> crossings;  // all, any t, sorted by t
    bool degenerate = false;    // a face with non-isolated roots (the ray lies in a face)
};
// First entry to last exit over the faces, as the core defines the segment; with
// `originMayBeInside` the parity of the crossings ahead decides whether the origin is inside.
RefSegment refPrismSegment(const CorePrism& p, dvec3 o, dvec3 d, bool originMayBeInside);

dvec3 refPrismPoint(const CorePrism& p, dvec3 bary, double w);
// Signed distance-like depth of X in the prism (inverse of P by Newton): positive inside, the
// smallest margin of a barycentric (times the altitude) or of w (times the direction's length).
// -1e300 when the inverse does not converge (far away).
double refPrismDepth(const CorePrism& p, dvec3 X);
inline dvec3 dv(glm::vec3 v) { return dvec3(v); }

// ---- cases and statistics ------------------------------------------------------------------

// Sorted samples of one error measure.
struct Dist {
    std::vector<double> samples;
    void add(double x) { samples.push_back(x); }
    double max() const;
    double p99() const;
    size_t count() const { return samples.size(); }
};

enum class Kind { Triangle, Patch, Prism, Watertight, Gradients, Twist };

struct CaseResult {
    std::string name;
    Kind kind = Kind::Prism;
    std::string what;            // one line: the distribution
    uint64_t rays = 0;           // queries (rays, or triangles for gradients, slabs for twist)
    uint64_t judged = 0;         // queries whose answer is unambiguous in double
    uint64_t misses = 0;         // judged: the reference hits, the core does not
    uint64_t falseHits = 0;      // judged: the core claims a point that is not on the ray
    uint64_t wrong = 0;          // judged: both hit, but the core's t is off by more than 1e-2 L
    uint64_t nonFinite = 0;      // NaN or infinity in the core's answer (any query)
    uint64_t gaps = 0;           // watertight: rays with a stretch of the shell no prism covers
    uint64_t doubleHits = 0;     // watertight: rays two prisms both claim more of than they overlap
    double worstGap = 0.0;       // watertight: deepest uncovered stretch inside its prism, units of L
    double worstOverlap = 0.0;   // watertight: furthest doubly claimed stretch outside a prism, units of L
    Dist tErr;      // |t_core - t_ref| / L (distance along a unit ray, in units of the feature size)
    Dist paramErr;  // |parameter error|: barycentrics, (u, v), w / height, or relative gradient error
    double floor = 0.0;  // 2^-24 * S / L: one float rounding of the largest coordinate, in units of L
};

struct CaseDef {
    std::string name;  // group/case, e.g. "patch/planar-trapezoid"
    Kind kind;
    std::string what;
    std::function<CaseResult(const CoreApi&)> run;
};

const std::vector<CaseDef>& allCases();
const char* kindName(Kind kind);

}  // namespace ppom_numerics
