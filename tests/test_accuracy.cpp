// Prism POM against the ground truth (the displaced micro-mesh, ppom-reference's renderer) on the
// accuracy scenes: per scene and view, bounds on coverage mismatch, depth error and colour, and
// prism POM's coverage mismatch far below classic POM's on every curved scene. Also the
// reference's own convergence: halving the micro-triangles changes it far less than the bounds.
#include <array>
#include <cstring>
#include <map>

#include "compare.h"
#include "cpu_trace.h"
#include "micromesh.h"
#include "render_util.h"
#include "scenes.h"

using namespace ppom;

namespace {

compare::Render toRender(const test::Image& image, const Camera& camera)
{
    return {image.width, image.height, image.rgba, test::viewDepthOf(image, camera)};
}

struct Bounds {
    double mismatchPerSilhouette, depthP95, minPsnr;
};

// Stated per scene: the measured values (docs/accuracy.md) with headroom of about 1.5 to 2,
// never loosened to pass. Each is at least three times the reference's own convergence error.
Bounds boundsFor(const std::string& scene)
{
    // Grazing over the pole: the truth tears along the pole fan's edges, whose two triangles map
    // one edge to two UV paths; ppom's welded shell shows a surface there (docs/accuracy.md).
    if (scene == "sphere-bricks") return {0.20, 0.02, 30.0};
    if (scene == "cylinder-thin") return {0.01, 0.01, 40.0};  // one-texel ridges: sub-pixel at 256^2
    if (scene == "torus-noise") return {0.01, 0.004, 48.0};
    if (scene == "cube-checker") return {0.01, 0.008, 44.0};
    if (scene == "plane-noise-grazing") return {0.01, 0.003, 42.0};
    if (scene == "lowpoly-sphere-tall") return {0.05, 0.05, 30.0};
    ADD_FAILURE() << "no bounds for " << scene;
    return {0, 0, 0};
}

// "Far below" classic POM: at least 10x fewer mismatched pixels on every curved scene (measured
// 19x to 3426x, docs/accuracy.md).
constexpr size_t kPomMismatchFactor = 10;

// On both backends, with the same bounds: the reference drawn by the API under test too.
class AccuracyOnApi : public ::testing::TestWithParam<test::Api> {};

TEST_P(AccuracyOnApi, PrismPomAgainstTheDisplacedSurface)
{
    const test::Api api = GetParam();
    if (api == test::Api::Vulkan) {
        PPOM_SKIP_WITHOUT_VULKAN();
    }
    test::TempDir dir;
    for (const test::Scene& scene : test::accuracyScenes()) {
        LoadResult loaded = loadCookedScene(test::cookScene(scene, dir));
        ASSERT_TRUE(loaded.ok) << loaded.error;
        CookedScene micro = reference::displacedMicroMesh(loaded.scene, {scene.referenceTexelsPerEdge, 512});
        Bounds bounds = boundsFor(scene.name);
        for (const test::View& view : scene.views) {
            Camera camera = test::sampleCamera(loaded.scene, view.yaw, view.pitch, view.distance);
            RenderSettings base, prism, pom;
            base.method = Method::Base;
            pom.method = Method::Pom;
            compare::Render ref = toRender(test::render(micro, camera, base, 256, api), camera);
            compare::Metrics p =
                compare::compareRenders(ref, toRender(test::render(loaded.scene, camera, prism, 256, api), camera), scene.scale);
            compare::Metrics c =
                compare::compareRenders(ref, toRender(test::render(loaded.scene, camera, pom, 256, api), camera), scene.scale);
            std::printf("%-6s %-20s %-8s ppom: mismatch %5zu (%.3f/silhouette px) depth mean %.4f p95 %.4f PSNR %5.2f | "
                        "pom: mismatch %5zu (%.3f) depth p95 %.4f PSNR %5.2f\n",
                        test::apiName(api), scene.name, view.name, p.coverageMismatch, p.mismatchPerSilhouette, p.depthMean, p.depthP95, p.psnr,
                        c.coverageMismatch, c.mismatchPerSilhouette, c.depthP95, c.psnr);
            SCOPED_TRACE(std::string(scene.name) + " " + view.name);
            EXPECT_GT(ref.rgba.size(), 0u);
            EXPECT_LE(p.mismatchPerSilhouette, bounds.mismatchPerSilhouette);
            EXPECT_LE(p.depthP95, bounds.depthP95);
            EXPECT_GE(p.psnr, bounds.minPsnr);
            if (scene.curved) {
                EXPECT_GE(c.coverageMismatch, kPomMismatchFactor * std::max<size_t>(p.coverageMismatch, 1));
            }
        }
    }
}

#ifdef PPOM_HAVE_VULKAN
INSTANTIATE_TEST_SUITE_P(Accuracy, AccuracyOnApi, ::testing::Values(test::Api::Gl, test::Api::Vulkan),
                         [](const ::testing::TestParamInfo<test::Api>& api) { return std::string(test::apiName(api.param)); });
#else
INSTANTIATE_TEST_SUITE_P(Accuracy, AccuracyOnApi, ::testing::Values(test::Api::Gl),
                         [](const ::testing::TestParamInfo<test::Api>& api) { return std::string(test::apiName(api.param)); });
#endif

TEST(Accuracy, ReferenceConvergesFarBelowTheBounds)
{
    // Halving the micro-triangles must change the reference by at most a third of each bound.
    test::TempDir dir;
    for (const test::Scene& scene : test::accuracyScenes()) {
        LoadResult loaded = loadCookedScene(test::cookScene(scene, dir));
        ASSERT_TRUE(loaded.ok) << loaded.error;
        const test::View& view = scene.views[1 % scene.views.size()];
        Camera camera = test::sampleCamera(loaded.scene, view.yaw, view.pitch, view.distance);
        RenderSettings base;
        base.method = Method::Base;
        size_t coarseTriangles = 0, fineTriangles = 0;
        CookedScene coarse = reference::displacedMicroMesh(loaded.scene, {scene.referenceTexelsPerEdge, 1024}, &coarseTriangles);
        CookedScene fine = reference::displacedMicroMesh(loaded.scene, {scene.referenceTexelsPerEdge / 2, 1024}, &fineTriangles);
        compare::Metrics m = compare::compareRenders(toRender(test::render(fine, camera, base), camera),
                                                     toRender(test::render(coarse, camera, base), camera), scene.scale);
        std::printf("reference %-20s %zu -> %zu micro-triangles: mismatch %zu (%.4f/silhouette px), depth p95 %.5f, PSNR %.2f\n",
                    scene.name, coarseTriangles, fineTriangles, m.coverageMismatch, m.mismatchPerSilhouette, m.depthP95, m.psnr);
        // How much of prism POM's mismatch against the reference is the reference's own: the same
        // view against both.
        compare::Render prism = toRender(test::render(loaded.scene, camera, RenderSettings{}), camera);
        compare::Metrics toCoarse = compare::compareRenders(toRender(test::render(coarse, camera, base), camera), prism, scene.scale);
        compare::Metrics toFine = compare::compareRenders(toRender(test::render(fine, camera, base), camera), prism, scene.scale);
        std::printf("reference %-20s ppom %s against it: mismatch %.4f/silhouette px, PSNR %.2f; against the finer: %.4f, PSNR %.2f\n",
                    scene.name, view.name, toCoarse.mismatchPerSilhouette, toCoarse.psnr, toFine.mismatchPerSilhouette, toFine.psnr);
        SCOPED_TRACE(scene.name);
        EXPECT_GT(fineTriangles, 3 * coarseTriangles);
        const Bounds bounds = boundsFor(scene.name);
        EXPECT_LE(m.mismatchPerSilhouette, bounds.mismatchPerSilhouette / 3);
        EXPECT_LE(m.depthP95, bounds.depthP95 / 3);
    }
}

}  // namespace

namespace {

// Issue 5's hard cases end to end: the numerics suite's worst case that a renderer meets in
// practice, geometry far from the origin, rendered and compared with the ground truth. The bound
// states what the current core reaches there (docs/accuracy.md), so a regression shows.
TEST(Accuracy, FarFromTheOriginEndToEnd)
{
    test::TempDir dir;
    for (float offset : {1e3f, 1e4f}) {
        test::Scene scene = test::accuracyScenes()[0];  // sphere-bricks
        scene.mesh = [offset] {
            samples::Mesh m = samples::uvSphere(25, 11, 1.0f);
            for (auto& p : m.positions) p += glm::vec3(offset, 0.0f, 0.0f);
            return m;
        };
        LoadResult loaded = loadCookedScene(test::cookScene(scene, dir));
        ASSERT_TRUE(loaded.ok) << loaded.error;
        CookedScene micro = reference::displacedMicroMesh(loaded.scene, {scene.referenceTexelsPerEdge, 512});
        Camera camera = test::sampleCamera(loaded.scene, 45, 30, 2.6f);
        RenderSettings base;
        base.method = Method::Base;
        compare::Metrics m = compare::compareRenders(toRender(test::render(micro, camera, base), camera),
                                                     toRender(test::render(loaded.scene, camera, RenderSettings{}), camera), scene.scale);
        std::printf("far %-6g ppom: mismatch %zu (%.3f/silhouette px) depth p95 %.4f PSNR %.2f\n", double(offset),
                    m.coverageMismatch, m.mismatchPerSilhouette, m.depthP95, m.psnr);
        SCOPED_TRACE(offset);
        // Measured 0.022 / 0.0135 at 1e3 and 0.138 / 0.097 at 1e4, where a float's step (1e-3) is
        // 1.2 % of the height scale; bounds about 2x those.
        EXPECT_LE(m.mismatchPerSilhouette, offset < 5e3f ? 0.05 : 0.25);
        EXPECT_LE(m.depthP95, offset < 5e3f ? 0.03 : 0.2);
    }
}

}  // namespace

namespace {

compare::Metrics renderAgainstTheTruth(const CookedScene& scene, const Camera& camera, double heightScale, FrameStats* stats = nullptr)
{
    CookedScene micro = reference::displacedMicroMesh(scene, {1.0, 512});
    RenderSettings base;
    base.method = Method::Base;
    test::Image truth = test::render(micro, camera, base), ppom = test::render(scene, camera, RenderSettings{});
    if (stats) *stats = ppom.stats;
    return compare::compareRenders(toRender(truth, camera), toRender(ppom, camera), heightScale);
}

// Issue 5's hard cases end to end, the second: the camera inside the shell, in a prism and above
// its surface (a player's eye near relief). All of that prism's hull faces are back faces; the
// renderer draws them in a second pass, and the core starts the ray at the origin with its (b, w)
// found by inverting P. Before the inside pass, every pixel whose ray met the surface inside the
// camera's own prism was empty.
TEST(Accuracy, CameraInsideTheShellEndToEnd)
{
    test::TempDir dir;
    const test::Scene scene = test::accuracyScenes()[4];  // plane-noise-grazing: plane(16), noise, 0.08
    ASSERT_STREQ(scene.name, "plane-noise-grazing");
    LoadResult loaded = loadCookedScene(test::cookScene(scene, dir));
    ASSERT_TRUE(loaded.ok) << loaded.error;
    const Primitive& prim = loaded.scene.primitives[0];
    const Material& material = loaded.scene.materials[size_t(prim.material)];
    test::bindPrimitive(loaded.scene, prim, RenderSettings{});
    // The prism whose centre has the most room between the surface and the prism's top: the
    // camera goes halfway up there.
    float room = -1.0f;
    glm::vec3 eye(0.0f);
    core::PpomPrism around{};
    for (size_t k = 0; k < prim.prismCount(); ++k) {
        core::PpomPrism q = core::ppomLoadPrism(uint32_t(k));
        glm::vec3 centre(1.0f / 3.0f);
        float surface = material.heightScale * core::ppomSampleHeight(core::ppomPrismUv(q, centre)) + material.heightOffset;
        if (q.whi - surface > room) {
            room = q.whi - surface;
            eye = core::ppomPrismPoint(q, centre, surface + 0.5f * room);
            around = q;
        }
    }
    ASSERT_GT(room, 0.1f * float(scene.scale));
    glm::vec3 bary;
    float w = 0.0f;
    ASSERT_TRUE(core::ppomPrismParameters(around, eye, 0.0f, bary, w)) << "the camera must be inside a prism";

    struct Look {
        const char* name;
        glm::vec3 toward;
        double maxMismatch, maxDepthP95, minPsnr;  // measured (docs/accuracy.md) with headroom ~2
    };
    const Look looks[] = {
        {"down", {0.05f, -1.0f, 0.02f}, 0.01, 0.003, 60.0},
        {"oblique", {0.6f, -0.35f, 0.4f}, 0.01, 0.003, 60.0},
        {"level", {1.0f, -0.05f, 0.3f}, 0.01, 0.003, 45.0},
    };
    for (const Look& look : looks) {
        Camera camera;
        for (int i = 0; i < 3; ++i) {
            camera.eye[i] = eye[i];
            camera.target[i] = eye[i] + look.toward[i];
        }
        camera.up[0] = 0.0f, camera.up[1] = 0.0f, camera.up[2] = 1.0f;
        if (look.toward.y > -0.9f) camera.up[1] = 1.0f, camera.up[2] = 0.0f;
        camera.fovYDegrees = 60.0f;
        camera.nearPlane = 1e-3f;
        camera.farPlane = 5.0f;
        FrameStats stats;
        compare::Metrics m = renderAgainstTheTruth(loaded.scene, camera, scene.scale, &stats);
        double mismatch = double(m.coverageMismatch) / double(std::max<size_t>(m.referenceCovered, 1));
        std::printf("inside %-8s ppom: covered %zu of the truth's %zu, mismatch %.4f, depth p95 %.4f, PSNR %.2f, inside passes %llu\n",
                    look.name, m.testCovered, m.referenceCovered, mismatch, m.depthP95, m.psnr,
                    static_cast<unsigned long long>(stats.insidePasses));
        SCOPED_TRACE(look.name);
        EXPECT_EQ(stats.insidePasses, 1u);
        EXPECT_GT(m.referenceCovered, 1000u);
        EXPECT_LE(mismatch, look.maxMismatch);
        EXPECT_LE(m.depthP95, look.maxDepthP95);
        EXPECT_GE(m.psnr, look.minPsnr);
    }
}

}  // namespace

namespace {

// Issue 5's hard cases end to end, the third: the cooked shell whose shared slabs the numerics
// suite found worst before the crossing classification (watertight/plane-twisted: 0.32 % of the
// rays through shared edges were claimed twice, up to 1.4e-2 L outside a prism). A plane whose
// extrusion directions are tilted by up to ~0.3 rad per position makes every slab twisted; seen at
// grazing and oblique angles, every pixel row crosses dozens of shared slabs.
TEST(Accuracy, TwistedShellEndToEnd)
{
    test::TempDir dir;
    test::Scene scene = test::accuracyScenes()[4];  // plane-noise-grazing: plane(16), noise, 0.08
    ASSERT_STREQ(scene.name, "plane-noise-grazing");
    scene.name = "plane-twisted";
    scene.mesh = [] {
        samples::Mesh m = samples::plane(16, 1.0f);
        for (size_t v = 0; v < m.positions.size(); ++v) {
            // Per position (the weld keeps one direction there), deterministic.
            glm::vec3 p = m.positions[v];
            glm::vec3 tilt(std::sin(37.0f * p.x + 11.0f * p.z), 0.0f, std::cos(23.0f * p.z - 13.0f * p.x));
            m.normals[v] = glm::normalize(glm::vec3(0.0f, 1.0f, 0.0f) + 0.3f * tilt);
        }
        return m;
    };
    LoadResult loaded = loadCookedScene(test::cookScene(scene, dir));
    ASSERT_TRUE(loaded.ok) << loaded.error;
    struct Look {
        test::View view;
        double maxMismatchPerSilhouette, maxDepthP95, minPsnr;  // measured (docs/accuracy.md) with headroom ~2
    };
    const Look looks[] = {{{"grazing", 30, 8, 2.2f}, 0.01, 0.015, 55.0}, {{"45deg", 30, 45, 2.2f}, 0.01, 0.003, 58.0}};
    for (const Look& look : looks) {
        Camera camera = test::sampleCamera(loaded.scene, look.view.yaw, look.view.pitch, look.view.distance);
        compare::Metrics m = renderAgainstTheTruth(loaded.scene, camera, scene.scale);
        std::printf("twisted %-8s ppom: mismatch %zu (%.3f/silhouette px) of %zu covered, depth p95 %.4f PSNR %.2f\n",
                    look.view.name, m.coverageMismatch, m.mismatchPerSilhouette, m.referenceCovered, m.depthP95, m.psnr);
        SCOPED_TRACE(look.view.name);
        EXPECT_GT(m.referenceCovered, 5000u);
        EXPECT_LE(m.mismatchPerSilhouette, look.maxMismatchPerSilhouette);
        EXPECT_LE(m.depthP95, look.maxDepthP95);
        EXPECT_GE(m.psnr, look.minPsnr);
    }
}

}  // namespace

namespace {

// Issue 12: the textured sample (base colour, ORM and normal maps) with prism POM against the
// reference, which carries the same material on its micro-mesh: the colour bound stays a
// statement about geometry and shading, not about textures one side lacks. Shadows and AO off:
// the reference has no height field to take horizons from.
TEST(Accuracy, TexturedPrismPomAgainstTheReference)
{
    const std::string path = test::sampleDir() + "/textured.glb";
    LoadResult loaded = loadCookedScene(path);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    CookedScene micro = reference::displacedMicroMesh(loaded.scene, {1.0, 512});
    // The control: a reference that lost its base colour map must fall far below the bound.
    CookedScene untextured = micro;
    untextured.materials[0].baseColorTexture.texture = -1;
    RenderSettings base, prism;
    base.method = Method::Base;
    for (float yaw : {30.0f, 75.0f}) {
        Camera camera = test::sampleCamera(loaded.scene, yaw, 35, 2.4f);
        compare::Render ppom = toRender(test::render(loaded.scene, camera, prism), camera);
        compare::Metrics m = compare::compareRenders(toRender(test::render(micro, camera, base), camera), ppom, 0.06);
        compare::Metrics control = compare::compareRenders(toRender(test::render(untextured, camera, base), camera), ppom, 0.06);
        std::printf("textured yaw %.0f ppom: mismatch %zu (%.3f/silhouette px) depth p95 %.4f PSNR %.2f (untextured reference %.2f)\n",
                    yaw, m.coverageMismatch, m.mismatchPerSilhouette, m.depthP95, m.psnr, control.psnr);
        SCOPED_TRACE(yaw);
        // Measured 38.6 dB (yaw 30) and 37.0 dB (yaw 75) at 256 px; bound 3 dB below the lower.
        EXPECT_GE(m.psnr, 34.0);
        EXPECT_LE(control.psnr, 34.0 - 6.0);
        EXPECT_LE(m.mismatchPerSilhouette, 0.01);  // measured 0.000 and 0.001
        EXPECT_LE(m.depthP95, 0.001);               // measured 0.0001 and 0.0001
    }
}

}  // namespace

namespace {

// The ground truth's layout (tools/reference/micromesh.h): cut along a grid whose nodes hold every
// texel centre, the micro-mesh carries each texel's exact height, and its micro-triangles meet edge
// to edge, with the same endpoint bits on both sides (no crack of the truth's own). The control: the
// uniform grid a tessellator draws, at a spacing off the texel centres, cuts the one-texel spikes.
TEST(Reference, TexelGridMicroMeshHoldsEveryTexelsHeightAndIsWatertight)
{
    test::TempDir dir;
    test::Scene scene = test::accuracyScenes()[1];  // cylinder-thin's map: one-texel ridges and spikes
    scene.name = "plane-thin";
    scene.mesh = [] { return samples::plane(3, 1.0f); };
    scene.height = [] { return samples::thinFeatures(32, 32); };
    LoadResult loaded = loadCookedScene(test::cookScene(scene, dir));
    ASSERT_TRUE(loaded.ok) << loaded.error;
    const HeightMap& map = loaded.scene.heightMaps[0];
    const double scale = scene.scale, offset = scene.offset;

    CookedScene grid = reference::displacedMicroMesh(loaded.scene, {0.25, 512});
    const Primitive& micro = grid.primitives[0];
    // Every texel centre is a vertex, displaced by the texel's own height.
    auto texelCentresHeld = [&](const Primitive& p) {
        std::map<std::pair<long, long>, float> heightAtUv;
        for (size_t v = 0; v < p.positions.size() / 3; ++v)
            heightAtUv[{std::lround(p.uvs[v * 2] * 4096.0), std::lround(p.uvs[v * 2 + 1] * 4096.0)}] = p.positions[v * 3 + 1];
        size_t held = 0;
        for (uint32_t j = 0; j < map.levels[0].height; ++j)
            for (uint32_t i = 0; i < map.levels[0].width; ++i) {
                auto it = heightAtUv.find({std::lround((i + 0.5) / 32.0 * 4096.0), std::lround((j + 0.5) / 32.0 * 4096.0)});
                double texel = double(map.levels[0].texels[j * map.levels[0].width + i]) / 65535.0;
                held += it != heightAtUv.end() && std::abs(double(it->second) - (scale * texel + offset)) <= 1e-6;
            }
        return held;
    };
    const size_t centres = size_t(map.levels[0].width) * map.levels[0].height;
    EXPECT_EQ(texelCentresHeld(micro), centres);

    // Edge census over position bits: an edge met once lies on the plane's outline, every other
    // edge exactly twice (once each way).
    auto key = [&](uint32_t v) {
        std::array<uint32_t, 3> bits;
        std::memcpy(bits.data(), &micro.positions[v * 3], sizeof(bits));
        return bits;
    };
    std::map<std::pair<std::array<uint32_t, 3>, std::array<uint32_t, 3>>, int> directed;
    for (size_t t = 0; t < micro.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) ++directed[{key(micro.indices[t + size_t(k)]), key(micro.indices[t + size_t((k + 1) % 3)])}];
    size_t unmatchedInside = 0, onOutline = 0;
    for (const auto& [edge, count] : directed) {
        if (directed.count({edge.second, edge.first})) continue;
        float ax, az, bx, bz;
        std::memcpy(&ax, &edge.first[0], 4), std::memcpy(&az, &edge.first[2], 4);
        std::memcpy(&bx, &edge.second[0], 4), std::memcpy(&bz, &edge.second[2], 4);
        bool outline = (std::abs(ax) == 1.0f && ax == bx) || (std::abs(az) == 1.0f && az == bz);
        (outline ? onOutline : unmatchedInside) += size_t(count);
    }
    std::printf("texel grid: %zu micro-triangles, %zu texel centres exact, outline edges %zu, unmatched inside %zu\n",
                micro.indices.size() / 3, texelCentresHeld(micro), onOutline, unmatchedInside);
    EXPECT_GT(onOutline, 0u);
    EXPECT_EQ(unmatchedInside, 0u);

    // The control: the uniform grid holds few texel centres.
    CookedScene uniform = reference::displacedMicroMesh(loaded.scene, {0.3, 512, reference::MicroLayout::Uniform});
    const size_t uniformHeld = texelCentresHeld(uniform.primitives[0]);
    std::printf("texel centres held: texel grid %zu, uniform 0.3 texels %zu of %zu\n", texelCentresHeld(micro), uniformHeld, centres);
    EXPECT_LT(uniformHeld, centres / 4);
}

}  // namespace
