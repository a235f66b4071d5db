// test_numerics.cpp - the shared core in float against the double reference over the hard cases
// of DESIGN section 4 (tests/numerics/cases.cpp), built twice: with FMA contraction
// (ppom_numerics_tests) and without (ppom_numerics_tests_nofma).
//
// What is asserted, per case:
//  - the contract: no NaN or infinity; among the judged queries (those whose answer does not
//    depend on rounding, see cases.cpp) no miss, no false hit, no t error beyond 1e-2 L and
//    rounding; for the cooked shells no gap and no double hit. The one exception, a stated rate
//    bound with its reason, is the folded prism (kFoldLine), which the cooker never emits.
//  - regression bounds on the error distribution: p99 and max of the t error (units of L) and of
//    the parameter error, at about 4x the worst figure measured over both builds.
//  - enough judged queries for the case to measure something.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "numerics.h"

using namespace ppom_numerics;

namespace {

// A folded prism (directions meeting inside the height range) is no solid: its slabs cross
// themselves, and a ray through a fold line meets two sheets at one point. The cooker never emits
// one (cooker/shell.cpp clamps the range to 90 % of the fold height); the core keeps its answer sane.
const char* const kFoldLine = "ray through a fold line of a folded prism (two sheets at one point)";

struct Expect {
    uint64_t minJudged;
    double tP99, tMax, pP99, pMax;  // regression bounds (0: nothing to measure; < 0: not asserted)
    // Non-contract rate bounds (cases below the float grid), fractions; < 0: the contract (0).
    double gapRate = -1.0, doubleRate = -1.0;
    // A non-contract bound on the wrong rate (fraction) and why; < 0: the contract (0).
    double wrongRate = -1.0;
    const char* wrongWhy = nullptr;
};

const std::map<std::string, Expect>& expectations()
{
    static const std::map<std::string, Expect> e = {
        // ray / triangle
        {"triangle/regular", {7999, 4e-05, 9e-03, 5e-05, 3e-03}},
        {"triangle/grazing", {7819, 8e-03, 2e-02, 8e-03, 2e-02}},
        {"triangle/sliver-1e-3", {7180, 2e-02, 2e+00, 3e-02, 6e-01}},
        // Below float resolution (the triangle is ~3 roundings wide): nearly nothing is judged.
        {"triangle/sliver-1e-6", {0, 4e+00, 4e+01, 4e+00, 1e+02}},
        {"triangle/zero-area", {8000, 0, 0, 0, 0}},
        {"triangle/tiny-1e-4", {7996, 5e-05, 3e-03, 5e-05, 2e-03}},
        {"triangle/large-1e6", {7997, 4e-05, 9e-04, 4e-05, 1e-03}},
        {"triangle/far-1e4", {6069, 3e-02, 5e-01, 4e-02, 5e-01}},
        {"triangle/far-1e6", {6005, 4e-02, 8e-01, 5e-02, 6e-01}},
        // ray / bilinear patch
        {"patch/planar-trapezoid", {7986, 2e-04, 6e-02, 4e-04, 2e-01}},
        {"patch/parallelogram", {7989, 2e-04, 8e-03, 3e-04, 2e-02}},
        {"patch/nearly-planar", {7995, 2e-04, 3e-02, 4e-04, 2e-01}},
        {"patch/twisted", {7919, 2e-04, 9e-03, 2e-04, 9e-03}},
        {"patch/parallel-to-ruling", {7936, 3e-03, 2e-01, 3e-03, 2e-01}},
        {"patch/parallel-off-plane", {8000, 0, 0, 0, 0}},
        {"patch/tangent", {3926, 2e-02, 2e-01, 2e-02, 9e-02}},
        {"patch/near-tangent", {6502, 4e-04, 8e-03, 3e-04, 8e-03}},
        {"patch/start-on-slab", {7902, 5e-05, 2e-02, 4e-05, 2e-02}},
        {"patch/roots-at-edges", {4232, 2e-04, 2e-01, 2e-04, 7e-02}},
        {"patch/roots-at-edges-planar", {4228, 4e-05, 1e-02, 6e-05, 3e-02}},
        {"patch/zero-height", {7997, 0, 0, 0, 0}},
        {"patch/zero-direction-corner", {5554, 2e-04, 2e-02, 6e-04, 2e-01}},
        {"patch/tiny-1e-4", {7920, 2e-04, 2e-01, 3e-04, 2e-01}},
        {"patch/huge-height", {4274, 5e-01, 5e+01, 5e-04, 2e-01}},
        {"patch/huge-height-twisted", {4259, 4e-01, 2e+01, 4e-03, 2e-01}},
        {"patch/far-1e4", {6539, 6e-03, 4e-02, 8e-03, 5e-02}},
        {"patch/far-1e6", {6539, 6e-03, 5e-02, 8e-03, 7e-02}},
        {"patch/far-1e6-planar", {6585, 5e-03, 5e-02, 2e-02, 2e-01}},
        // the prism's segment
        {"prism/sphere", {6399, 2e-05, 2e-04, 3e-05, 8e-04}},
        {"prism/sphere-along-directions", {5604, 2e-06, 3e-06, 2e-06, 2e-06}},
        {"prism/cylinder", {6400, 1e-05, 2e-04, 3e-05, 6e-04}},
        {"prism/cylinder-along-directions", {5597, 2e-06, 3e-06, 2e-06, 3e-06}},
        {"prism/nearly-planar", {6020, 3e-06, 2e-05, 4e-06, 5e-05}},
        {"prism/twisted", {6003, 4e-06, 4e-05, 3e-06, 1.5e-04}},
        {"prism/grazing", {6399, 3e-05, 5e-03, 3e-05, 5e-03}},
        {"prism/start-on-slab", {3261, 1e-05, 4e+00, 2e-05, 4e+00}},
        // The origin's (b, w) against P(b, w) = o, in units of L: the parameter column.
        {"prism/origin-inside", {6400, -1, -1, 1e-05, 1e-04}},
        {"prism/zero-height", {6392, 6e-04, 2e-03, 5e-04, 2e-03}},
        // A folded prism's (b, w) is not unique: only its t is compared.
        // t max: an unjudged ray through a fold line (measured 0.65 L).
        {"prism/folded", {6348, 2e-04, 3e+00, -1, -1, -1, -1, 5e-4, kFoldLine}},
        {"prism/inverted", {6400, 3e-05, 5e-04, 3e-05, 3e-04}},
        {"prism/non-unit-directions", {6400, 7e-05, 9e-04, 5e-05, 8e-04}},
        {"prism/zero-direction", {6400, 3e-05, 8e-04, 5e-05, 2e-03}},
        {"prism/zero-area", {6400, 2e-04, 2e-02, 2e-04, 8e-03}},
        // t max: an unjudged ray within rounding of the sliver's edges (measured 0.073 L).
        {"prism/sliver", {6161, 9e-05, 3e-01, 2e-04, 5e-01}},
        {"prism/tiny-1e-4", {6399, 3e-05, 3e-04, 3e-05, 6e-04}},
        {"prism/large-1e6", {6400, 2e-05, 2e-04, 4e-05, 5e-04}},
        // Far from the origin the face tests work relative to the prism's first corner: as at the origin.
        {"prism/far-1e4", {5716, 4e-06, 3e-04, 6e-06, 2e-04}},
        {"prism/far-1e6", {5699, 5e-06, 1e-04, 6e-06, 2e-04}},
        // Height 0.1 at 1e6, where floats are 0.0625 apart: the prism's own corners are exact.
        {"prism/far-1e6-unit", {2165, 5e-06, 7e-05, 1e-05, 5e-05}},
        {"prism/huge-height", {4312, 5e-01, 6e+01, 4e-04, 9e-03}},
        {"prism/huge-height-twisted", {4280, 4e-01, 7e+00, 2e-03, 5e-02}},
        // uv gradients (relative error)
        {"gradients/regular", {3200, 0, 0, 2e-06, 3e-06}},
        {"gradients/sliver-1e-2", {3200, 0, 0, 4e-03, 8e-03}},
        {"gradients/sliver-1e-3", {3200, 0, 0, 2e-04, 3e-04}},
        {"gradients/sliver-1e-4", {3200, 0, 0, 2e-03, 2e-03}},
        {"gradients/far-1e4", {3200, 0, 0, 9e-07, 2e-06}},
        {"gradients/zero-area-uv", {3200, 0, 0, 2e-06, 2e-06}},
        {"gradients/zero-area", {3200, 0, 0, 0, 0}},
        // slab twist: bit-identical on both sides of an edge, sign right where it is clear
        {"twist/random", {16000, 0, 0, 7e-06, 6e-04}},
        {"twist/nearly-planar-far", {16000, 0, 0, 6e-07, 8e-07}},
        // watertightness (t error p99 only: the max is a ray through a vertex, where the reference's
        // own segment is a point and either neighbour may take it)
        {"watertight/sphere", {20000, 2e-04, -1, -1, -1}},
        {"watertight/cylinder", {15000, 2e-04, -1, -1, -1}},
        {"watertight/plane-twisted", {12000, 2e-04, -1, -1, -1}},
        {"watertight/cube", {4600, 4e-05, -1, -1, -1}},
        {"watertight/sphere-grazing", {15000, 4e-04, -1, -1, -1}},
        // 1e4 from the origin (edges of 0.45, float grid 2e-3 L): closed since the face tests
        // work relative to each prism's first corner (was 2.5 % gaps).
        {"watertight/sphere-far-1e4", {20000, 5e-02, -1, -1, -1}},
    };
    return e;
}

std::string rateText(uint64_t n, uint64_t of)
{
    std::ostringstream s;
    s << n;
    if (of > 0) s << " (" << 100.0 * double(n) / double(of) << " %)";
    return s.str();
}

std::string figures(const CaseResult& r)
{
    std::ostringstream s;
    s << "queries " << r.rays << ", judged " << r.judged << ": misses " << rateText(r.misses, r.judged) << ", false hits "
      << rateText(r.falseHits, r.judged) << ", wrong " << rateText(r.wrong, r.judged);
    if (r.kind == Kind::Watertight)
        s << ", gaps " << rateText(r.gaps, r.rays) << " (deepest " << r.worstGap << " L), double hits "
          << rateText(r.doubleHits, r.rays) << " (furthest " << r.worstOverlap << " L)";
    if (r.tErr.count()) s << "; t err p99 " << r.tErr.p99() << " max " << r.tErr.max();
    if (r.paramErr.count()) s << "; param err p99 " << r.paramErr.p99() << " max " << r.paramErr.max();
    return s.str();
}

std::string testName(const std::string& caseName)
{
    std::string s;
    for (char c : caseName) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return s;
}

class NumericsCase : public ::testing::TestWithParam<size_t> {};

TEST_P(NumericsCase, AgainstDoubleReference)
{
    const CaseDef& def = allCases()[GetParam()];
    auto it = expectations().find(def.name);
    ASSERT_NE(it, expectations().end()) << def.name << " has no expectation";
    const Expect& e = it->second;
    CaseResult r = def.run(numericsCore());
    r.kind = def.kind;
    std::printf("[%s] %s: %s\n", numericsCore().name, def.name.c_str(), figures(r).c_str());

    EXPECT_EQ(r.nonFinite, 0u) << "NaN or infinity; " << figures(r);
    EXPECT_GE(r.judged, e.minJudged) << "the case judged too few queries to measure anything";

    bool shell = def.kind == Kind::Watertight;
    bool wrongBounded = e.wrongRate >= 0;
    EXPECT_EQ(r.misses, 0u) << figures(r);
    EXPECT_EQ(r.falseHits, 0u) << figures(r);
    if (wrongBounded) {
        EXPECT_LE(double(r.wrong), e.wrongRate * double(r.judged)) << e.wrongWhy << "; " << figures(r);
    } else {
        EXPECT_EQ(r.wrong, 0u) << figures(r);
    }
    if (shell) {
        if (e.gapRate < 0) {
            EXPECT_EQ(r.gaps, 0u) << figures(r);
            EXPECT_EQ(r.doubleHits, 0u) << figures(r);
        } else {
            EXPECT_LE(double(r.gaps), e.gapRate * double(r.rays)) << figures(r);
            EXPECT_LE(double(r.doubleHits), e.doubleRate * double(r.rays)) << figures(r);
        }
    }
    auto bound = [&](const Dist& d, double p99, double max, const char* what) {
        if (d.count() == 0) return;
        if (p99 >= 0) {
            EXPECT_LE(d.p99(), p99) << what << " p99; " << figures(r);
        }
        if (max >= 0) {
            EXPECT_LE(d.max(), max) << what << " max; " << figures(r);
        }
    };
    bound(r.tErr, e.tP99, e.tMax, "t error");
    bound(r.paramErr, e.pP99, e.pMax, "parameter error");
}

INSTANTIATE_TEST_SUITE_P(Cases, NumericsCase, ::testing::Range<size_t>(0, allCases().size()),
                         [](const ::testing::TestParamInfo<size_t>& param) { return testName(allCases()[param.param].name); });

TEST(Numerics, EveryExpectationHasACase)
{
    for (const auto& [name, e] : expectations()) {
        bool found = false;
        for (const CaseDef& c : allCases()) found |= c.name == name;
        EXPECT_TRUE(found) << name;
    }
}

TEST(Numerics, VariantIsTheOneBuilt)
{
    CoreApi api = numericsCore();
    std::printf("core variant: %s (%s)\n", api.name, api.flags);
#if PPOM_NUMERICS_VARIANT == 1
    EXPECT_STREQ(api.name, "fma");
#elif PPOM_NUMERICS_VARIANT == 2
    EXPECT_STREQ(api.name, "no-fma");
#endif
}

// ---- the reference itself, on answers known in closed form ----------------------------------

TEST(Reference, TriangleBarycentricsAndT)
{
    RefTriangle r = refRayTriangle({0.2, 0.3, 5.0}, {0, 0, -1}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1});
    ASSERT_FALSE(r.degenerate);
    EXPECT_NEAR(r.t, 4.0, 1e-15);
    EXPECT_NEAR(r.bary.x, 0.5, 1e-15);
    EXPECT_NEAR(r.bary.y, 0.2, 1e-15);
    EXPECT_NEAR(r.bary.z, 0.3, 1e-15);
    EXPECT_TRUE(refRayTriangle({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {1, 0, 1}, {2, 0, 1}).degenerate);
}

TEST(Reference, PatchRootsOfAHyperbolicParaboloid)
{
    // P(u, v) = (u, v, u v): the line x = y = s, z = c meets it where s^2 = c, at u = v = +-sqrt(c).
    dvec3 p00(0, 0, 0), p10(1, 0, 0), p01(0, 1, 0), p11(1, 1, 1);
    RefPatch r = refRayPatch({-1, -1, 0.25}, {1, 1, 0}, p00, p10, p01, p11, 0.0);
    ASSERT_FALSE(r.degenerate);
    ASSERT_EQ(r.roots.size(), 1u);  // u = -0.5 is outside
    EXPECT_NEAR(r.roots[0].u, 0.5, 1e-12);
    EXPECT_NEAR(r.roots[0].v, 0.5, 1e-12);
    EXPECT_NEAR(r.roots[0].t, 1.5, 1e-12);
    // A line of the patch's plane family hitting twice: z = 0.16 along x = y through the square,
    // extended to negative parameters.
    RefPatch two = refRayPatch({-1, -1, 0.16}, {1, 1, 0}, p00, p10, p01, p11, 1.0);
    ASSERT_EQ(two.roots.size(), 2u);
    EXPECT_NEAR(two.roots[0].u, -0.4, 1e-12);
    EXPECT_NEAR(two.roots[1].u, 0.4, 1e-12);
    // Tangent: the line x = s, y = 0.5, z = 0.5 s lies in the tangent plane at (0.5, 0.5) only if
    // it lies in the surface (z = u v = 0.5 u): a ruling, not isolated roots.
    RefPatch ruling = refRayPatch({-1, 0.5, -0.5}, {1, 0, 0.5}, p00, p10, p01, p11, 0.0);
    EXPECT_TRUE(ruling.degenerate);
}

TEST(Reference, PrismSegmentOfAStraightPrism)
{
    CorePrism p;
    p.v[0] = {0, 0, 0};
    p.v[1] = {1, 0, 0};
    p.v[2] = {0, 1, 0};
    for (auto& n : p.n) n = {0, 0, 1};
    p.wlo = -0.5f;
    p.whi = 0.5f;
    // Along x through the prism at y = 0.25, z = 0: enters at x = 0 (slab 2), leaves at x = 0.75 (slab 1).
    RefSegment s = refPrismSegment(p, {-1, 0.25, 0}, {1, 0, 0}, false);
    ASSERT_TRUE(s.hit);
    EXPECT_NEAR(s.entry, 1.0, 1e-12);
    EXPECT_NEAR(s.exit, 1.75, 1e-12);
    EXPECT_EQ(s.in.face, 4);
    EXPECT_EQ(s.out.face, 3);
    // Down z: top cap to bottom cap.
    RefSegment z = refPrismSegment(p, {0.2, 0.2, 2}, {0, 0, -1}, false);
    ASSERT_TRUE(z.hit);
    EXPECT_NEAR(z.entry, 1.5, 1e-12);
    EXPECT_NEAR(z.exit, 2.5, 1e-12);
    // From inside.
    RefSegment in = refPrismSegment(p, {0.2, 0.2, 0}, {0, 0, -1}, true);
    ASSERT_TRUE(in.hit);
    EXPECT_TRUE(in.originInside);
    EXPECT_EQ(in.entry, 0.0);
    EXPECT_NEAR(in.exit, 0.5, 1e-12);
    // Depth: inside by 0.2 (nearest the cap at -0.5 is 0.5 away, the slab y = 0 0.2 away).
    EXPECT_NEAR(refPrismDepth(p, {0.3, 0.2, 0}), 0.2, 1e-12);
    EXPECT_LT(refPrismDepth(p, {0.3, 0.2, 0.6}), 0.0);
}

}  // namespace
