// Renders of the built-in sample through the OpenGL backend on llvmpipe: determinism, silhouettes,
// nothing outside the prism hull, zero height equal to the base mesh, the HLSL path against GLSL.
#include "render_util.h"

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
