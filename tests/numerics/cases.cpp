// cases.cpp - the hard cases of DESIGN section 4 as seeded distributions, each compared query by
// query with the double reference (how a query is judged: case_kit.h).
#include "case_kit.h"

namespace ppom_numerics {
namespace {

using namespace kit;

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
