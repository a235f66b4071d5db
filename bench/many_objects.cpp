// many_objects.cpp - the many-object scene: the built-in sample sphere and textured wall as hundreds
// of instances on a floor of wall tiles receding to the horizon, drawn with every instance on
// prism POM (relief LOD off), with the relief LOD (the screen-size choice), and with every instance
// on classic POM; the first two again with hidden-fragment culling (RenderSettings::cullHiddenFragments).
// Reports the median frame CPU time of each side by side (counters compiled out),
// the instances per method, and the LOD image's error against all-prism-POM.
// Usage: many_objects [--api gl|vulkan] [--size WxH] [--frames N] [--spheres N] [--tiles N] [--images PREFIX]
//   [--lod-prism-pixels P] [--lod-pom-pixels Q] [--lod-fade-band B]: the relief LOD's thresholds and fade band
//   (RenderSettings' defaults)
//   --api: OpenGL 4.5 on llvmpipe (default) or Vulkan 1.2 on lavapipe (no validation layer: timings)
//   --images: PREFIX-prism.png, PREFIX-lod.png, PREFIX-pom.png and PREFIX-lod-diff.png
//   --cost-probe NAME: every setting drawn with that PPOM_COST_* probe (shaders/frame/ppom_fragment.h),
//   e.g. PPOM_COST_VERTEX_ONLY for the vertex stage's share; the pictures then are the probe's
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <ppom/gl_renderer.h>
#ifdef PPOM_HAVE_VULKAN
#include <ppom/vk_renderer.h>
#endif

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

// `b` appended to `a`, every index of b's re-based (height maps, materials, textures, images,
// primitives); returns the index of b's first primitive in the result.
uint32_t appendScene(CookedScene& a, const CookedScene& b)
{
    const int maps = int(a.heightMaps.size()), materials = int(a.materials.size()), textures = int(a.textures.size());
    const int images = int(a.images.size());
    const uint32_t primitives = uint32_t(a.primitives.size());
    a.heightMaps.insert(a.heightMaps.end(), b.heightMaps.begin(), b.heightMaps.end());
    for (Material m : b.materials) {
        if (m.heightMap >= 0) m.heightMap += maps;
        for (TextureSlot* slot : {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture, &m.occlusionTexture, &m.emissiveTexture})
            if (slot->texture >= 0) slot->texture += textures;
        a.materials.push_back(m);
    }
    for (Texture t : b.textures) {
        if (t.image >= 0) t.image += images;
        a.textures.push_back(t);
    }
    a.images.insert(a.images.end(), b.images.begin(), b.images.end());
    for (Primitive p : b.primitives) {
        if (p.material >= 0) p.material += materials;
        a.primitives.push_back(std::move(p));
    }
    return primitives;
}

void addInstance(CookedScene& scene, uint32_t primitive, const glm::mat4& model)
{
    Instance instance;
    instance.primitive = primitive;
    std::memcpy(instance.model, glm::value_ptr(model), sizeof instance.model);
    scene.instances.push_back(instance);
}

// The wall primitive's box, to lay its tiles flat and edge to edge.
void boxOf(const Primitive& p, glm::vec3& lo, glm::vec3& hi)
{
    lo = glm::vec3(1e30f), hi = glm::vec3(-1e30f);
    for (size_t v = 0; v < p.vertexCount(); ++v) {
        glm::vec3 x = glm::make_vec3(&p.positions[v * 3]);
        lo = glm::min(lo, x), hi = glm::max(hi, x);
    }
}

// Tiles: a floor of wall tiles, `columns` wide, receding along -z; spheres standing on it, one per
// tile until `spheres` are placed (every tile, then every other...).
CookedScene buildScene(const CookedScene& sphere, const CookedScene& wall, int tiles, int spheres, int columns)
{
    CookedScene scene = sphere;
    scene.instances.clear();
    const uint32_t wallPrimitive = appendScene(scene, wall);
    glm::vec3 lo, hi;
    boxOf(scene.primitives[wallPrimitive], lo, hi);
    // The wall faces +z (its relief along z); laid flat its face looks up (+y).
    glm::vec3 extent = hi - lo;
    float tile = std::max(extent.x, extent.y);
    glm::mat4 flat = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0)) *
                     glm::scale(glm::mat4(1.0f), glm::vec3(2.0f / tile)) * glm::translate(glm::mat4(1.0f), -0.5f * (lo + hi));
    const int rows = (tiles + columns - 1) / columns;
    for (int i = 0; i < tiles; ++i) {
        float x = 2.0f * float(i % columns) - float(columns - 1), z = -2.0f * float(i / columns);
        addInstance(scene, wallPrimitive, glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.0f, z)) * flat);
    }
    for (int i = 0; i < spheres; ++i) {
        int cell = (i * tiles / std::max(spheres, 1)) % tiles;
        float x = 2.0f * float(cell % columns) - float(columns - 1), z = -2.0f * float(cell / columns);
        addInstance(scene, 0, glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.5f, z)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.45f)));
    }
    (void)rows;
    return scene;
}

struct Frame {
    double medianCpuMs = 0.0, medianWallMs = 0.0;
    FrameStats stats;
    uint64_t timedInvocations = 0;  // the API's fragment shader invocations in a timed frame (counters off)
    compare::Render render;
    size_t covered = 0;
};

// `frames` timed frames (counters off) after an untimed one, then a counted one read back, with
// either backend (GlRenderer or VkRenderer: the same render() call); `read` returns its picture.
template <typename Renderer, typename Read>
Frame renderFrames(Renderer& renderer, Read read, const Camera& camera, const RenderSettings& s, int w, int h, int frames)
{
    std::string error;
    RenderSettings timed = s;
    timed.counters = false;
    std::vector<double> cpu, wall;
    FrameStats stats;
    for (int i = 0; i <= frames; ++i) {  // frame 0: shader compilation, not timed
        if (!renderer.render(camera, DirectionalLight{}, timed, w, h, &stats, error)) failWith(error);
        if (i > 0) cpu.push_back(stats.cpuMilliseconds), wall.push_back(stats.wallMilliseconds);
    }
    std::sort(cpu.begin(), cpu.end());
    std::sort(wall.begin(), wall.end());
    Frame f;
    f.timedInvocations = stats.pipelineFragmentInvocations;
    f.medianCpuMs = cpu[cpu.size() / 2];
    f.medianWallMs = wall[wall.size() / 2];
    if (!renderer.render(camera, DirectionalLight{}, s, w, h, &f.stats, error)) failWith(error);
    f.render = read();
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i) f.covered += f.render.covered(i);
    return f;
}

}  // namespace

int main(int argc, char** argv)
{
    int width = 512, height = 288, frames = 5, spheres = 200, tiles = 200, columns = 10;
    std::string images, api = "gl";
    RenderSettings lod;
    for (int i = 1; i + 1 < argc; i += 2) {
        std::string flag = argv[i];
        if (flag == "--api") api = argv[i + 1];
        else if (flag == "--size") std::sscanf(argv[i + 1], "%dx%d", &width, &height);
        else if (flag == "--frames") frames = std::atoi(argv[i + 1]);
        else if (flag == "--spheres") spheres = std::atoi(argv[i + 1]);
        else if (flag == "--tiles") tiles = std::atoi(argv[i + 1]);
        else if (flag == "--images") images = argv[i + 1];
        else if (flag == "--lod-prism-pixels") lod.reliefLodPrismPixels = float(std::atof(argv[i + 1]));
        else if (flag == "--lod-pom-pixels") lod.reliefLodPomPixels = float(std::atof(argv[i + 1]));
        else if (flag == "--lod-fade-band") lod.reliefLodFadeBand = float(std::atof(argv[i + 1]));
        else if (flag == "--cost-probe") lod.costProbe = argv[i + 1];
        else failWith("unknown flag " + flag);
    }
    if (width <= 0 || height <= 0 || frames <= 0 || tiles <= 0 || spheres < 0 || (api != "gl" && api != "vulkan")) failWith("bad arguments");
    char dir[] = "/tmp/ppom-many-XXXXXX";
    if (!mkdtemp(dir)) failWith("cannot make a temporary folder");
    cook::Settings cookSettings;
    cookSettings.output = dir;
    if (cook::cookBuiltinSample(cookSettings).status != cook::Status::Ok) failWith("cannot cook the built-in sample");
    LoadResult sphere = loadCookedScene(std::string(dir) + "/sphere.glb"), wall = loadCookedScene(std::string(dir) + "/textured.glb");
    if (!sphere.ok || !wall.ok) failWith(sphere.ok ? wall.error : sphere.error);
    CookedScene scene = buildScene(sphere.scene, wall.scene, tiles, spheres, columns);

    // Standing at the near edge of the floor, a little above it, looking down the rows.
    Camera camera;
    float eye[3] = {0.0f, 1.6f, 3.0f}, at[3] = {0.0f, 0.2f, -12.0f};
    std::memcpy(camera.eye, eye, sizeof eye);
    std::memcpy(camera.target, at, sizeof at);
    camera.fovYDegrees = 50.0f;
    camera.nearPlane = 0.05f;
    camera.farPlane = 200.0f;

    std::string error;
    std::function<Frame(const RenderSettings&)> draw;
    std::unique_ptr<tools::HeadlessContext> context;
    std::unique_ptr<GlRenderer> gl;
    std::unique_ptr<tools::OffscreenTarget> target;
#ifdef PPOM_HAVE_VULKAN
    std::unique_ptr<VkRenderer> vulkan;
#endif
    if (api == "gl") {
        context = tools::HeadlessContext::create(error);
        if (!context) failWith(error);
        gl = GlRenderer::create(scene, error);
        if (!gl) failWith(error);
        target = std::make_unique<tools::OffscreenTarget>(width, height);
        target->bind();
        auto read = [&] {
            return compare::Render{width, height, target->readColor(), tools::viewDepth(target->readDepth(), camera.nearPlane, camera.farPlane)};
        };
        draw = [&, read](const RenderSettings& s) { return renderFrames(*gl, read, camera, s, width, height, frames); };
    } else {
#ifdef PPOM_HAVE_VULKAN
        vulkan = VkRenderer::create(scene, {}, error);
        if (!vulkan) failWith(error);
        auto read = [&] {
            return compare::Render{width, height, vulkan->readColor(),
                                   tools::viewDepth(vulkan->readDepth(), camera.nearPlane, camera.farPlane, true)};
        };
        draw = [&, read](const RenderSettings& s) { return renderFrames(*vulkan, read, camera, s, width, height, frames); };
#else
        failWith("this build has no Vulkan backend");
#endif
    }

    RenderSettings allPrism, allPom;
    allPrism.costProbe = allPom.costProbe = lod.costProbe;
    allPrism.reliefLod = false;
    allPom.method = Method::Pom;
    allPom.reliefLod = false;
    RenderSettings allPrismCulled = allPrism, lodCulled = lod;
    allPrismCulled.cullHiddenFragments = lodCulled.cullHiddenFragments = true;
    Frame prism = draw(allPrism), chosen = draw(lod), prismCulled = draw(allPrismCulled), chosenCulled = draw(lodCulled), pom = draw(allPom);
    compare::Metrics m = compare::compareRenders(prism.render, chosen.render, 0.08);
    compare::Metrics mc = compare::compareRenders(prism.render, chosenCulled.render, 0.08);
    compare::Metrics culledPrism = compare::compareRenders(prism.render, prismCulled.render, 0.08);

    std::printf("many objects: %d spheres + %d wall tiles (%zu instances), %dx%d, %s, median of %d frames, counters off\n", spheres,
                tiles, scene.instances.size(), width, height, api == "gl" ? "OpenGL on llvmpipe" : "Vulkan on lavapipe", frames);
    if (!lod.costProbe.empty()) std::printf("cost probe %s in every setting\n", lod.costProbe.c_str());
    std::printf("%-22s %10s %8s %9s %8s %10s %6s %6s %6s %6s\n", "method", "CPU ms", "x POM", "covered", "prisms", "triangles", "ppom", "pom", "base",
                "fading");
    for (auto [name, f] : {std::pair<const char*, const Frame*>{"all prism POM", &prism}, {"relief LOD", &chosen}, {"all prism POM, culled", &prismCulled},
                           {"relief LOD, culled", &chosenCulled}, {"all classic POM", &pom}})
        std::printf("%-22s %10.1f %8.2f %9zu %8llu %10llu %6llu %6llu %6llu %6llu\n", name, f->medianCpuMs,
                    f->medianCpuMs / std::max(pom.medianCpuMs, 1e-3), f->covered, (unsigned long long)f->stats.prismsDrawn,
                    (unsigned long long)f->stats.trianglesDrawn, (unsigned long long)f->stats.instancesPrism,
                    (unsigned long long)f->stats.instancesPom, (unsigned long long)f->stats.instancesBase,
                    (unsigned long long)f->stats.instancesFading);
    // Deterministic counts of the counted frame (per covered pixel): what the time goes into.
    std::printf("%-22s %12s %12s %12s %12s %12s %12s\n", "per covered px", "invocations", "timed (API)", "shaded", "height reads", "hops", "cell tests");
    for (auto [name, f] : {std::pair<const char*, const Frame*>{"all prism POM", &prism}, {"relief LOD", &chosen}, {"all prism POM, culled", &prismCulled},
                           {"relief LOD, culled", &chosenCulled}, {"all classic POM", &pom}}) {
        double px = double(std::max<size_t>(f->covered, 1));
        std::printf("%-22s %12.2f %12.2f %12.2f %12.2f %12.2f %12.2f\n", name, double(f->stats.fragmentInvocations) / px,
                    double(f->timedInvocations) / px,
                    double(f->stats.shadedFragments) / px, double(f->stats.marchSteps) / px, double(f->stats.neighborHops) / px,
                    double(f->stats.cellTests) / px);
    }
    std::printf("relief LOD against all prism POM: %.4f mismatched px per silhouette px, PSNR %.1f dB\n", m.mismatchPerSilhouette, m.psnr);
    std::printf("relief LOD, culled, against all prism POM: %.4f mismatched px per silhouette px, PSNR %.1f dB\n", mc.mismatchPerSilhouette,
                mc.psnr);
    std::printf("all prism POM, culled, against all prism POM: %zu pixels differ in coverage, colour RMS %.6f\n", culledPrism.coverageMismatch,
                culledPrism.colorRms);
    if (!images.empty() &&
        !(tools::writeColorPng(images + "-prism.png", prism.render.rgba, width, height) &&
          tools::writeColorPng(images + "-lod.png", chosen.render.rgba, width, height) &&
          tools::writeColorPng(images + "-pom.png", pom.render.rgba, width, height) &&
          compare::writeDifferencePng(images + "-lod-diff.png", m, width, height)))
        failWith("cannot write the images " + images + "-*.png");
    std::string cleanup = std::string("rm -rf ") + dir;
    return std::system(cleanup.c_str()) == 0 ? 0 : 0;
}
