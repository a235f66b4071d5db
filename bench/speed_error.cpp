// speed_error: speed against error per scene and method, in one run on this machine's GL.
// Methods: prism POM as it is now (the shell's boundary rasterized, the ray walked through the
// prisms; linear march at several step densities, and the exact first hit), prism POM's first
// version (every prism's whole hull) for comparison, shadows and AO (4 and 8 directions); classic
// POM at several step densities; tessellated displacement (the displaced micro-mesh at several
// edge lengths down to 1 texel, drawn as plain geometry); the base mesh. Cost: median frame CPU
// time with the shader counters compiled out, over the base mesh's in the same run; counts
// (invocations, texel reads per covered pixel) from one more frame with the counters in. Memory:
// bytes per object that the method draws from (shell streams and height levels, or the mesh).
// Error: against the reference (ppom-reference's micro-mesh, 0.5 texels per edge, 0.25 for the
// thin features; finer than every tessellation drawn, so none of them is the reference itself).
// Writes a markdown table and a gnuplot data file; bench/speed_error.sh makes the plot.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <ppom/gl_renderer.h>
#ifdef PPOM_HAVE_VULKAN
#include <ppom/vk_renderer.h>
#endif

#include "bench_scenes.h"
#include "compare.h"
#include "offscreen.h"

using namespace ppom;
using namespace ppom::bench;

namespace {

struct Variant {
    std::string method, label;
    RenderSettings settings;
    double tessellationTexels = 0;  // > 0: the micro-mesh at this edge length, drawn as geometry
};

struct Frame {
    compare::Render render;
    FrameStats stats;    // of the counted frame
    double medianMs = 0; // of the uncounted ones: wall time
    double medianCpuMs = 0;  // and process CPU time (llvmpipe's threads), steadier on a shared machine
    size_t covered = 0;
};

// `frames` timed frames with the counters compiled out after an untimed warm-up, then one counted
// frame, with either backend (GlRenderer or VkRenderer: the same render() call).
template <typename Renderer>
Frame timeFrames(Renderer& renderer, const Camera& camera, const RenderSettings& s, int size, int frames)
{
    std::string error;
    Frame f;
    std::vector<double> times, cpuTimes;
    RenderSettings timed = s;
    timed.counters = false;
    FrameStats stats;
    // Frame 0 compiles the shaders: a warm-up, not timed.
    for (int i = 0; i <= frames; ++i) {
        if (!renderer.render(camera, DirectionalLight{}, timed, size, size, &stats, error)) failWith(error);
        if (i > 0) times.push_back(stats.wallMilliseconds), cpuTimes.push_back(stats.cpuMilliseconds);
    }
    std::sort(times.begin(), times.end());
    std::sort(cpuTimes.begin(), cpuTimes.end());
    f.medianMs = times[times.size() / 2];
    f.medianCpuMs = cpuTimes[cpuTimes.size() / 2];
    if (!renderer.render(camera, DirectionalLight{}, s, size, size, &f.stats, error)) failWith(error);
    return f;
}

enum class Api { Gl, Vulkan };

Frame renderFrames(const CookedScene& scene, const Camera& camera, const RenderSettings& s, int size, int frames, Api api = Api::Gl)
{
    std::string error;
    Frame f;
    if (api == Api::Gl) {
        auto renderer = GlRenderer::create(scene, error);
        if (!renderer) failWith(error);
        tools::OffscreenTarget target(size, size);
        target.bind();
        f = timeFrames(*renderer, camera, s, size, frames);
        f.render = {size, size, target.readColor(), tools::viewDepth(target.readDepth(), camera.nearPlane, camera.farPlane)};
    } else {
#ifdef PPOM_HAVE_VULKAN
        auto renderer = VkRenderer::create(scene, {}, error);  // no validation layer: timings
        if (!renderer) failWith(error);
        f = timeFrames(*renderer, camera, s, size, frames);
        f.render = {size, size, renderer->readColor(), tools::viewDepth(renderer->readDepth(), camera.nearPlane, camera.farPlane, true)};
#else
        failWith("this build has no Vulkan backend");
#endif
    }
    for (size_t i = 0; i < size_t(size) * size_t(size); ++i) f.covered += f.render.covered(i);
    return f;
}

std::vector<Variant> variants()
{
    std::vector<Variant> out;
    auto add = [&](const char* method, std::string label, RenderSettings s, double tess = 0) {
        out.push_back({method, std::move(label), s, tess});
    };
    for (float spt : {0.25f, 0.5f, 1.0f, 2.0f}) {
        RenderSettings s;
        s.minSteps = 4;
        s.maxSteps = 256;
        s.stepsPerTexel = spt;
        RenderSettings march = s;
        march.linearMarch = true;
        add("ppom-march", "ppom march " + std::to_string(spt).substr(0, 4) + " steps/texel", march);
        RenderSettings p = s;
        p.method = Method::Pom;
        add("pom", "pom " + std::to_string(spt).substr(0, 4) + " steps/texel", p);
    }
    RenderSettings d;  // the default: the exact first hit
    add("ppom-exact", "ppom exact hit", d);
    RenderSettings v1 = d;
    v1.linearMarch = true;
    v1.boundaryHull = false;
    v1.neighborTraversal = 0;
    add("ppom-v1", "ppom v1 (every hull, no walk, march)", v1);
    RenderSettings sh = d;
    sh.shadows = true;
    add("ppom-shadows", "ppom shadows", sh);
    RenderSettings a4 = d;
    a4.ambientOcclusion = true;
    a4.aoDirections = 4;
    add("ppom-ao4", "ppom AO 4 dirs", a4);
    RenderSettings a8 = a4;
    a8.aoDirections = 8;
    add("ppom-ao8", "ppom AO 8 dirs", a8);
    RenderSettings base;
    base.method = Method::Base;
    for (double texels : {16.0, 8.0, 4.0, 2.0, 1.0})
        add("tessellation", "tessellation " + std::to_string(int(texels)) + " texels/edge", base, texels);
    return out;
}

// Bytes the method reads to draw the object: the shell streams and every height level (prism
// POM, classic POM), or the mesh (positions, normals, UVs as floats, 32-bit indices).
size_t objectBytes(const CookedScene& scene, bool withHeightLevels)
{
    size_t bytes = 0;
    for (const Primitive& p : scene.primitives)
        bytes += 4 * (p.positions.size() + p.normals.size() + p.uvs.size() + p.indices.size() + p.extrusion.size() +
                      p.prismTriangles.size() + p.bounds.size() + p.neighbors.size()) + p.diagonals.size();
    if (withHeightLevels)
        for (const HeightMap& m : scene.heightMaps)
            for (const HeightLevel& l : m.levels) bytes += 2 * l.texels.size();
    return bytes;
}

// The side-by-side rows: frame CPU time of the same method and view on OpenGL (llvmpipe) and on
// Vulkan (lavapipe, no validation layer), and each API's error against the same reference (drawn
// on OpenGL).
std::string apiRows(const SceneSpec& spec, const CookedScene& scene, const Camera& camera, const Frame& reference, int size, int frames)
{
    std::string rows;
    for (const Variant& v : variants()) {
        bool wanted = v.label == "ppom exact hit" || v.label == "pom 1.00 steps/texel" || v.label == "ppom AO 4 dirs" ||
                      v.label == "tessellation 2 texels/edge";
        if (!wanted || !selected("PPOM_BENCH_METHODS", v.label, false)) continue;
        bool tessellated = v.tessellationTexels > 0;
        CookedScene drawn = tessellated ? reference::displacedMicroMesh(scene, {v.tessellationTexels, 1024, reference::MicroLayout::Uniform}) : CookedScene{};
        const CookedScene& s = tessellated ? drawn : scene;
        Frame gl = renderFrames(s, camera, v.settings, size, frames, Api::Gl);
        Frame vk = renderFrames(s, camera, v.settings, size, frames, Api::Vulkan);
        compare::Metrics mg = compare::compareRenders(reference.render, gl.render, spec.scale);
        compare::Metrics mv = compare::compareRenders(reference.render, vk.render, spec.scale);
        compare::Metrics between = compare::compareRenders(gl.render, vk.render, spec.scale);
        char row[512];
        std::snprintf(row, sizeof row, "| %s | %s | %.1f | %.1f | %.2f | %zu | %.3f | %.3f | %.2f | %.2f |\n", spec.name, v.label.c_str(),
                      gl.medianCpuMs, vk.medianCpuMs, vk.medianCpuMs / std::max(gl.medianCpuMs, 1e-3), between.coverageMismatch,
                      mg.mismatchPerSilhouette, mv.mismatchPerSilhouette, mg.psnr, mv.psnr);
        std::fputs(row, stdout);
        std::fflush(stdout);
        rows += row;
    }
    return rows;
}

}  // namespace

int main(int argc, char** argv)
{
    std::string outMarkdown = argc > 1 ? argv[1] : "speed-vs-error.md";
    std::string outData = argc > 2 ? argv[2] : "speed-vs-error.dat";
    const int size = 256, frames = 5;
    std::string error;
    auto context = tools::HeadlessContext::create(error);
    if (!context) {
        std::fprintf(stderr, "Error: %s\n", error.c_str());
        return 3;
    }
    char folder[] = "/tmp/ppom-speed-XXXXXX";
    if (!mkdtemp(folder)) return 4;
    std::vector<SceneSpec> specs = speedErrorScenes();
    std::ofstream md(outMarkdown), dat(outData);
    md << "# Speed against error\n\nGenerated by `bench/speed_error.sh` on " << context->renderer() << ", " << size << "x" << size
       << ", 45-degree view; cost = median frame CPU time (" << frames
       << " frames; the process's, so llvmpipe's rendering threads, steadier than wall time on a machine shared with other jobs) / "
          "the base mesh's in the same run; frame ms: median wall time. Error against the ground truth: the micro-mesh cut along "
          "the texel grid (`docs/accuracy.md`); tessellation draws the triangles' own uniform grid.\n\n";
    md << "| scene | method | cost (x base) | frame ms | invocations / covered px | height reads / covered px | triangles | bytes | mismatch / silhouette px | depth p95 (height scales) | PSNR dB |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    dat << "# scene method cost mismatchPerSilhouette depthP95 psnr\n";
#ifdef PPOM_HAVE_VULKAN
    const char* vulkanSwitch = std::getenv("PPOM_BENCH_VULKAN");
    bool sideBySide = !(vulkanSwitch && std::string(vulkanSwitch) == "0");
#else
    bool sideBySide = false;
#endif
    std::string sideBySideRows;
    for (const SceneSpec& spec : specs) {
        if (!selected("PPOM_BENCH_SCENES", spec.name, true)) continue;
        CookedScene scene = cookScene(spec, folder);
        Camera camera = orbit(scene, 45, 30, 2.6f);
        RenderSettings baseSettings;
        baseSettings.method = Method::Base;
        Frame reference = renderFrames(reference::displacedMicroMesh(scene, {spec.referenceTexels, 1024}), camera, baseSettings, size, 1);
        Frame base = renderFrames(scene, camera, baseSettings, size, frames);
        for (const Variant& v : variants()) {
            if (!selected("PPOM_BENCH_METHODS", v.label, false)) continue;
            // Tessellation draws the displaced micro-mesh as plain geometry; the rest draw the cooked scene.
            bool tessellated = v.tessellationTexels > 0;
            CookedScene drawn = tessellated ? reference::displacedMicroMesh(scene, {v.tessellationTexels, 1024, reference::MicroLayout::Uniform}) : CookedScene{};
            Frame f = renderFrames(tessellated ? drawn : scene, camera, v.settings, size, frames);
            compare::Metrics m = compare::compareRenders(reference.render, f.render, spec.scale);
            double cost = f.medianCpuMs / std::max(base.medianCpuMs, 1e-3);
            double covered = double(std::max<size_t>(f.covered, 1));
            size_t bytes = tessellated ? objectBytes(drawn, false) : objectBytes(scene, true);
            char row[512];
            std::snprintf(row, sizeof row, "| %s | %s | %.2f | %.1f | %.2f | %.1f | %llu | %zu | %.3f | %.4f | %.2f |\n", spec.name,
                          v.label.c_str(), cost, f.medianMs, double(f.stats.fragmentInvocations) / covered,
                          double(f.stats.marchSteps) / covered, (unsigned long long)f.stats.trianglesDrawn, bytes,
                          m.mismatchPerSilhouette, m.depthP95, m.psnr);
            md << row;
            dat << spec.name << " " << v.method << " " << cost << " " << m.mismatchPerSilhouette << " " << m.depthP95 << " " << m.psnr << "\n";
            std::fputs(row, stdout);
            std::fflush(stdout);
        }
        md << "| " << spec.name << " | base mesh | 1.00 | " << base.medianMs << " | | | | | | | |\n";
        if (sideBySide) sideBySideRows += apiRows(spec, scene, camera, reference, size, frames);
        std::fflush(stdout);
    }
    if (sideBySide) {
        md << "\n## OpenGL and Vulkan, side by side\n\nThe same views and settings, one run: OpenGL 4.5 on llvmpipe and Vulkan 1.2 on "
              "lavapipe (the same Mesa and LLVM; Vulkan without the validation layer), median frame CPU time of "
           << frames
           << " frames each with the counters compiled out. Error of each against the same reference (drawn on OpenGL); "
              "\"px differing\": coverage mismatch between the two APIs' images.\n\n";
        md << "| scene | method | GL frame CPU ms | Vulkan frame CPU ms | Vulkan / GL | px differing | GL mismatch / silhouette px | "
              "Vulkan mismatch / silhouette px | GL PSNR dB | Vulkan PSNR dB |\n";
        md << "|---|---|---|---|---|---|---|---|---|---|\n" << sideBySideRows;
    }
    std::string cleanup = std::string("rm -rf ") + folder;
    return std::system(cleanup.c_str()) == 0 ? 0 : 4;
}
