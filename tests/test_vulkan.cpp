// test_vulkan.cpp - the Vulkan backend (lavapipe; the validation layer on, with synchronization
// validation: any warning or error fails the test) against the OpenGL backend on the same views,
// from the GLSL- and the HLSL-built SPIR-V: coverage identical, colour within 1/255 at the 99th
// percentile, view depth within 1e-5 (relative) where both cover.
#include <algorithm>
#include <cmath>

#include "render_util.h"

using namespace ppom;

namespace {

struct Agreement {
    size_t coverageDiffering = 0, bothCovered = 0;
    int colourP99 = 0, colourMax = 0;  // the largest channel difference of a pixel, /255
    double depthP99 = 0.0, depthMax = 0.0;  // |view depth difference| / view depth
};

Agreement agreement(const test::Image& gl, const test::Image& vk, const Camera& camera)
{
    Agreement a;
    std::vector<float> glDepth = test::viewDepthOf(gl, camera), vkDepth = test::viewDepthOf(vk, camera);
    std::vector<int> colour;
    std::vector<double> depth;
    for (size_t p = 0; p < glDepth.size(); ++p) {
        bool g = gl.rgba[p * 4 + 3] > 0, v = vk.rgba[p * 4 + 3] > 0;
        a.coverageDiffering += g != v;
        if (!g || !v) continue;
        int d = 0;
        for (size_t c = 0; c < 4; ++c) d = std::max(d, std::abs(int(gl.rgba[p * 4 + c]) - int(vk.rgba[p * 4 + c])));
        colour.push_back(d);
        depth.push_back(std::abs(double(glDepth[p]) - double(vkDepth[p])) / double(glDepth[p]));
    }
    a.bothCovered = colour.size();
    if (colour.empty()) return a;
    std::sort(colour.begin(), colour.end());
    std::sort(depth.begin(), depth.end());
    size_t p99 = colour.size() * 99 / 100;
    a.colourP99 = colour[p99];
    a.colourMax = colour.back();
    a.depthP99 = depth[p99];
    a.depthMax = depth.back();
    return a;
}

struct View {
    const char* name;
    const char* file;
    Camera (*camera)(const CookedScene&);
    RenderSettings settings;
};

Camera orbit(const CookedScene& s) { return test::sampleCamera(s, 30, 20); }
Camera grazing(const CookedScene& s) { return test::sampleCamera(s, 110, 5); }
// Inside the sphere's shell, looking along the surface (the inside pass draws back faces too).
Camera insideTheShell(const CookedScene&)
{
    Camera c;
    const float eye[3] = {0.0f, 1.01f, 0.0f}, target[3] = {0.3f, 0.0f, 0.2f};
    std::copy(eye, eye + 3, c.eye);
    std::copy(target, target + 3, c.target);
    // 0.01, not closer: the two APIs' 32-bit window depths resolve the view depth to about
    // d(view)/d(window) * 2^-24, which at 0.001 is 1.4e-4 of it (measured p99; 9.6e-6 at 0.01).
    c.nearPlane = 0.01f;
    c.farPlane = 5.0f;
    return c;
}

RenderSettings method(Method m, bool shadowsAndAo)
{
    RenderSettings s;
    s.method = m;
    s.shadows = s.ambientOcclusion = shadowsAndAo;
    return s;
}

class VulkanAgainstGl : public ::testing::TestWithParam<ShaderLanguage> {};

TEST_P(VulkanAgainstGl, SameViewsSameImages)
{
    PPOM_SKIP_WITHOUT_VULKAN();
    const View views[] = {
        {"sphere ppom", "sphere.glb", orbit, method(Method::Ppom, false)},
        {"sphere ppom shadows+ao", "sphere.glb", grazing, method(Method::Ppom, true)},
        {"sphere pom", "sphere.glb", orbit, method(Method::Pom, true)},
        {"sphere base", "sphere.glb", orbit, method(Method::Base, false)},
        {"cylinder ppom", "cylinder.glb", orbit, method(Method::Ppom, false)},
        {"textured ppom", "textured.glb", orbit, method(Method::Ppom, false)},
        {"textured pom", "textured.glb", grazing, method(Method::Pom, false)},
        {"sphere inside the shell", "sphere.glb", insideTheShell, method(Method::Ppom, false)},
    };
    for (const View& view : views) {
        SCOPED_TRACE(view.name);
        CookedScene scene = test::loadSample(view.file);
        Camera camera = view.camera(scene);
        RenderSettings s = view.settings;
        s.shaders = GetParam();
        test::Image gl = test::render(scene, camera, s, 192, test::Api::Gl);
        test::Image vk = test::render(scene, camera, s, 192, test::Api::Vulkan);
        ASSERT_EQ(vk.rgba.size(), gl.rgba.size());
        Agreement a = agreement(gl, vk, camera);
        std::printf("%-6s %-26s covered %6zu, coverage differs %zu px, colour p99 %d max %d /255, depth p99 %.2e max %.2e\n",
                    GetParam() == ShaderLanguage::Hlsl ? "hlsl" : "glsl", view.name, a.bothCovered, a.coverageDiffering,
                    a.colourP99, a.colourMax, a.depthP99, a.depthMax);
        EXPECT_GT(a.bothCovered, 1000u);
        EXPECT_EQ(a.coverageDiffering, 0u);
        EXPECT_LE(a.colourP99, 1);
        EXPECT_LE(a.depthP99, 1e-5);
        // The plan's counts agree exactly, the shaders' within a pixel or two.
        EXPECT_EQ(vk.stats.prismsDrawn, gl.stats.prismsDrawn);
        EXPECT_EQ(vk.stats.insidePasses, gl.stats.insidePasses);
        if (view.camera == insideTheShell) {
            EXPECT_GT(vk.stats.insidePasses, 0u);
        }
        // Hull fragments that find one hit twice may differ by a pixel or two between rasterizers.
        EXPECT_NEAR(double(vk.stats.shadedFragments), double(gl.stats.shadedFragments), 1e-3 * double(gl.stats.shadedFragments));
    }
}

INSTANTIATE_TEST_SUITE_P(Vulkan, VulkanAgainstGl, ::testing::Values(ShaderLanguage::Glsl, ShaderLanguage::Hlsl),
                         [](const ::testing::TestParamInfo<ShaderLanguage>& language) {
                             return std::string(language.param == ShaderLanguage::Hlsl ? "Hlsl" : "Glsl");
                         });

// A frame drawn twice draws the same image (the descriptor pool reset, the frame blocks
// rewritten), and a new target size is taken.
TEST(Vulkan, SecondFrameDrawsTheSameImage)
{
    PPOM_SKIP_WITHOUT_VULKAN();
    CookedScene scene = test::loadSample("textured.glb");
    Camera camera = orbit(scene);
    VkRendererOptions options;
    options.validation = true;
    std::string error;
    auto renderer = VkRenderer::create(scene, options, error);
    ASSERT_TRUE(renderer) << error;
    RenderSettings s;
    ASSERT_TRUE(renderer->render(camera, DirectionalLight{}, s, 128, 96, nullptr, error)) << error;
    std::vector<uint8_t> first = renderer->readColor();
    ASSERT_TRUE(renderer->render(camera, DirectionalLight{}, s, 128, 96, nullptr, error)) << error;
    EXPECT_EQ(first, renderer->readColor());
    ASSERT_TRUE(renderer->render(camera, DirectionalLight{}, s, 64, 64, nullptr, error)) << error;  // a new target size
    EXPECT_EQ(renderer->readColor().size(), 64u * 64u * 4u);
    EXPECT_TRUE(renderer->validationMessages().empty());
}

}  // namespace
