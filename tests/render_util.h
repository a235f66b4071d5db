// render_util.h - what the render tests share: the built-in sample cooked once per process, a
// headless GL context, and renders read back as images.
#pragma once

#include <cstdlib>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <ppom/gl_renderer.h>
#ifdef PPOM_HAVE_VULKAN
#include <ppom/vk_renderer.h>
#endif

#include "cook.h"
#include "offscreen.h"
#include "test_util.h"

namespace ppom::test {

// The backend a test renders with. Vulkan runs on lavapipe with the validation layer on: any
// warning or error it reports fails the test.
enum class Api { Gl, Vulkan };
inline const char* apiName(Api api) { return api == Api::Gl ? "gl" : "vulkan"; }

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;   // rows top to bottom
    std::vector<float> depth;    // window depth, rows top to bottom
    bool zeroToOneDepth = false;  // the API's clip-depth convention (Vulkan: 0..1)
    FrameStats stats;
    bool covered(int x, int y) const { return rgba[(size_t(y) * size_t(width) + size_t(x)) * 4 + 3] > 0; }
    size_t coverage() const
    {
        size_t n = 0;
        for (size_t i = 3; i < rgba.size(); i += 4) n += rgba[i] > 0;
        return n;
    }
};

// The sample's sphere.glb and cylinder.glb, cooked once into a folder that lives as long as
// the test process.
inline const std::string& sampleDir()
{
    static TempDir dir;
    static bool cooked = [] {
        cook::Settings s;
        s.output = dir.path().string();
        return cook::cookBuiltinSample(s).status == cook::Status::Ok;
    }();
    EXPECT_TRUE(cooked);
    static std::string path = dir.path().string();
    return path;
}

inline CookedScene loadSample(const std::string& name)
{
    LoadResult r = loadCookedScene(sampleDir() + "/" + name);
    EXPECT_TRUE(r.ok) << r.error;
    return r.scene;
}

// One headless context for the whole test process (creating EGL contexts repeatedly is slow).
inline tools::HeadlessContext& context()
{
    static std::string error;
    static std::unique_ptr<tools::HeadlessContext> ctx = tools::HeadlessContext::create(error);
    if (!ctx) ADD_FAILURE() << error;
    return *ctx;
}

inline Camera sampleCamera(const CookedScene& scene, float yawDegrees, float pitchDegrees, float distance = 2.6f)
{
    Camera c;
    float center[3];
    for (int i = 0; i < 3; ++i) center[i] = 0.5f * (scene.boundsMin[i] + scene.boundsMax[i]);
    float y = yawDegrees * 3.14159265f / 180.0f, p = pitchDegrees * 3.14159265f / 180.0f;
    for (int i = 0; i < 3; ++i) c.target[i] = center[i];
    c.eye[0] = center[0] + distance * std::cos(p) * std::sin(y);
    c.eye[1] = center[1] + distance * std::sin(p);
    c.eye[2] = center[2] + distance * std::cos(p) * std::cos(y);
    c.fovYDegrees = 45.0f;
    c.nearPlane = 0.1f;
    c.farPlane = 10.0f;
    return c;
}

// Why Vulkan cannot run here ("" when it can): no loader, no driver or no validation layer. The
// Vulkan tests skip with this reason, unless PPOM_REQUIRE_VULKAN=1 (scripts/test.sh, CI), where a
// machine without Vulkan fails them instead of skipping.
inline std::string vulkanMissing()
{
#ifdef PPOM_HAVE_VULKAN
    static std::string reason = [] {
        static const CookedScene empty;
        std::string error;
        VkRendererOptions options;
        options.validation = true;
        return VkRenderer::create(empty, options, error) ? std::string() : error;
    }();
    return reason;
#else
    return "this build has no Vulkan backend (no Vulkan headers)";
#endif
}

inline bool vulkanRequired()
{
    const char* required = std::getenv("PPOM_REQUIRE_VULKAN");
    return required && std::string(required) == "1";
}

// At the top of a test that needs Vulkan.
#define PPOM_SKIP_WITHOUT_VULKAN()                                                                   \
    if (!::ppom::test::vulkanMissing().empty() && !::ppom::test::vulkanRequired())                  \
    GTEST_SKIP() << ::ppom::test::vulkanMissing()

inline Image renderVulkan(const CookedScene& scene, const Camera& camera, const RenderSettings& settings, int size)
{
    Image image;
#ifdef PPOM_HAVE_VULKAN
    std::string error;
    VkRendererOptions options;
    options.validation = true;
    auto renderer = VkRenderer::create(scene, options, error);
    EXPECT_TRUE(renderer) << error;
    if (!renderer) return image;
    EXPECT_TRUE(renderer->render(camera, DirectionalLight{}, settings, size, size, &image.stats, error)) << error;
    EXPECT_TRUE(renderer->validationMessages().empty()) << renderer->validationMessages().front();
    image.width = image.height = size;
    image.rgba = renderer->readColor();
    image.depth = renderer->readDepth();
    image.zeroToOneDepth = true;
#else
    (void)scene, (void)camera, (void)settings, (void)size;
    ADD_FAILURE() << "this build has no Vulkan backend (no Vulkan headers)";
#endif
    return image;
}

// View-space depth along the camera axis (0 = empty) of a render, whichever API made it.
inline std::vector<float> viewDepthOf(const Image& image, const Camera& camera)
{
    return tools::viewDepth(image.depth, camera.nearPlane, camera.farPlane, image.zeroToOneDepth);
}

// Interior pinholes: uncovered pixels whose four neighbours are covered, as (x, y); `covered(x, y)`
// tells a pixel's coverage. On a closed shell each is the background showing through the surface.
template <typename Covered>
std::vector<std::pair<int, int>> interiorPinholes(int width, int height, Covered covered)
{
    std::vector<std::pair<int, int>> holes;
    for (int y = 1; y + 1 < height; ++y)
        for (int x = 1; x + 1 < width; ++x)
            if (!covered(x, y) && covered(x - 1, y) && covered(x + 1, y) && covered(x, y - 1) && covered(x, y + 1)) holes.push_back({x, y});
    return holes;
}

inline Image render(const CookedScene& scene, const Camera& camera, const RenderSettings& settings, int size = 256, Api api = Api::Gl)
{
    if (api == Api::Vulkan) return renderVulkan(scene, camera, settings, size);
    context();
    std::string error;
    auto renderer = GlRenderer::create(scene, error);
    EXPECT_TRUE(renderer) << error;
    Image image;
    if (!renderer) return image;
    tools::OffscreenTarget target(size, size);
    target.bind();
    EXPECT_TRUE(renderer->render(camera, DirectionalLight{}, settings, size, size, &image.stats, error)) << error;
    image.width = image.height = size;
    image.rgba = target.readColor();
    image.depth = target.readDepth();
    return image;
}

// The HLSL entry points (cross-compiled through SPIR-V) render `scene` as the GLSL ones do, for
// prism POM, classic POM and the base mesh, shadows and AO on. Stated tolerance: at most 0.5 % of
// the pixels differ by more than 2/255 in any channel; coverage identical.
inline void expectHlslMatchesGlsl(const CookedScene& scene, const Camera& camera, int size)
{
    for (Method method : {Method::Ppom, Method::Pom, Method::Base}) {
        RenderSettings glsl;
        glsl.method = method;
        glsl.shadows = glsl.ambientOcclusion = true;
        RenderSettings hlsl = glsl;
        hlsl.shaders = ShaderLanguage::Hlsl;
        Image a = render(scene, camera, glsl, size), b = render(scene, camera, hlsl, size);
        ASSERT_FALSE(b.rgba.empty());
        size_t differing = 0, coverage = 0;
        int worst = 0;
        for (size_t i = 0; i < a.rgba.size(); i += 4) {
            int d = 0;
            for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a.rgba[i + size_t(c)]) - int(b.rgba[i + size_t(c)])));
            differing += d > 2;
            worst = std::max(worst, d);
            coverage += (a.rgba[i + 3] > 0) != (b.rgba[i + 3] > 0);
        }
        EXPECT_LE(differing, a.rgba.size() / 4 / 200) << "method " << int(method) << ", worst " << worst;
        EXPECT_EQ(coverage, 0u) << "method " << int(method);
    }
}

}  // namespace ppom::test
