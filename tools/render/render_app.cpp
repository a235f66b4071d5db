// render_app.cpp - the command line shared by ppom-render (a cooked glTF rendered with prism POM,
// classic POM or the base mesh) and ppom-reference (the ground truth: the displaced micro-mesh of
// the same file, rendered with the same camera, light and shading). No display: EGL on Mesa
// llvmpipe or any GPU driver. Writes colour, depth and coverage images and prints counters.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>

#include <ppom/gl_renderer.h>

#include "micromesh.h"
#include "offscreen.h"
#include "render_app.h"

namespace {

bool parseVec3(const std::string& text, float out[3])
{
    return std::sscanf(text.c_str(), "%f,%f,%f", &out[0], &out[1], &out[2]) == 3;
}

// Camera on a sphere around the scene's box: yaw/pitch in degrees, distance in box radii.
ppom::Camera orbitCamera(const ppom::CookedScene& scene, float yaw, float pitch, float distance, float fov)
{
    ppom::Camera camera;
    float center[3], radius = 0.0f;
    for (int c = 0; c < 3; ++c) {
        center[c] = 0.5f * (scene.boundsMin[c] + scene.boundsMax[c]);
        radius += 0.25f * (scene.boundsMax[c] - scene.boundsMin[c]) * (scene.boundsMax[c] - scene.boundsMin[c]);
    }
    radius = std::max(std::sqrt(radius), 1e-3f);
    float range = distance * radius / std::sin(0.5f * fov * 3.14159265f / 180.0f);
    float y = yaw * 3.14159265f / 180.0f, p = pitch * 3.14159265f / 180.0f;
    float dir[3] = {std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y)};
    for (int c = 0; c < 3; ++c) {
        camera.target[c] = center[c];
        camera.eye[c] = center[c] + range * dir[c];
    }
    camera.fovYDegrees = fov;
    camera.nearPlane = std::max(range - 2.0f * radius, range * 0.01f);
    camera.farPlane = range + 2.0f * radius;
    return camera;
}

}  // namespace

int runRenderApp(int argc, char** argv, bool reference)
{
    std::string input, colorPath, depthPath, coveragePath, method = "ppom", size = "512x512", eye, target, light;
    float yaw = 30.0f, pitch = 20.0f, distance = 1.0f, fov = 40.0f, nearPlane = 0.0f, farPlane = 0.0f;
    int frames = 1;
    bool hlsl = false;
    double texelsPerEdge = 1.0;
    ppom::RenderSettings s;
    CLI::App app{reference ? "ppom-reference: renders the ground truth of a cooked glTF (its displaced surface, micro-tessellated "
                             "below a texel) headless, with the camera, light and shading of ppom-render"
                           : "ppom-render: renders a cooked glTF headless (EGL) with prism POM, classic POM or the base mesh"};
    app.add_option("-i,--input", input, "cooked .gltf or .glb")->required();
    app.add_option("-o,--output", colorPath, "colour PNG (RGBA, alpha = coverage)");
    app.add_option("--depth", depthPath, "depth image (.exr: view-space depth along the camera axis, 0 = empty)");
    app.add_option("--coverage", coveragePath, "coverage PNG (255 where something was drawn)");
    if (reference)
        app.add_option("--texels-per-edge", texelsPerEdge, "micro-triangle edge length in height texels (default 1)");
    else
        app.add_option("--method", method, "ppom, pom or base")->check(CLI::IsMember({"ppom", "pom", "base"}));
    app.add_option("--size", size, "WIDTHxHEIGHT (default 512x512)");
    app.add_option("--orbit-yaw", yaw, "orbit camera yaw, degrees (default 30)");
    app.add_option("--orbit-pitch", pitch, "orbit camera pitch, degrees (default 20)");
    app.add_option("--orbit-distance", distance, "orbit distance in scene radii (1 fits the scene; default 1)");
    app.add_option("--eye", eye, "look-at camera position x,y,z (overrides the orbit)");
    app.add_option("--target", target, "look-at target x,y,z (with --eye; default the scene centre)");
    app.add_option("--fov", fov, "vertical field of view, degrees (default 40)");
    app.add_option("--near", nearPlane, "near clip plane, world units (default: fits the scene; set it for a camera in the shell)")
        ->check(CLI::PositiveNumber);
    app.add_option("--far", farPlane, "far clip plane, world units (default: fits the scene)")->check(CLI::PositiveNumber);
    app.add_option("--light", light, "direction toward the light x,y,z (default 0.4,0.8,0.45)");
    app.add_option("--min-steps", s.minSteps, "minimum march steps (default 8)");
    app.add_option("--max-steps", s.maxSteps, "maximum march steps (default 64)");
    app.add_option("--refinement-steps", s.refinementSteps, "secant refinement steps (default 5)");
    app.add_option("--steps-per-texel", s.stepsPerTexel, "march samples per texel of the ray's footprint (default 1)");
    app.add_option("--fade-distance", s.fadeDistance, "relief fades out approaching this distance (0: off)");
    app.add_flag("--shadows", s.shadows, "horizon soft shadows from the max-mip chain");
    app.add_flag("--ao", s.ambientOcclusion, "horizon ambient occlusion");
    app.add_option("--ao-directions", s.aoDirections, "AO directions, rotated per pixel (default 4)");
    app.add_option("--horizon-samples", s.horizonSamples, "max-mip samples per horizon (default 6)");
    app.add_option("--shadow-softness", s.shadowSoftness, "penumbra in radians (default 0.1)");
    app.add_flag("--max-mip-skip", s.maxMipSkipping, "empty-space skipping with the max-mip chain");
    app.add_option("--traverse", s.neighborTraversal, "follow rays into neighbouring prisms, up to N per fragment (default 0)");
    app.add_flag("--hlsl", hlsl, "use the HLSL shaders (cross-compiled to GLSL) instead of the GLSL ones");
    app.add_option("--frames", frames, "frames to render for the timing (median; default 1)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 1;
    }
    int width = 0, height = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0 || width > 8192 || height > 8192) {
        std::fprintf(stderr, "Error: --size %s is not WIDTHxHEIGHT\n", size.c_str());
        return 1;
    }
    if (!reference) s.method = method == "pom" ? ppom::Method::Pom : method == "base" ? ppom::Method::Base : ppom::Method::Ppom;
    s.shaders = hlsl ? ppom::ShaderSource::Hlsl : ppom::ShaderSource::Glsl;

    ppom::LoadResult loaded = ppom::loadCookedScene(input);
    if (!loaded.ok) {
        std::fprintf(stderr, "Error: %s\n", loaded.error.c_str());
        return 2;
    }
    size_t microTriangles = 0;
    if (reference) {
        if (!(texelsPerEdge > 0.0)) {
            std::fprintf(stderr, "Error: --texels-per-edge must be positive\n");
            return 1;
        }
        loaded.scene = ppom::reference::displacedMicroMesh(loaded.scene, {texelsPerEdge, 512}, &microTriangles);
        s.method = ppom::Method::Base;
        method = "reference";
    }
    ppom::Camera camera = orbitCamera(loaded.scene, yaw, pitch, distance, fov);
    if (!eye.empty()) {
        if (!parseVec3(eye, camera.eye) || (!target.empty() && !parseVec3(target, camera.target))) {
            std::fprintf(stderr, "Error: --eye/--target take x,y,z\n");
            return 1;
        }
    }
    if (nearPlane > 0.0f) camera.nearPlane = nearPlane;
    if (farPlane > 0.0f) camera.farPlane = farPlane;
    if (!(camera.nearPlane < camera.farPlane)) {
        std::fprintf(stderr, "Error: --near %g must be below --far %g\n", double(camera.nearPlane), double(camera.farPlane));
        return 1;
    }
    ppom::DirectionalLight sun;
    if (!light.empty() && !parseVec3(light, sun.towardLight)) {
        std::fprintf(stderr, "Error: --light takes x,y,z\n");
        return 1;
    }

    std::string error;
    auto context = ppom::tools::HeadlessContext::create(error);
    if (!context) {
        std::fprintf(stderr, "Error: %s\n", error.c_str());
        return 3;
    }
    auto renderer = ppom::GlRenderer::create(loaded.scene, error);
    if (!renderer) {
        std::fprintf(stderr, "Error: %s\n", error.c_str());
        return 3;
    }
    ppom::tools::OffscreenTarget targetBuffer(width, height);
    targetBuffer.bind();
    ppom::FrameStats stats;
    std::vector<double> times;
    for (int f = 0; f < std::max(1, frames); ++f) {
        if (!renderer->render(camera, sun, s, width, height, &stats, error)) {
            std::fprintf(stderr, "Error: %s\n", error.c_str());
            return 3;
        }
        times.push_back(stats.wallMilliseconds);
    }
    std::sort(times.begin(), times.end());
    std::vector<uint8_t> color = targetBuffer.readColor();
    size_t covered = 0;
    for (size_t i = 3; i < color.size(); i += 4) covered += color[i] > 0;
    if ((!colorPath.empty() && !ppom::tools::writeColorPng(colorPath, color, width, height)) ||
        (!coveragePath.empty() && !ppom::tools::writeCoveragePng(coveragePath, color, width, height)) ||
        (!depthPath.empty() &&
         !ppom::tools::writeDepthExr(depthPath, ppom::tools::viewDepth(targetBuffer.readDepth(), camera.nearPlane, camera.farPlane), width, height))) {
        std::fprintf(stderr, "Error: cannot write the output images\n");
        return 4;
    }
    std::printf("renderer: %s\n", context->renderer().c_str());
    std::printf("method: %s (%s shaders), %dx%d\n", method.c_str(), hlsl ? "HLSL" : "GLSL", width, height);
    std::printf("prisms drawn: %llu, triangles drawn: %llu\n", (unsigned long long)stats.prismsDrawn,
                (unsigned long long)stats.trianglesDrawn);
    if (reference) std::printf("micro-triangles: %zu (edges <= %.3g texels)\n", microTriangles, texelsPerEdge);
    std::printf("fragment shader invocations: %llu (pipeline statistics query: %llu)\n",
                (unsigned long long)stats.fragmentInvocations, (unsigned long long)stats.pipelineFragmentInvocations);
    std::printf("shaded fragments: %llu, covered pixels: %zu\n", (unsigned long long)stats.shadedFragments, covered);
    std::printf("march steps: %llu (%.2f per shaded fragment)\n", (unsigned long long)stats.marchSteps,
                stats.shadedFragments ? double(stats.marchSteps) / double(stats.shadedFragments) : 0.0);
    std::printf("frame time: %.2f ms (wall time to glFinish, median of %zu frames)\n", times[times.size() / 2], times.size());
    return 0;
}
