// The walk (issue 11): a ray traced from the prism it first enters through its neighbours must
// find the hit that tracing every prism finds. Run on the CPU over the frame layer's own code
// (cpu_trace.h), pixel by pixel, so a disagreement names the pixel, the prisms and the faces. And
// a ray under a neighbour's surface at a pole fan's UV steps meets its wall (issue 21).
#include <algorithm>
#include <cstdio>

#include "cpu_trace.h"
#include "render_util.h"
#include "scenes.h"

using namespace ppom;

namespace {

struct WalkProbe {
    size_t pixels = 0, everyPrismHits = 0, walkHits = 0, differ = 0;
};

// A prism the ray crosses, and where it enters.
struct Crossing {
    uint32_t prism;
    core::PpomPoint entry;
};

// The prisms the ray crosses, by entry t.
std::vector<Crossing> crossedPrisms(glm::vec3 o, glm::vec3 d, size_t prismCount)
{
    std::vector<Crossing> out;
    for (uint32_t k = 0; k < prismCount; ++k) {
        core::PpomPoint entry, exit;
        if (core::ppomPrismSegment(core::ppomLoadPrism(k), o, d, entry, exit)) out.push_back({k, entry});
    }
    std::sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) { return a.entry.t < b.entry.t; });
    return out;
}

float hitDistance(const core::PpomTrace& r, glm::vec3 o, glm::vec3 d)
{
    glm::vec3 p = core::ppomPrismPoint(r.prism, glm::mix(r.entry.bary, r.exit.bary, r.s), glm::mix(r.entry.w, r.exit.w, r.s));
    return glm::dot(p - o, d);
}

void describe(glm::vec3 o, glm::vec3 d, const std::vector<Crossing>& crossed, size_t shown)
{
    core::PpomMarchParams m = core::ppomMarchParams(1.0f);
    for (size_t i = 0; i < std::min(crossed.size(), shown); ++i) {
        int steps = 0;
        uint32_t k = crossed[i].prism;
        core::PpomTrace r = core::ppomTraceOne(k, o, d, m, steps);
        std::printf("    prism %u: entry t %.5f face %d, exit t %.5f face %d, s %.4f, links %08x %08x %08x\n", k, r.entry.t,
                    r.entry.face, r.exit.t, r.exit.face, r.s, core::ppomNeighbor(k, 0), core::ppomNeighbor(k, 1),
                    core::ppomNeighbor(k, 2));
    }
}

// Whether the ray enters `prism` through a face the boundary hull rasterizes (ppom_hull.h): its
// top, a slab over an edge without a neighbour, or the exposed strip of a shared slab.
bool drawnEntry(const Crossing& c)
{
    if (c.entry.face == 1) return true;
    if (c.entry.face < 2) return false;
    uint32_t link = core::ppomNeighbor(c.prism, c.entry.face - 2);
    return link >= PPOM_NEIGHBOR_SENTINELS || c.entry.w >= core::ppomPrismRange(link >> 2).y;
}

// Every pixel of a size x size view: the nearest hit over every prism (each traced on its own, as
// the first version drew them) against the walk from each face the boundary hull rasterizes.
WalkProbe probe(const CookedScene& scene, const Camera& camera, const RenderSettings& s, int size, int verbose)
{
    const Primitive& p = scene.primitives[0];
    glm::mat4 toObject = glm::inverse(test::firstInstanceModel(scene, p));
    glm::vec3 o = glm::vec3(toObject * glm::vec4(glm::make_vec3(camera.eye), 1.0f));
    test::bindPrimitive(scene, p, s, o);
    core::PpomMarchParams m = core::ppomMarchParams(1.0f);
    float tolerance = 1e-3f * std::abs(scene.materials[size_t(p.material)].heightScale);
    WalkProbe w;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec3 d = glm::normalize(glm::vec3(toObject * glm::vec4(test::pixelRay(camera, size, x, y), 0.0f)));
            ++w.pixels;
            test::CpuHit every = test::traceBound(o, d, p.prismCount());
            w.everyPrismHits += every.hit;
            auto crossed = crossedPrisms(o, d, p.prismCount());
            bool hit = false;
            float t = 0.0f;
            for (const Crossing& c : crossed) {
                if (!drawnEntry(c)) continue;
                int steps = 0;
                core::PpomTrace walked = core::ppomTraceFromHull(o, d, c.prism, 0.0f, m, steps);
                if (!walked.inside || walked.s < 0.0f) continue;
                float tw = hitDistance(walked, o, d);
                if (!hit || tw < t) t = tw, hit = true;
            }
            w.walkHits += hit;
            bool differs = hit != every.hit || (hit && std::abs(t - every.t) > tolerance);
            w.differ += differs;
            if (differs && verbose-- > 0) {
                std::printf("  pixel %d,%d: every prism %s at t %.5f, the walk %s at t %.5f\n", x, y, every.hit ? "hits" : "misses",
                            every.t, hit ? "hits" : "misses", t);
                describe(o, d, crossed, 8);
            }
        }
    return w;
}

// On views that see no surface from behind (a ray through an open shell's back can meet a front
// face beyond, which every prism's slabs catch and the boundary does not: docs/renderer-notes.md),
// the walk and tracing every prism give the same hits at the same depths, pixel for pixel.
void expectSameHits(const char* sample, float yaw, float pitch, int size)
{
    CookedScene scene = test::loadSample(sample);
    ASSERT_FALSE(scene.primitives.empty());
    WalkProbe w = probe(scene, test::sampleCamera(scene, yaw, pitch), RenderSettings{}, size, 6);
    std::printf("%s: %zu pixels, every prism hits %zu, the walk %zu, %zu differ\n", sample, w.pixels, w.everyPrismHits, w.walkHits,
                w.differ);
    EXPECT_GT(w.everyPrismHits, w.pixels / 5);
    EXPECT_EQ(w.differ, 0u);
}

TEST(Walk, FindsWhatTracingEveryPrismFinds)
{
    expectSameHits("sphere.glb", 30, 20, 80);
    expectSameHits("cylinder.glb", 30, 20, 64);
    expectSameHits("cylinder.glb", 120, -10, 48);
}

// A hop's entry into the neighbour is the exit from the prism before, exactly (the same point,
// the shared slab's face): only the new exit is computed, and consecutive segments meet.
TEST(Walk, HopsEnterWhereThePreviousPrismLeft)
{
    CookedScene scene = test::loadSample("cylinder.glb");
    const Primitive& p = scene.primitives[0];
    Camera camera = test::sampleCamera(scene, 30, 20);
    glm::vec3 o = glm::make_vec3(camera.eye);
    test::bindPrimitive(scene, p, RenderSettings{}, o);
    core::PpomMarchParams m = core::ppomMarchParams(1.0f);
    m.heightScale = 0.0f;  // a flat surface far below: every ray walks until it leaves the shell
    m.heightOffset = -1e3f;
    size_t hops = 0, exact = 0;
    const int size = 48;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec3 d = test::pixelRay(camera, size, x, y);
            auto crossed = crossedPrisms(o, d, p.prismCount());
            if (crossed.empty()) continue;
            int steps = 0;
            uint32_t current = crossed.front().prism;
            core::PpomTrace r = core::ppomTraceOne(current, o, d, m, steps);
            for (int i = 0; i < 64 && r.inside && r.exit.face >= 2; ++i) {
                uint32_t link = core::ppomNeighbor(current, r.exit.face - 2);
                if (link >= PPOM_NEIGHBOR_SENTINELS) break;
                core::PpomHop hop = core::ppomNoHop();
                int k = r.exit.face - 2, k1 = (k + 1) % 3;
                hop.toEdge = int(link & 3u), hop.t = r.exit.t, hop.w = r.exit.w;
                hop.along = r.exit.bary[k1] / (r.exit.bary[k] + r.exit.bary[k1]);
                hop.from1 = r.prism.v[k1];
                core::PpomTrace next = core::ppomTraceEntering(link >> 2, o, d, hop, false, m, steps);
                if (!next.inside) break;
                // Where the ray passes above (or below) the neighbour's part of the slab, it leaves
                // the shell and the neighbour's own faces decide (the re-entry through its top).
                if (r.exit.w >= next.prism.wlo && r.exit.w <= next.prism.whi) {
                    ++hops;
                    exact += next.entry.t == r.exit.t && next.entry.face == 2 + int(link & 3u);
                }
                current = link >> 2;
                r = next;
            }
        }
    std::printf("%zu hops onto the neighbour's part of the slab, %zu entering exactly where the previous prism left\n", hops, exact);
    EXPECT_GT(hops, 500u);
    EXPECT_EQ(exact, hops);
}

// The probe sees a walk that stops short: without hops, rays that cross a shared slab above the
// surface lose their hit.
TEST(Walk, WithoutHopsTheProbeSeesMissingHits)
{
    CookedScene scene = test::loadSample("cylinder.glb");
    RenderSettings noHops;
    noHops.neighborTraversal = 0;
    WalkProbe w = probe(scene, test::sampleCamera(scene, 30, 20), noHops, 48, 0);
    EXPECT_GT(w.differ, w.everyPrismHits / 20);
}

// The step map of tests/cli/asset_cases.py: eight steps of 25/255 along u and v, so the map
// jumps by seven steps at u = 0/1.
samples::Height stepMap()
{
    samples::Height h;
    h.width = h.height = 64;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) h.texels.push_back(uint16_t(257 * (40 + 25 * ((x * 8 / 64 + y * 8 / 64) % 8))));
    return h;
}

// Regression (issue 21, the seam next to a pole): a UV sphere's fan corners at a pole carry one u
// per slice, so two pole prisms sample the map along their shared edge at different u and the
// surface steps there (most at the u = 0/1 seam). A ray that left one prism below the neighbour's
// height range was lost and the background showed through next to the pole (3 pixels in each of
// these views, 256x256); it meets the neighbour's surface at the shared slab. Every pixel within
// 16 of the pole's must find the near surface (t < 1.5; the far side is beyond 2.5).
TEST(Walk, RaysUnderANeighboursSurfaceAtAPoleFanMeetItsWall)
{
    test::TempDir dir;
    test::Scene poles{"pole-steps", 1.0, [] { return samples::uvSphere(44, 22, 1.0f); }, stepMap, 0.08, -0.04, true, {}};
    LoadResult loaded = loadCookedScene(test::cookScene(poles, dir));
    ASSERT_TRUE(loaded.ok) << loaded.error;
    const CookedScene& scene = loaded.scene;
    const Primitive& p = scene.primitives[0];
    struct Look {
        glm::vec3 eye, target;
    };
    for (const Look& look : {Look{{0.3f, 1.8f, -0.4f}, {0, 1, 0}}, Look{{-0.3f, -1.8f, -0.4f}, {0, -1, 0}}}) {
        Camera camera;
        for (int i = 0; i < 3; ++i) camera.eye[i] = look.eye[i], camera.target[i] = look.target[i];
        test::bindPrimitive(scene, p, RenderSettings{}, look.eye);
        core::PpomMarchParams m = core::ppomMarchParams(1.0f);
        const int size = 256;
        size_t pixels = 0, holes = 0;
        for (int y = size / 2 - 16; y < size / 2 + 16; ++y)
            for (int x = size / 2 - 16; x < size / 2 + 16; ++x) {
                glm::vec3 d = test::pixelRay(camera, size, x, y);
                bool near = false;
                for (const Crossing& c : crossedPrisms(look.eye, d, p.prismCount())) {
                    if (!drawnEntry(c)) continue;
                    int steps = 0;
                    core::PpomTrace walked = core::ppomTraceFromHull(look.eye, d, c.prism, 0.0f, m, steps);
                    near = near || (walked.inside && walked.s >= 0.0f && hitDistance(walked, look.eye, d) < 1.5f);
                }
                ++pixels;
                if (!near) {
                    ++holes;
                    std::printf("  eye %.1f,%.1f,%.1f: pixel %d,%d misses the near surface\n", look.eye.x, look.eye.y, look.eye.z, x, y);
                }
            }
        EXPECT_EQ(holes, 0u) << "of " << pixels << " pixels around the pole";
    }
}

}  // namespace
