// The shared core run on the CPU (cpu_trace.h) against the GPU render at the same pixels: the CPU
// executes the very functions the fragment shader runs, so hits, misses and depths must agree.
#include <random>

#include "cpu_trace.h"
#include "render_util.h"

using namespace ppom;

namespace {

struct Agreement {
    size_t pixels = 0, coverageAgrees = 0, bothHit = 0, depthClose = 0;
    double worstDistance = 0.0;
};

// Distance along the ray of the GPU's depth-buffer point at the pixel.
float gpuDistance(const Camera& c, int size, int x, int y, float depth)
{
    glm::mat4 view = glm::lookAt(glm::make_vec3(c.eye), glm::make_vec3(c.target), glm::make_vec3(c.up));
    glm::mat4 proj = glm::perspective(glm::radians(c.fovYDegrees), 1.0f, c.nearPlane, c.farPlane);
    glm::vec2 ndc((float(x) + 0.5f) / float(size) * 2.0f - 1.0f, 1.0f - (float(y) + 0.5f) / float(size) * 2.0f);
    glm::vec4 p = glm::inverse(proj * view) * glm::vec4(ndc, depth * 2.0f - 1.0f, 1.0f);
    return glm::length(glm::vec3(p) / p.w - glm::make_vec3(c.eye));
}

Agreement compare(const CookedScene& scene, const Camera& camera, const RenderSettings& s, int samples, uint32_t seed)
{
    const int size = 256;
    test::Image gpu = test::render(scene, camera, s, size);
    const Primitive& p = scene.primitives[0];
    float scale = std::abs(scene.materials[size_t(p.material)].heightScale);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> coordinate(0, size - 1);
    Agreement a;
    for (int i = 0; i < samples; ++i) {
        int x = coordinate(rng), y = coordinate(rng);
        glm::vec3 o = glm::make_vec3(camera.eye), d = test::pixelRay(camera, size, x, y);
        test::CpuHit cpu = test::traceCpu(scene, p, o, d, s);
        bool gpuHit = gpu.covered(x, y);
        ++a.pixels;
        a.coverageAgrees += cpu.hit == gpuHit;
        if (cpu.hit && gpuHit) {
            ++a.bothHit;
            double diff = std::abs(double(cpu.t) - gpuDistance(camera, size, x, y, gpu.depth[size_t(y) * size + size_t(x)]));
            a.depthClose += diff < 0.02 * scale;
            a.worstDistance = std::max(a.worstDistance, diff / scale);
        }
    }
    return a;
}

TEST(CoreOnCpu, AgreesWithTheGpuRenderAtSeededPixels)
{
    for (const char* name : {"sphere.glb", "cylinder.glb"}) {
        CookedScene scene = test::loadSample(name);
        RenderSettings s;
        for (float yaw : {20.0f, 75.0f}) {
            Camera camera = test::sampleCamera(scene, yaw, 15);
            Agreement a = compare(scene, camera, s, std::string(name) == "sphere.glb" ? 1500 : 400, uint32_t(yaw));
            std::printf("%s yaw %.0f: %zu pixels, coverage agrees %zu, both hit %zu, depth within 2%% of the height scale %zu, "
                        "worst %.4f x scale\n",
                        name, yaw, a.pixels, a.coverageAgrees, a.bothHit, a.depthClose, a.worstDistance);
            EXPECT_GE(a.coverageAgrees, a.pixels * 99 / 100) << name;
            EXPECT_GT(a.bothHit, a.pixels / 10) << name;
            EXPECT_GE(a.depthClose, a.bothHit * 99 / 100) << name;
            // The exact hit's bounds read on the GPU as on the CPU: a bound read from the wrong
            // level skips the first crossing (before the max-mip buffer: 2.6 % of the pixels
            // beyond 2 %, the worst 4.6 height scales further).
            EXPECT_LT(a.worstDistance, 0.05) << name;
        }
    }
}

}  // namespace
