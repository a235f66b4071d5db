// lod_thresholds.cpp - where the relief LOD may switch: the built-in sphere and textured wall drawn
// alone at distances where their relief spans a given number of pixels (what the draw plan
// measures, RenderSettings::reliefLod*), with prism POM, classic POM and the base mesh (the LOD
// off), and the error of the two cheaper methods against prism POM at each span: mismatched pixels
// per silhouette pixel and PSNR. A threshold is sound where the cheaper method's error stays under
// the bounds the relief LOD is held to (0.05 mismatched px per silhouette px, 40 dB). Eight views a
// span (yaws around the sphere, across the wall's front), mismatch summed, median PSNR.
// Usage: lod_thresholds [--size N] [--pitch DEGREES]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <ppom/gl_renderer.h>
#include <ppom/render_plan.h>

#include "compare.h"
#include "cook.h"
#include "offscreen.h"

using namespace ppom;

namespace {

[[noreturn]] void failWith(const std::string& error)
{
    std::fprintf(stderr, "Error: %s\n", error.c_str());
    std::exit(3);
}

// The camera looking at the shell's centre from direction (yaw, pitch), at the distance where the
// draw plan measures the relief at `pixels` (projectedReliefPixels; bisection on the distance).
Camera cameraForRelief(const PrimitiveResources& p, const glm::mat4& model, float yawDegrees, float pitchDegrees, float pixels, int size)
{
    const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
    glm::vec3 centre = glm::vec3(model * glm::vec4(0.5f * (p.shellMin + p.shellMax), 1.0f));
    glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    Camera camera;
    camera.fovYDegrees = 45.0f;
    auto place = [&](float distance) {
        glm::vec3 eye = centre + distance * dir;
        std::memcpy(camera.eye, glm::value_ptr(eye), sizeof camera.eye);
        std::memcpy(camera.target, glm::value_ptr(centre), sizeof camera.target);
        camera.nearPlane = 1e-3f * distance;
    };
    float near = 0.0f, far = 1e6f;
    for (int i = 0; i < 200; ++i) {
        float mid = 0.5f * (near + far);
        place(mid);
        (projectedReliefPixels(p, model, camera, size) > pixels ? near : far) = mid;
    }
    place(far);
    camera.nearPlane = 0.01f * far;
    camera.farPlane = 8.0f * far;
    return camera;
}

compare::Render draw(GlRenderer& renderer, tools::OffscreenTarget& target, const Camera& camera, Method method, int size)
{
    RenderSettings s;
    s.method = method;
    s.reliefLod = false;
    s.counters = false;
    std::string error;
    if (!renderer.render(camera, DirectionalLight{}, s, size, size, nullptr, error)) failWith(error);
    return {size, size, target.readColor(), tools::viewDepth(target.readDepth(), camera.nearPlane, camera.farPlane)};
}

}  // namespace

int main(int argc, char** argv)
{
    int size = 256;
    float pitch = 20.0f;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string flag = argv[i];
        if (flag == "--size") size = std::atoi(argv[i + 1]);
        else if (flag == "--pitch") pitch = float(std::atof(argv[i + 1]));
        else failWith("unknown flag " + flag);
    }
    if (size <= 0) failWith("bad --size");
    char dir[] = "/tmp/ppom-lod-XXXXXX";
    if (!mkdtemp(dir)) failWith("cannot make a temporary folder");
    cook::Settings cookSettings;
    cookSettings.output = dir;
    if (cook::cookBuiltinSample(cookSettings).status != cook::Status::Ok) failWith("cannot cook the built-in sample");
    std::string error;
    auto context = tools::HeadlessContext::create(error);
    if (!context) failWith(error);
    tools::OffscreenTarget target(size, size);
    target.bind();
    const float spans[] = {0.05f, 0.1f, 0.2f, 0.3f, 0.5f, 0.7f, 1.0f, 1.5f, 2.0f, 3.0f};
    std::printf("relief LOD thresholds: %dx%d, llvmpipe, pitch %.0f deg, error against prism POM (the LOD off)\n", size, size,
                double(pitch));
    std::printf("%-13s %8s %10s %12s %9s %12s %9s\n", "asset", "relief px", "silh. px", "POM mism/sil", "POM PSNR", "base mism/sil",
                "base PSNR");
    for (const char* file : {"sphere.glb", "textured.glb"}) {
        LoadResult loaded = loadCookedScene(std::string(dir) + "/" + file);
        if (!loaded.ok) failWith(loaded.error);
        auto renderer = GlRenderer::create(loaded.scene, error);
        if (!renderer) failWith(error);
        SceneResources resources = prepareScene(loaded.scene);
        const Instance& instance = loaded.scene.instances.at(0);
        const PrimitiveResources& p = resources.primitives.at(instance.primitive);
        const glm::mat4 model = glm::make_mat4(instance.model);
        for (float pixels : spans) {
            // Eight yaws (the wall: its front half-space), summed: a few-pixel object's mismatch comes in whole pixels.
            size_t silhouette = 0, pomMismatch = 0, baseMismatch = 0;
            std::vector<double> pomPsnr, basePsnr;
            for (int view = 0; view < 8; ++view) {
                float yaw = std::string(file) == "textured.glb" ? -70.0f + 20.0f * float(view) : 45.0f * float(view);
                Camera camera = cameraForRelief(p, model, yaw, pitch, pixels, size);
                compare::Render prism = draw(*renderer, target, camera, Method::Ppom, size);
                compare::Metrics pom = compare::compareRenders(prism, draw(*renderer, target, camera, Method::Pom, size), p.reliefExtent);
                compare::Metrics base = compare::compareRenders(prism, draw(*renderer, target, camera, Method::Base, size), p.reliefExtent);
                silhouette += pom.silhouettePixels;
                pomMismatch += pom.coverageMismatch, baseMismatch += base.coverageMismatch;
                pomPsnr.push_back(pom.psnr), basePsnr.push_back(base.psnr);
            }
            std::sort(pomPsnr.begin(), pomPsnr.end());
            std::sort(basePsnr.begin(), basePsnr.end());
            double per = 1.0 / double(std::max<size_t>(silhouette, 1));
            std::printf("%-13s %8.2f %10zu %12.4f %9.1f %12.4f %9.1f\n", file, double(pixels), silhouette, double(pomMismatch) * per,
                        pomPsnr[pomPsnr.size() / 2], double(baseMismatch) * per, basePsnr[basePsnr.size() / 2]);
        }
    }
    std::string cleanup = std::string("rm -rf ") + dir;
    return std::system(cleanup.c_str()) == 0 ? 0 : 0;
}
