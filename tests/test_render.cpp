// Renders of the built-in sample through the OpenGL backend on llvmpipe: determinism, silhouettes,
// nothing outside the prism hull, zero height equal to the base mesh, the HLSL path against GLSL.
#include <algorithm>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "cpu_trace.h"
#include "render_util.h"

#include <ppom/render_plan.h>

using namespace ppom;

namespace {

RenderSettings ppomSettings()
{
    RenderSettings s;
    s.method = Method::Ppom;
    return s;
}

TEST(Render, DeterministicByteForByte)
{
    for (const char* name : {"sphere.glb", "cylinder.glb"}) {
        CookedScene scene = test::loadSample(name);
        Camera camera = test::sampleCamera(scene, 30, 20);
        RenderSettings s = ppomSettings();
        s.shadows = s.ambientOcclusion = true;
        test::Image a = test::render(scene, camera, s), b = test::render(scene, camera, s);
        EXPECT_EQ(a.rgba, b.rgba) << name;
        EXPECT_EQ(a.depth, b.depth) << name;
        EXPECT_EQ(a.stats.marchSteps, b.stats.marchSteps) << name;
        EXPECT_GT(a.coverage(), 5000u) << name;
    }
}

// Pixels covered by exactly one of the two images.
size_t coverageMismatch(const test::Image& a, const test::Image& b)
{
    size_t n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) n += a.covered(x, y) != b.covered(x, y);
    return n;
}

TEST(Render, PrismSilhouettesDifferFromTheBaseMeshAndPomKeepsTheBaseOutline)
{
    CookedScene scene = test::loadSample("sphere.glb");
    Camera camera = test::sampleCamera(scene, 10, 15);
    RenderSettings base, pom, prism = ppomSettings();
    base.method = Method::Base;
    pom.method = Method::Pom;
    test::Image b = test::render(scene, camera, base), p = test::render(scene, camera, pom), q = test::render(scene, camera, prism);
    // Classic POM cannot move the outline: same coverage as the base mesh.
    EXPECT_EQ(coverageMismatch(b, p), 0u);
    // Prism POM does: bricks stand out of the outline, mortar cuts into it.
    size_t mismatch = coverageMismatch(b, q);
    EXPECT_GT(mismatch, 300u) << "silhouette unchanged";
    EXPECT_LT(mismatch, b.coverage() / 5) << "silhouette changed far more than the displacement allows";
}

TEST(Render, NothingIsDrawnOutsideThePrismHull)
{
    for (const char* name : {"sphere.glb", "cylinder.glb"}) {
        CookedScene scene = test::loadSample(name);
        for (float yaw : {0.0f, 45.0f, 100.0f}) {
            Camera camera = test::sampleCamera(scene, yaw, 25);
            RenderSettings s = ppomSettings();
            test::Image traced = test::render(scene, camera, s);
            s.showHull = true;
            test::Image hull = test::render(scene, camera, s);
            size_t outside = 0;
            for (int y = 0; y < traced.height; ++y)
                for (int x = 0; x < traced.width; ++x) outside += traced.covered(x, y) && !hull.covered(x, y);
            EXPECT_EQ(outside, 0u) << name << " yaw " << yaw;
            EXPECT_GT(hull.coverage(), traced.coverage()) << name;
        }
    }
}

TEST(Render, ZeroHeightRendersLikeTheBaseMesh)
{
    for (const char* name : {"sphere.glb", "cylinder.glb"}) {
        CookedScene scene = test::loadSample(name);
        for (Material& m : scene.materials) m.heightScale = m.heightOffset = 0.0f;  // every prism collapses onto its base
        Camera camera = test::sampleCamera(scene, 30, 20);
        RenderSettings base;
        base.method = Method::Base;
        test::Image b = test::render(scene, camera, base), p = test::render(scene, camera, ppomSettings());
        EXPECT_EQ(coverageMismatch(b, p), 0u) << name << ": cracks or seams";
        int worst = 0;
        float worstDepth = 0.0f;
        for (size_t i = 0; i < b.rgba.size(); ++i) worst = std::max(worst, std::abs(int(b.rgba[i]) - int(p.rgba[i])));
        for (size_t i = 0; i < b.depth.size(); ++i) worstDepth = std::max(worstDepth, std::abs(b.depth[i] - p.depth[i]));
        EXPECT_LE(worst, 2) << name << ": colour differs from the base mesh";
        EXPECT_LT(worstDepth, 1e-4f) << name << ": depth differs from the base mesh";
    }
}

TEST(Render, HlslPathMatchesGlsl)
{
    CookedScene scene = test::loadSample("sphere.glb");
    test::expectHlslMatchesGlsl(scene, test::sampleCamera(scene, 30, 20), 256);
}

}  // namespace

namespace {

// Only the shell's outer boundary is rasterized and the ray walks from prism to prism: about one
// fragment-shader invocation per covered pixel instead of one per prism crossed, and the same
// picture as every prism rasterizing its whole hull (the first version) on a closed shell.
TEST(Render, BoundaryHullShadesAboutOncePerPixelAndDrawsWhatEveryHullDraws)
{
    CookedScene scene = test::loadSample("sphere.glb");
    for (float yaw : {10.0f, 70.0f}) {
        Camera camera = test::sampleCamera(scene, yaw, 25);
        RenderSettings boundary, everyHull;
        everyHull.boundaryHull = false;
        everyHull.neighborTraversal = 0;
        test::Image b = test::render(scene, camera, boundary), e = test::render(scene, camera, everyHull);
        double perPixelBoundary = double(b.stats.fragmentInvocations) / double(b.coverage());
        double perPixelEveryHull = double(e.stats.fragmentInvocations) / double(e.coverage());
        std::printf("yaw %.0f: invocations per covered pixel %.3f (every hull %.3f), covered %zu vs %zu, hops %llu\n", yaw,
                    perPixelBoundary, perPixelEveryHull, b.coverage(), e.coverage(), (unsigned long long)b.stats.neighborHops);
        EXPECT_LE(perPixelBoundary, 1.3);  // measured 1.056 and 1.052 for these two views
        EXPECT_GT(perPixelEveryHull, 2.0);
        EXPECT_GT(b.stats.neighborHops, 0u) << "the walk never left the rasterized prism";
        EXPECT_LE(coverageMismatch(b, e), b.coverage() / 1000) << "yaw " << yaw;
    }
}

}  // namespace

namespace {

// Interior pinholes of a render (they sparkle in motion), and of them those where the surface is:
// the pixel's ray, traced on the CPU through every prism of the scene's first primitive, hits it.
// The others are true gaps: a ray between two bricks near the limb (the reference renderer at a
// quarter texel agrees on the two the sweep meets on the sphere, views 13 and 16).
struct Pinholes {
    size_t all = 0, onTheSurface = 0;
};

Pinholes interiorPinholes(const test::Image& image, const CookedScene& scene, const Camera& camera)
{
    const Primitive& p = scene.primitives[0];
    glm::mat4 toObject = glm::inverse(test::firstInstanceModel(scene, p));
    glm::vec3 o = glm::vec3(toObject * glm::vec4(glm::make_vec3(camera.eye), 1.0f));
    Pinholes n;
    for (auto [x, y] : test::interiorPinholes(image.width, image.height, [&](int i, int j) { return image.covered(i, j); })) {
        glm::vec3 d = glm::normalize(glm::vec3(toObject * glm::vec4(test::pixelRay(camera, image.width, x, y), 0.0f)));
        n.all += 1;
        n.onTheSurface += test::traceCpu(scene, p, o, d, RenderSettings{}).hit ? 1 : 0;
    }
    return n;
}

// The orbit sweep of the watertightness work: 10 yaws x 3 pitches at 512x512 on the sample sphere
// (closed) and the textured wall (from above, its front), in both shader languages, boundary hull and
// every prism's hull. It counts the interior pinholes where the surface is (the CPU's trace of every
// prism hits there) and prints them per configuration; each bound is what llvmpipe measures (the
// sanitizer build measured the same counts, 12-18), so a change that opens more holes fails here.
// The target, 0 in every view, is reached on the wall, not on the sphere: 1 (4 and 3 before the
// hull was split along vertex lines
// and the walk went on to the rasterized prism's other neighbours; 39 and 14 before a graze was
// handed to the neighbours; the wall's last one went with the retries around the vertex line,
// ppomRetryLink). The sphere's is not rasterized at all: a sliver strip whose facing llvmpipe
// decides before it snaps the vertices (tests/test_watertight.cpp reproduces it pixel for pixel).
TEST(Render, PinholeSweepOnClosedShellsDoesNotGrow)
{
    struct Case {
        const char* file;
        ShaderLanguage language;
        bool boundaryHull;
        size_t bound;
    };
    const Case cases[] = {
        // The sphere's one: a sliver strip llvmpipe does not rasterize (Watertight.LlvmpipesHullView...).
        {"sphere.glb", ShaderLanguage::Glsl, true, 1},   {"sphere.glb", ShaderLanguage::Hlsl, true, 1},
        {"textured.glb", ShaderLanguage::Glsl, true, 0}, {"textured.glb", ShaderLanguage::Hlsl, true, 0},
        {"sphere.glb", ShaderLanguage::Glsl, false, 0},  {"textured.glb", ShaderLanguage::Glsl, false, 1},
    };
    const int size = 512;
    for (const Case& c : cases) {
        CookedScene scene = test::loadSample(c.file);
        test::context();
        std::string error;
        auto renderer = GlRenderer::create(scene, error);
        ASSERT_TRUE(renderer) << error;
        tools::OffscreenTarget target(size, size);
        target.bind();
        RenderSettings settings;
        settings.shaders = c.language;
        settings.boundaryHull = c.boundaryHull;  // false: ppom-render --full-hulls (the walk stays on)
        size_t holes = 0, viewsWithHoles = 0, onTheSurface = 0;
        // The wall lies in the xz plane facing up, single-sided and open: its views stay above it.
        const bool wall = std::string(c.file) == "textured.glb";
        for (int pitch : {wall ? 30 : -30, 10, 50})
            for (int yaw = 0; yaw < 360; yaw += 36) {
                test::Image image;
                Camera camera = test::sampleCamera(scene, float(yaw) + 7.0f, float(pitch));
                ASSERT_TRUE(renderer->render(camera, DirectionalLight{}, settings, size, size, &image.stats, error)) << error;
                image.width = image.height = size;
                image.rgba = target.readColor();
                Pinholes n = interiorPinholes(image, scene, camera);
                holes += n.all;
                onTheSurface += n.onTheSurface;
                viewsWithHoles += n.onTheSurface > 0;
            }
        std::printf("%s %s %s: %zu interior pinholes where the surface is, in %zu of 30 views (%zu with the true gaps)\n", c.file,
                    c.language == ShaderLanguage::Glsl ? "GLSL" : "HLSL", c.boundaryHull ? "boundary hull" : "every hull", onTheSurface,
                    viewsWithHoles, holes);
        EXPECT_LE(onTheSurface, c.bound) << c.file;
    }
}

}  // namespace

// Opaque instances are drawn front to back (a depth test before the fragment stage then rejects
// what they hide), BLEND ones after them, back to front: the sample sphere five times along the
// view axis, in scene order at distances 8, 2, 5 (opaque) and 3, 9 (a BLEND copy of its material).
TEST(Render, DrawOrderIsOpaqueFrontToBackThenBlendBackToFront)
{
    CookedScene scene = test::loadSample("sphere.glb");
    ASSERT_EQ(scene.primitives.size(), 1u);
    ASSERT_GE(scene.primitives[0].material, 0);
    Primitive blended = scene.primitives[0];
    scene.materials.push_back(scene.materials[size_t(blended.material)]);
    scene.materials.back().alphaMode = AlphaMode::Blend;
    blended.material = int(scene.materials.size()) - 1;
    scene.primitives.push_back(blended);
    const float distances[5] = {8.0f, 2.0f, 5.0f, 3.0f, 9.0f};
    scene.instances.clear();
    for (int i = 0; i < 5; ++i) {
        Instance instance;
        glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -distances[i]));
        std::memcpy(instance.model, glm::value_ptr(model), sizeof instance.model);
        instance.primitive = i < 3 ? 0u : 1u;
        scene.instances.push_back(instance);
    }
    SceneResources resources = prepareScene(scene);
    Camera camera;
    camera.eye[0] = camera.eye[1] = camera.eye[2] = 0.0f;
    camera.target[0] = camera.target[1] = 0.0f;
    camera.target[2] = -1.0f;
    camera.farPlane = 100.0f;
    FramePlan plan = planFrame(scene, resources, camera, DirectionalLight{}, RenderSettings{}, 64, 64, ClipDepth::MinusOneToOne);
    std::vector<uint32_t> order;
    for (const Draw& draw : plan.draws)
        if (order.empty() || order.back() != draw.instance) order.push_back(draw.instance);
    EXPECT_EQ(order, (std::vector<uint32_t>{1, 2, 0, 4, 3}));
}

// Hidden-fragment culling draws the same image with fewer hits shaded: the sample sphere three
// times, each partly behind the one before (hull fragments behind hits, silhouettes over other
// instances), at 256^2. Coverage and depth are those of the one-pass frame; colour differs only
// where two fragments find the same hit (which one the depth test keeps). GLSL and HLSL alike.
namespace {

void expectCullingKeepsTheImage(test::Api api)
{
    CookedScene scene = test::loadSample("sphere.glb");
    const glm::mat4 base = glm::make_mat4(scene.instances.at(0).model);
    scene.instances.clear();
    for (glm::vec3 offset : {glm::vec3(0.0f), glm::vec3(0.9f, 0.2f, -1.6f), glm::vec3(-0.8f, -0.3f, -3.2f)}) {
        Instance instance;
        glm::mat4 model = glm::translate(glm::mat4(1.0f), offset) * base;
        std::memcpy(instance.model, glm::value_ptr(model), sizeof instance.model);
        scene.instances.push_back(instance);
    }
    Camera camera = test::sampleCamera(scene, 15.0f, 10.0f);
    camera.farPlane = 100.0f;
    RenderSettings plain, culled;
    culled.cullHiddenFragments = true;
    SceneResources resources = prepareScene(scene);
    EXPECT_TRUE(planFrame(scene, resources, camera, DirectionalLight{}, culled, 256, 256, ClipDepth::MinusOneToOne).cullHiddenFragments);
    test::Image a = test::render(scene, camera, plain, 256, api), b = test::render(scene, camera, culled, 256, api);
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    size_t covered = 0, coverage = 0, depth = 0, colour = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            size_t i = size_t(y) * 256 + size_t(x);
            covered += a.covered(x, y);
            coverage += a.covered(x, y) != b.covered(x, y);
            depth += a.covered(x, y) && std::abs(a.depth[i] - b.depth[i]) > 1e-6f;
            for (int c = 0; c < 3; ++c) colour += std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])) > 2 ? 1 : 0;
        }
    EXPECT_GT(covered, 10000u);
    EXPECT_EQ(coverage, 0u);
    EXPECT_EQ(depth, 0u);
    EXPECT_LE(colour, covered / 1000);
    EXPECT_LT(b.stats.shadedFragments, a.stats.shadedFragments);
    // The HLSL shaders' culling variants (cross-compiled on OpenGL, compiled to SPIR-V on Vulkan)
    // cover what the GLSL ones do.
    RenderSettings culledHlsl = culled;
    culledHlsl.shaders = ShaderLanguage::Hlsl;
    test::Image h = test::render(scene, camera, culledHlsl, 256, api);
    size_t hlslCoverage = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) hlslCoverage += h.covered(x, y) != b.covered(x, y);
    EXPECT_EQ(hlslCoverage, 0u);
    std::printf("hidden-fragment culling (%s): %zu covered px, %zu colour channels off by more than 2; shaded %llu -> %llu\n",
                test::apiName(api), covered, colour, (unsigned long long)a.stats.shadedFragments, (unsigned long long)b.stats.shadedFragments);
}

}  // namespace

TEST(Render, HiddenFragmentCullingKeepsTheImageAndShadesFewerHits) { expectCullingKeepsTheImage(test::Api::Gl); }

// The Vulkan backend's culling: three render passes and the depth copies between them, with the
// validation layer on (synchronization validation too).
TEST(Render, HiddenFragmentCullingOnVulkanKeepsTheImageAndShadesFewerHits)
{
    PPOM_SKIP_WITHOUT_VULKAN();
    expectCullingKeepsTheImage(test::Api::Vulkan);
}

namespace {

// The relief LOD picks each instance's method from its relief's size on screen, and only lowers
// it: the sample sphere seen from a distance where its relief spans 4, 0.22 and 0.05 pixels is drawn
// with prism POM, classic POM and the base mesh; with the LOD off, or asked for classic POM, as
// asked (POM drops to the base mesh only).
TEST(Render, ReliefLodPicksTheMethodByProjectedReliefAndNeverRaisesIt)
{
    CookedScene scene = test::loadSample("sphere.glb");
    SceneResources resources = prepareScene(scene);
    const PrimitiveResources& p = resources.primitives[0];
    ASSERT_GT(p.reliefExtent, 0.0f);
    const int size = 256;
    const float focalPixels = float(size) / (2.0f * std::tan(glm::radians(45.0f) * 0.5f));
    auto planAt = [&](float pixels, RenderSettings s) {
        // Distance from the eye to the shell's box (the sphere's: a cube around it) for `pixels`.
        float toBox = p.reliefExtent * focalPixels / pixels;
        Camera camera = test::sampleCamera(scene, 0.0f, 0.0f, toBox + 0.5f * (p.shellMax.z - p.shellMin.z));
        camera.farPlane = 1e5f;
        return planFrame(scene, resources, camera, DirectionalLight{}, s, size, size, ClipDepth::MinusOneToOne);
    };
    auto programs = [](const FramePlan& plan) {
        std::string out;
        for (const Pass& pass : plan.draws.at(0).passes) out += pass.variant.program + (pass.variant.feature.empty() ? "" : ":" + pass.variant.feature) + " ";
        return out;
    };
    RenderSettings ppom, off, pom;
    off.reliefLod = false;
    pom.method = Method::Pom;
    EXPECT_EQ(programs(planAt(4.0f, ppom)), "prism ");
    EXPECT_EQ(planAt(4.0f, ppom).counts.instancesPrism, 1u);
    EXPECT_EQ(programs(planAt(0.22f, ppom)), "base:PPOM_USE_CLASSIC_POM ");
    EXPECT_EQ(planAt(0.22f, ppom).counts.instancesPom, 1u);
    EXPECT_EQ(programs(planAt(0.05f, ppom)), "base ");
    EXPECT_EQ(planAt(0.05f, ppom).counts.instancesBase, 1u);
    EXPECT_EQ(programs(planAt(0.05f, off)), "prism ");
    EXPECT_EQ(programs(planAt(4.0f, pom)), "base:PPOM_USE_CLASSIC_POM ");
    EXPECT_EQ(programs(planAt(0.05f, pom)), "base ");
    // In a fade band (defaults: [0.25, 0.5) and [0.1, 0.2) pixels), two draws with complementary
    // dither windows: the upper method keeps the thresholds below its share, the lower the rest.
    auto fadeDraws = [&](float pixels) {
        FramePlan plan = planAt(pixels, ppom);
        EXPECT_EQ(plan.counts.instancesFading, 1u) << pixels;
        EXPECT_EQ(plan.draws.size(), 2u) << pixels;
        if (plan.draws.size() != 2) return std::string();
        float upperKeeps = 1.0f - plan.draws[0].frame.uvScale.w, lowerFrom = plan.draws[1].frame.uvScale.z;
        EXPECT_EQ(plan.draws[0].frame.uvScale.z, 0.0f);
        EXPECT_EQ(plan.draws[1].frame.uvScale.w, 0.0f);
        EXPECT_NEAR(upperKeeps, lowerFrom, 1e-6f);
        EXPECT_GT(upperKeeps, 0.0f);
        EXPECT_LT(upperKeeps, 1.0f);
        std::string out;
        for (const Draw& d : plan.draws)
            for (const Pass& pass : d.passes) out += pass.variant.program + (pass.variant.feature.empty() ? "" : ":" + pass.variant.feature) + " ";
        return out;
    };
    EXPECT_EQ(fadeDraws(0.375f), "prism base:PPOM_USE_CLASSIC_POM ");
    EXPECT_EQ(fadeDraws(0.15f), "base:PPOM_USE_CLASSIC_POM base ");
    RenderSettings hard = ppom;
    hard.reliefLodFadeBand = 0.0f;
    EXPECT_EQ(planAt(0.375f, hard).draws.size(), 1u);
    EXPECT_EQ(planAt(0.375f, hard).counts.instancesFading, 0u);
}

// The first instance's relief projected to pixels (to 1 %), as the plan measures it: the largest
// prism threshold at which it still fades (band 1: it fades for thresholds in (pixels / 2, pixels]).
float projectedRelief(const CookedScene& scene, const Camera& camera, int size)
{
    SceneResources resources = prepareScene(scene);
    RenderSettings probe;
    float pixels = 0.0f;
    for (float t = 0.25f; t < 1024.0f; t *= 1.01f) {
        probe.reliefLodPrismPixels = t;
        if (planFrame(scene, resources, camera, DirectionalLight{}, probe, size, size, ClipDepth::MinusOneToOne).counts.instancesFading > 0)
            pixels = t;
    }
    return pixels;
}

// In a fade band the instance is drawn once per pixel, by one of the two methods: every pixel
// that both methods cover is covered and has exactly one method's colour, and each method has
// about its share of those pixels (the sample sphere at its usual distance, the prism threshold
// set so its relief lies mid-band).
TEST(Render, ReliefLodFadeDrawsEachPixelByOneMethodInItsShare)
{
    CookedScene scene = test::loadSample("sphere.glb");
    Camera camera = test::sampleCamera(scene, 20, 15);
    const int size = 256;
    float pixels = projectedRelief(scene, camera, size);
    ASSERT_GT(pixels, 1.0f);
    RenderSettings fade, prism, pom;
    fade.reliefLodPrismPixels = pixels / 1.5f;  // share 0.5
    prism.reliefLod = false;
    pom.method = Method::Pom;
    pom.reliefLod = false;
    test::Image f = test::render(scene, camera, fade, size), p = test::render(scene, camera, prism, size),
                q = test::render(scene, camera, pom, size);
    EXPECT_EQ(f.stats.instancesFading, 1u);
    size_t both = 0, fromPrism = 0, fromPom = 0, neither = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (!p.covered(x, y) || !q.covered(x, y)) continue;
            both += 1;
            size_t i = (size_t(y) * size + size_t(x)) * 4;
            bool likeP = std::equal(&f.rgba[i], &f.rgba[i] + 4, &p.rgba[i]), likeQ = std::equal(&f.rgba[i], &f.rgba[i] + 4, &q.rgba[i]);
            fromPrism += likeP && !likeQ;
            fromPom += likeQ && !likeP;
            neither += !likeP && !likeQ;
        }
    ASSERT_GT(both, 5000u);
    EXPECT_EQ(neither, 0u) << "pixels covered by both methods that the fade leaves empty or mixes";
    double prismShare = double(fromPrism) / double(fromPrism + fromPom);
    std::printf("fade at %.2f px of relief: %zu pixels, %.3f of the distinguishable ones from prism POM\n", pixels, both, prismShare);
    EXPECT_GT(prismShare, 0.3);
    EXPECT_LT(prismShare, 0.7);
}

// The switch does not pop: the instance's relief swept across the prism threshold in steps of 4 %
// (the threshold moved, the view kept, so only the method changes), the largest change between two
// steps is a few percent of the pixels with the fade band and nearly every distinguishable pixel
// at once with a hard switch.
TEST(Render, ReliefLodFadeSpreadsTheSwitchOverTheBand)
{
    CookedScene scene = test::loadSample("sphere.glb");
    Camera camera = test::sampleCamera(scene, 20, 15);
    const int size = 128;
    float pixels = projectedRelief(scene, camera, size);
    ASSERT_GT(pixels, 1.0f);
    auto largestStep = [&](float band) {
        double largest = 0.0;
        test::Image previous;
        for (float ratio = 0.8f; ratio <= 2.3f; ratio *= 1.04f) {  // relief / threshold
            RenderSettings s;
            s.reliefLodPrismPixels = pixels / ratio;
            s.reliefLodFadeBand = band;
            test::Image image = test::render(scene, camera, s, size);
            if (!previous.rgba.empty()) {
                size_t changed = 0;
                for (size_t i = 0; i < image.rgba.size(); i += 4) changed += !std::equal(&image.rgba[i], &image.rgba[i] + 4, &previous.rgba[i]);
                largest = std::max(largest, double(changed) / double(std::max<size_t>(image.coverage(), 1)));
            }
            previous = image;
        }
        return largest;
    };
    double hard = largestStep(0.0f), fade = largestStep(1.0f);
    std::printf("largest change between two 4 %% steps of relief: hard switch %.3f, fade band %.3f of the covered pixels\n", hard, fade);
    EXPECT_GT(hard, 0.3) << "prism POM and classic POM look alike here: the test shows nothing";
    EXPECT_LT(fade, 0.1);
}

}  // namespace
