// The rasterizer and the exact ray test round differently at shared edges: a pixel whose ray
// meets the boundary hull on an edge between two prisms' faces may be rasterized on either side.
// Whichever prism the fragment gets, the walk from it must find the same hit. Checked on the CPU
// over the hull and fragment code itself (ppom_hull.h, ppom_fragment.h).
#include <cstdio>

#include <ppom_hull.h>

#include "cpu_trace.h"
#include "render_util.h"

using namespace ppom;

namespace {

// Outward normal of hull triangle `face` of `prism` (ppom_hull.h's winding), unnormalized.
glm::vec3 hullFaceNormal(uint32_t prism, int face)
{
    uint32_t unused;
    glm::vec3 c[3];
    for (int k = 0; k < 3; ++k) c[k] = core::ppomHullVertex(int(prism) * 24 + face * 3 + k, unused);
    return glm::cross(c[1] - c[0], c[2] - c[0]);
}

struct Hit {
    bool hit = false;
    float t = 0.0f;
};

Hit walkFrom(uint32_t prism, glm::vec3 o, glm::vec3 d)
{
    int steps = 0;
    core::PpomTrace r = core::ppomTraceFromHull(o, d, prism, core::ppomMarchParams(1.0f), steps);
    if (!r.inside || r.s < 0.0f) return {};
    glm::vec3 at = core::ppomPrismPoint(r.prism, glm::mix(r.entry.bary, r.exit.bary, r.s), glm::mix(r.entry.w, r.exit.w, r.s));
    return {true, glm::dot(at - o, d)};
}

struct EdgeChoiceProbe {
    size_t contested = 0, disagree = 0;
};

// Rays from the camera through points of every edge where two prisms' drawn faces meet: the lower
// prism's top edge, which is the bottom edge of the higher one's exposed strip (or its top edge,
// where both tops lie at one height). Where both faces face the camera, the rasterizer may give a
// pixel on that edge to either prism: the walks from the two must agree.
EdgeChoiceProbe probeEdgeChoices(const CookedScene& scene, const Camera& camera)
{
    const Primitive& p = scene.primitives[0];
    glm::vec3 o = glm::make_vec3(camera.eye);
    test::bindPrimitive(scene, p, RenderSettings{}, o);
    float tolerance = 1e-3f * std::abs(scene.materials[size_t(p.material)].heightScale);
    EdgeChoiceProbe probe;
    for (uint32_t b = 0; b < p.prismCount(); ++b) {
        core::PpomPrism pb = core::ppomLoadPrism(b);
        for (int k = 0; k < 3; ++k) {
            uint32_t link = core::ppomNeighbor(b, k);
            if (link >= PPOM_NEIGHBOR_SENTINELS) continue;
            uint32_t a = link >> 2;
            float hA = core::ppomPrismRange(a).y;
            if (hA > pb.whi || (hA == pb.whi && a > b)) continue;  // the higher prism (one of a tie) draws it
            glm::vec3 nA = hullFaceNormal(a, 1), nB = hA == pb.whi ? hullFaceNormal(b, 1) : hullFaceNormal(b, 2 + 2 * k);
            int k1 = (k + 1) % 3;
            for (int step = 1; step < 8; ++step) {
                float s = float(step) / 8.0f;
                glm::vec3 point = glm::mix(pb.v[k] + hA * pb.n[k], pb.v[k1] + hA * pb.n[k1], s);
                glm::vec3 d = glm::normalize(point - o);
                if (glm::dot(nA, d) >= 0.0f || glm::dot(nB, d) >= 0.0f) continue;  // one of them is culled
                ++probe.contested;
                Hit fromA = walkFrom(a, o, d), fromB = walkFrom(b, o, d);
                bool differs = fromA.hit != fromB.hit || (fromA.hit && std::abs(fromA.t - fromB.t) > tolerance);
                probe.disagree += differs;
                if (differs && probe.disagree <= 3)
                    std::printf("  edge %d of prism %u against prism %u at %.3f: %s / %s\n", k, b, a, s, fromB.hit ? "hit" : "miss",
                                fromA.hit ? "hit" : "miss");
            }
        }
    }
    return probe;
}

TEST(Watertight, TheRasterizersChoiceAtAnEdgeDoesNotChangeTheHit)
{
    for (const char* file : {"sphere.glb", "textured.glb"}) {
        CookedScene scene = test::loadSample(file);
        EdgeChoiceProbe total;
        for (int view = 0; view < 4; ++view) {
            EdgeChoiceProbe p = probeEdgeChoices(scene, test::sampleCamera(scene, 7.0f + 90.0f * float(view), view % 2 ? 10.0f : 40.0f));
            total.contested += p.contested;
            total.disagree += p.disagree;
        }
        std::printf("%s: %zu contested pixels, %zu where the walks disagree\n", file, total.contested, total.disagree);
        EXPECT_GT(total.contested, 1000u);
        EXPECT_EQ(total.disagree, 0u);
    }
}

}  // namespace

