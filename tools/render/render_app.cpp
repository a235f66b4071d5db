// render_app.cpp - the command line shared by ppom-render (a cooked glTF rendered with prism POM,
// classic POM or the base mesh) and ppom-reference (the ground truth: the displaced micro-mesh of
// the same file, rendered with the same camera, light and shading). No display: EGL on Mesa
// llvmpipe or any GPU driver. Writes colour, depth and coverage images and prints counters.
//
// Stages: parse the command line -> check it -> load (and, for the reference, micro-tessellate)
// -> camera and light -> one untimed warm-up frame, then the timed frames -> images -> counters.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <CLI/CLI.hpp>

#include <ppom/gl_renderer.h>
#ifdef PPOM_HAVE_VULKAN
#include <ppom/vk_renderer.h>
#endif

#include "micromesh.h"
#include "offscreen.h"
#include "ppom_cli/exit_codes.h"
#include "ppom_cli/memory_budget.h"
#include "ppom_cli/version.h"
#include "render_app.h"

namespace {

using ppom::cli::Exit;

// A failed stage: its exit class and the message for the Error: line. Thrown by the stages below
// and caught only in runRenderApp.
struct StageFailure {
    Exit exit;
    std::string message;
};

[[noreturn]] void fail(Exit exit, std::string message) { throw StageFailure{exit, std::move(message)}; }

// Everything the command line sets.
struct Options {
    bool reference = false;  // ppom-reference: render the displaced micro-mesh instead of the shell
    std::string input, colorPath, depthPath, coveragePath, method = "ppom", size = "512x512", eye, target, light, api = "gl";
    std::string reliefLod = "on";
    std::string cullHidden = "off";
    bool validation = false;  // --validation: the Vulkan validation layer, every message an error
    float yaw = 30.0f, pitch = 20.0f, distance = 1.0f, fov = 40.0f, nearPlane = 0.0f, farPlane = 0.0f;
    int frames = 1;
    bool hlsl = false;
    double texelsPerEdge = 1.0;
    std::string microLayout = "texel-grid";
    ppom::RenderSettings settings;
    ppom::LoadOptions load;     // --memory-budget
    int width = 0, height = 0;  // from size
};

bool parseVec3(const std::string& text, float out[3])
{
    return std::sscanf(text.c_str(), "%f,%f,%f", &out[0], &out[1], &out[2]) == 3;
}

// ---- command line ------------------------------------------------------------------------------

void addInputOutputOptions(CLI::App& app, Options& o)
{
    app.add_option("-i,--input", o.input, "cooked .gltf or .glb")->required();
    ppom::cli::addMemoryBudgetOption(app, o.load.memoryBudget);
    app.add_flag("--allow-external-uris", o.load.allowExternalUris,
                 "follow image URIs that leave the file's folder (a .gltf cooked into another folder points back at the input's images)");
    app.add_option("-o,--output", o.colorPath, "colour PNG (RGBA, alpha = coverage)");
    app.add_option("--depth", o.depthPath, "depth image (.exr: view-space depth along the camera axis, 0 = empty)");
    app.add_option("--coverage", o.coveragePath, "coverage PNG (255 where something was drawn)");
    if (o.reference) {
        app.add_option("--texels-per-edge", o.texelsPerEdge, "micro-triangle edge length in height texels (default 1)");
        app.add_option("--micro-layout", o.microLayout,
                       "texel-grid: each triangle cut along a grid whose nodes hold every texel centre, so every texel's height is "
                       "exact (default; spacing 1/k texel, at most --texels-per-edge); uniform: the triangle's own n x n grid, "
                       "as ppom-bake and a tessellator draw it")
            ->check(CLI::IsMember({"texel-grid", "uniform"}));
    } else
        app.add_option("--method", o.method, "ppom, pom or base")->check(CLI::IsMember({"ppom", "pom", "base"}));
    app.add_option("--size", o.size, "WIDTHxHEIGHT (default 512x512)");
}

void addCameraOptions(CLI::App& app, Options& o)
{
    app.add_option("--orbit-yaw", o.yaw, "orbit camera yaw, degrees (default 30)");
    app.add_option("--orbit-pitch", o.pitch, "orbit camera pitch, degrees (default 20)");
    app.add_option("--orbit-distance", o.distance, "orbit distance in scene radii (1 fits the scene; default 1)");
    app.add_option("--eye", o.eye, "look-at camera position x,y,z (overrides the orbit)");
    app.add_option("--target", o.target, "look-at target x,y,z (with --eye; default the scene centre)");
    app.add_option("--fov", o.fov, "vertical field of view, degrees (default 40)");
    app.add_option("--near", o.nearPlane, "near clip plane, world units (default: fits the scene; set it for a camera in the shell)")
        ->check(CLI::PositiveNumber);
    app.add_option("--far", o.farPlane, "far clip plane, world units (default: fits the scene)")->check(CLI::PositiveNumber);
    app.add_option("--light", o.light, "direction toward the light x,y,z (default 0.4,0.8,0.45)");
}

void addRenderSettingOptions(CLI::App& app, Options& o)
{
    ppom::RenderSettings& s = o.settings;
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
    app.add_option("--relief-lod", o.reliefLod,
                   "on: draw each instance by its relief's size on screen (prism POM, classic POM below "
                   "--lod-prism-pixels, the base mesh below --lod-pom-pixels; default); off: every instance with --method")
        ->check(CLI::IsMember({"on", "off"}));
    app.add_option("--lod-prism-pixels", s.reliefLodPrismPixels, "relief LOD: pixels of relief at an instance's nearest point from which prism POM draws it (default 0.25)");
    app.add_option("--lod-pom-pixels", s.reliefLodPomPixels, "relief LOD: pixels from which classic POM draws it; below, the base mesh (default 0.1)");
    app.add_option("--lod-fade-band", s.reliefLodFadeBand,
                   "relief LOD: over each threshold t, from t to t * (1 + band) pixels, the instance is drawn by both methods in "
                   "dithered 4x4-pixel blocks, so the switch does not pop (default 1; 0: a hard switch)");
    app.add_option("--cull-hidden", o.cullHidden,
                   "on: hidden-fragment culling (OpenGL and Vulkan): the prism hulls' depth first, then each pixel's nearest hull "
                   "fragment traced, then only the hull fragments in front of what that drew; the same image, for rasterizers "
                   "that test a depth-writing fragment after it ran (llvmpipe, lavapipe); off: one pass (default)")
        ->check(CLI::IsMember({"on", "off"}));
    app.add_option("--traverse", s.neighborTraversal, "hop cap of the walk into neighbouring prisms per fragment (default 64)");
    app.add_flag("--full-hulls", [&s](int64_t) { s.boundaryHull = false; },
                 "rasterize every prism's whole hull (the first version: a pixel shaded once per prism it crosses) instead of "
                 "the shell's boundary");
    app.add_flag("--linear-march", s.linearMarch,
                 "first hit by the linear march (the step options above) instead of the exact hit (max-mip traversal, "
                 "ray/bilinear patch per texel)");
    app.add_flag("--no-counters", [&s](int64_t) { s.counters = false; }, "shaders without the statistics counters (for timings)");
    app.add_flag("--hlsl", o.hlsl,
                 "use the HLSL shaders instead of the GLSL ones (OpenGL: cross-compiled to GLSL; Vulkan: HLSL compiled to SPIR-V)");
    app.add_option("--api", o.api, "graphics API: gl (OpenGL 4.5 through EGL, default) or vulkan (Vulkan 1.2, headless)")
        ->check(CLI::IsMember({"gl", "vulkan"}));
    app.add_flag("--validation", o.validation,
                 "Vulkan: the Khronos validation layer (synchronization validation too) on; any warning or error it reports "
                 "fails the render");
    app.add_option("--frames", o.frames,
                   "timed frames (the median is printed; default 1), after one untimed warm-up frame that pays for "
                   "shader compilation");
}

// Fills `o` from argv. Returns the exit status when the parser has already answered (--help,
// --version, a parse error), nothing when the render should go ahead.
std::optional<int> parseCommandLine(int argc, char** argv, Options& o)
{
    const char* tool = o.reference ? "ppom-reference" : "ppom-render";
    CLI::App app{o.reference ? "ppom-reference: renders the ground truth of a cooked glTF (its displaced surface, micro-tessellated "
                               "below a texel) headless, with the camera, light and shading of ppom-render"
                             : "ppom-render: renders a cooked glTF headless (EGL) with prism POM, classic POM or the base mesh"};
    addInputOutputOptions(app, o);
    addCameraOptions(app, o);
    addRenderSettingOptions(app, o);
    app.set_version_flag("--version", ppom::cli::versionText(tool), "print the tool and format versions");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return ppom::cli::exitStatus(app.exit(e) == 0 ? Exit::Ok : Exit::Usage);
    }
    return std::nullopt;
}

// The checks that need no file, before any work starts.
void checkOptions(Options& o)
{
    int& w = o.width;
    int& h = o.height;
    if (std::sscanf(o.size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        fail(Exit::Usage, "--size " + o.size + " is not WIDTHxHEIGHT");
    if (o.reference && !(o.texelsPerEdge > 0.0)) fail(Exit::Usage, "--texels-per-edge must be positive");
    ppom::RenderSettings& s = o.settings;
    if (!o.reference) s.method = o.method == "pom" ? ppom::Method::Pom : o.method == "base" ? ppom::Method::Base : ppom::Method::Ppom;
    s.shaders = o.hlsl ? ppom::ShaderLanguage::Hlsl : ppom::ShaderLanguage::Glsl;
    s.reliefLod = o.reliefLod == "on";
    s.cullHiddenFragments = o.cullHidden == "on";
    if (o.validation && o.api != "vulkan") fail(Exit::Usage, "--validation goes with --api vulkan");
}

// ---- scene, camera, light ----------------------------------------------------------------------

struct Scene {
    ppom::CookedScene scene;
    size_t microTriangles = 0;  // ppom-reference only
};

// The cooked file; for the reference, its displaced micro-mesh drawn as a base mesh.
Scene loadScene(Options& o)
{
    ppom::LoadResult loaded = ppom::loadCookedScene(o.input, o.load);
    if (!loaded.ok) fail(Exit::Load, loaded.error);
    Scene out;
    out.scene = std::move(loaded.scene);
    if (o.reference) {
        out.scene = ppom::reference::displacedMicroMesh(
            out.scene,
            {o.texelsPerEdge, 512, o.microLayout == "uniform" ? ppom::reference::MicroLayout::Uniform : ppom::reference::MicroLayout::TexelGrid},
            &out.microTriangles);
        o.settings.method = ppom::Method::Base;
        o.method = "reference";
    }
    return out;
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

// The orbit camera, or the look-at one of --eye/--target, with --near/--far applied.
ppom::Camera makeCamera(const Options& o, const ppom::CookedScene& scene)
{
    ppom::Camera camera = orbitCamera(scene, o.yaw, o.pitch, o.distance, o.fov);
    if (!o.eye.empty() && (!parseVec3(o.eye, camera.eye) || (!o.target.empty() && !parseVec3(o.target, camera.target))))
        fail(Exit::Usage, "--eye/--target take x,y,z");
    if (o.nearPlane > 0.0f) camera.nearPlane = o.nearPlane;
    if (o.farPlane > 0.0f) camera.farPlane = o.farPlane;
    if (!(camera.nearPlane < camera.farPlane)) {
        char message[96];
        std::snprintf(message, sizeof message, "--near %g must be below --far %g", double(camera.nearPlane), double(camera.farPlane));
        fail(Exit::Usage, message);
    }
    return camera;
}

ppom::DirectionalLight makeLight(const Options& o)
{
    ppom::DirectionalLight sun;
    if (!o.light.empty() && !parseVec3(o.light, sun.towardLight)) fail(Exit::Usage, "--light takes x,y,z");
    return sun;
}

// ---- frames, images, counters ------------------------------------------------------------------

struct Frames {
    ppom::FrameStats stats;     // of the last timed frame
    std::vector<double> times;     // wall milliseconds of the timed frames, sorted
    std::vector<double> cpuTimes;  // process CPU milliseconds of the same frames, sorted
    double median() const { return times[times.size() / 2]; }
    double cpuMedian() const { return cpuTimes[cpuTimes.size() / 2]; }
};

// One untimed warm-up frame, then max(1, --frames) timed ones into the bound framebuffer. The
// first frame pays for shader compilation and driver set-up (seconds on llvmpipe, far more than a
// frame), which is not what --frames measures. Every frame draws the same image.
template <typename Renderer>  // ppom::GlRenderer or ppom::VkRenderer
Frames renderFrames(Renderer& renderer, const Options& o, const ppom::Camera& camera, const ppom::DirectionalLight& sun)
{
    Frames frames;
    std::string error;
    if (!renderer.render(camera, sun, o.settings, o.width, o.height, &frames.stats, error)) fail(Exit::Unsupported, error);
    for (int f = 0; f < std::max(1, o.frames); ++f) {
        if (!renderer.render(camera, sun, o.settings, o.width, o.height, &frames.stats, error)) fail(Exit::Unsupported, error);
        frames.times.push_back(frames.stats.wallMilliseconds);
        frames.cpuTimes.push_back(frames.stats.cpuMilliseconds);
    }
    std::sort(frames.times.begin(), frames.times.end());
    std::sort(frames.cpuTimes.begin(), frames.cpuTimes.end());
    return frames;
}

// What the frames left, whichever API drew them: the last frame's colour and window depth (rows
// top to bottom), the depth convention, the counters and times, the device's name.
struct Rendered {
    std::vector<uint8_t> color;
    std::vector<float> depth;
    bool zeroToOneDepth = false;
    Frames frames;
    std::string renderer;
};

Rendered renderWithGl(const Options& o, const Scene& scene, const ppom::Camera& camera, const ppom::DirectionalLight& sun)
{
    std::string error;
    auto context = ppom::tools::HeadlessContext::create(error);
    if (!context) fail(Exit::Unsupported, error);
    auto renderer = ppom::GlRenderer::create(scene.scene, error);
    if (!renderer) fail(Exit::Unsupported, error);
    ppom::tools::OffscreenTarget target(o.width, o.height);
    target.bind();
    Rendered out;
    out.frames = renderFrames(*renderer, o, camera, sun);
    out.color = target.readColor();
    out.depth = target.readDepth();
    out.renderer = context->renderer() + " (OpenGL)";
    return out;
}

Rendered renderWithVulkan(const Options& o, const Scene& scene, const ppom::Camera& camera, const ppom::DirectionalLight& sun)
{
#ifdef PPOM_HAVE_VULKAN
    std::string error;
    ppom::VkRendererOptions options;
    options.validation = o.validation;
    auto renderer = ppom::VkRenderer::create(scene.scene, options, error);
    if (!renderer) fail(Exit::Unsupported, error);
    Rendered out;
    out.frames = renderFrames(*renderer, o, camera, sun);
    out.color = renderer->readColor();
    out.depth = renderer->readDepth();
    out.zeroToOneDepth = true;
    out.renderer = renderer->deviceName() + " (Vulkan" + (o.validation ? ", validation layer on: 0 messages)" : ")");
    return out;
#else
    (void)o, (void)scene, (void)camera, (void)sun;
    fail(Exit::Unsupported, "this build of ppom-render has no Vulkan backend (it was built without the Vulkan headers, libvulkan-dev)");
#endif
}

void writeImages(const Options& o, const Rendered& r, const ppom::Camera& camera)
{
    namespace tools = ppom::tools;
    if ((!o.colorPath.empty() && !tools::writeColorPng(o.colorPath, r.color, o.width, o.height)) ||
        (!o.coveragePath.empty() && !tools::writeCoveragePng(o.coveragePath, r.color, o.width, o.height)) ||
        (!o.depthPath.empty() &&
         !tools::writeDepthExr(o.depthPath, tools::viewDepth(r.depth, camera.nearPlane, camera.farPlane, r.zeroToOneDepth), o.width,
                               o.height)))
        fail(Exit::Write, "cannot write the output images");
}

void printCounters(const Options& o, const std::string& renderer, const Scene& scene, const Frames& frames, size_t covered)
{
    const ppom::FrameStats& stats = frames.stats;
    std::printf("renderer: %s\n", renderer.c_str());
    std::printf("method: %s (%s shaders), %dx%d\n", o.method.c_str(), o.hlsl ? "HLSL" : "GLSL", o.width, o.height);
    std::printf("prisms drawn: %llu, triangles drawn: %llu\n", (unsigned long long)stats.prismsDrawn,
                (unsigned long long)stats.trianglesDrawn);
    if (o.settings.reliefLod && !o.reference)
        std::printf("relief LOD: %llu instances prism POM, %llu classic POM, %llu base mesh (%llu of them fading into the next method)\n",
                    (unsigned long long)stats.instancesPrism, (unsigned long long)stats.instancesPom, (unsigned long long)stats.instancesBase,
                    (unsigned long long)stats.instancesFading);
    if (o.reference) std::printf("micro-triangles: %zu (edges <= %.3g texels)\n", scene.microTriangles, o.texelsPerEdge);
    std::printf("fragment shader invocations: %llu (pipeline statistics query: %llu)\n",
                (unsigned long long)stats.fragmentInvocations, (unsigned long long)stats.pipelineFragmentInvocations);
    std::printf("shaded fragments: %llu, covered pixels: %zu (%.2f invocations per covered pixel)\n",
                (unsigned long long)stats.shadedFragments, covered,
                covered ? double(stats.fragmentInvocations) / double(covered) : 0.0);
    std::printf("neighbour hops: %llu\n", (unsigned long long)stats.neighborHops);
    std::printf("march steps: %llu (%.2f per shaded fragment)\n", (unsigned long long)stats.marchSteps,
                stats.shadedFragments ? double(stats.marchSteps) / double(stats.shadedFragments) : 0.0);
    std::printf("frame time: %.2f ms (wall time to the frame's finish, median of %zu frames after 1 warm-up frame)\n", frames.median(),
                frames.times.size());
    std::printf("frame CPU time: %.2f ms (this process, every thread: software GL's work; median)\n", frames.cpuMedian());
}

size_t coveredPixels(const std::vector<uint8_t>& rgba)
{
    size_t covered = 0;
    for (size_t i = 3; i < rgba.size(); i += 4) covered += rgba[i] > 0;
    return covered;
}

// Everything after the command line; throws StageFailure.
void render(Options& o)
{
    checkOptions(o);
    Scene scene = loadScene(o);
    ppom::Camera camera = makeCamera(o, scene.scene);
    ppom::DirectionalLight sun = makeLight(o);

    Rendered r = o.api == "vulkan" ? renderWithVulkan(o, scene, camera, sun) : renderWithGl(o, scene, camera, sun);
    writeImages(o, r, camera);
    printCounters(o, r.renderer, scene, r.frames, coveredPixels(r.color));
}

}  // namespace

int runRenderApp(int argc, char** argv, bool reference)
{
    Options options;
    options.reference = reference;
    if (std::optional<int> answered = parseCommandLine(argc, argv, options)) return *answered;
    try {
        render(options);
    } catch (const StageFailure& failure) {
        std::fprintf(stderr, "Error: %s\n", failure.message.c_str());
        return ppom::cli::exitStatus(failure.exit);
    }
    return ppom::cli::exitStatus(Exit::Ok);
}
