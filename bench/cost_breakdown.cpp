// cost_breakdown: where prism POM's frame goes, stage by stage, next to classic POM's, on the
// speed-versus-error scenes (bench/bench_scenes.h), llvmpipe through OpenGL.
//
// Each stage is taken out of the frame by a cost probe (RenderSettings::costProbe, the
// PPOM_COST_* switches of shaders/frame/ppom_fragment.h) or a setting, and its cost is the frame
// CPU time that saves: stages that come first in the fragment (fetch, the rasterized prism's exit)
// by stopping the fragment after them, stages inside the trace by a cheaper stand-in. A stand-in
// changes the picture and so, a little, the work after it: each row reports its own counts and its
// coverage mismatch against the full frame, so the reader sees how far it strayed.
//
// Timings: every configuration of a scene in one renderer, compiled in a warm-up, then `rounds`
// rounds that draw each configuration once in turn (drift on a shared machine hits them all
// alike); the median per configuration. Counts: one more frame of each with the counters in.
// Writes a markdown section (the path given, default cost-breakdown.md); bench/cost_breakdown.sh
// puts it into docs/speed-vs-error.md.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>

#include <ppom/gl_renderer.h>

#include "bench_scenes.h"
#include "compare.h"
#include "offscreen.h"

using namespace ppom;
using namespace ppom::bench;

namespace {

struct Config {
    std::string name;
    RenderSettings settings;
};

struct Measured {
    double medianCpuMs = 0;
    std::vector<double> roundMs;  // frame CPU time in each round
    FrameStats counted;
    compare::Render image;
    size_t covered = 0;
};

RenderSettings withProbe(RenderSettings s, const char* probe)
{
    s.costProbe = probe;
    return s;
}

// The configurations: the full frames of both methods and each one with a stage taken out.
std::vector<Config> configs()
{
    RenderSettings ppom;  // the default: the exact first hit, no shadows, no AO
    RenderSettings pom;   // classic POM as the speed-versus-error table draws it: 1 step a texel
    pom.method = Method::Pom;
    pom.minSteps = 4;
    pom.maxSteps = 256;
    pom.stepsPerTexel = 1.0f;
    RenderSettings base;
    base.method = Method::Base;
    RenderSettings hullView = ppom, noHops = ppom, shadows = ppom, ao = ppom, pomNoRefine = pom;
    hullView.showHull = true;
    noHops.neighborTraversal = 0;
    shadows.shadows = true;
    ao.ambientOcclusion = true;
    ao.aoDirections = 4;
    pomNoRefine.refinementSteps = 0;
    return {
        {"ppom", ppom},
        {"ppom vertex only", withProbe(ppom, "PPOM_COST_VERTEX_ONLY")},
        {"ppom hull view", hullView},
        {"ppom stop at fetch", withProbe(ppom, "PPOM_COST_STOP_AT_FETCH")},
        {"ppom stop at exit", withProbe(ppom, "PPOM_COST_STOP_AT_EXIT")},
        {"ppom stop at trace", withProbe(ppom, "PPOM_COST_STOP_AT_TRACE")},
        {"ppom no hops", noHops},
        {"ppom no cell walk", withProbe(ppom, "PPOM_COST_NO_CELL_WALK")},
        {"ppom no patch solve", withProbe(ppom, "PPOM_COST_NO_PATCH_SOLVE")},
        {"ppom no emergence", withProbe(ppom, "PPOM_COST_NO_EMERGENCE")},
        {"ppom no shading", withProbe(ppom, "PPOM_COST_NO_SHADING")},
        {"ppom shadows", shadows},
        {"ppom ao4", ao},
        {"base vertex only", withProbe(base, "PPOM_COST_VERTEX_ONLY")},
        {"base no shading", withProbe(base, "PPOM_COST_NO_SHADING")},
        {"pom", pom},
        {"pom no shading", withProbe(pom, "PPOM_COST_NO_SHADING")},
        {"pom no shading no refinement", withProbe(pomNoRefine, "PPOM_COST_NO_SHADING")},
    };
}

// One stage of a breakdown: its cost as the difference of two configurations' times (the median
// over the rounds of the difference within a round). Top-level stages telescope: they add up to
// the frame. A part ("of which") is one piece of the stage above it, measured by a stand-in.
struct Stage {
    const char* name;
    const char* with;     // the configuration that has the stage
    const char* without;  // the one that does not (nullptr: the stage is all of `with`)
    bool part = false;
};

// Prism POM: a ladder that stops the fragment ever later, then the parts of the trace and of the
// shading by their stand-ins. Shadows and AO are not in the default frame: the extras are what
// they add to it.
const std::vector<Stage> kPrismStages = {
    {"frame overhead (clear, submission, the flat base triangles' vertices)", "base vertex only", nullptr},
    {"boundary hull: vertex work", "ppom vertex only", "base vertex only"},
    {"boundary hull: rasterization, fragment launch, depth write", "ppom hull view", "ppom vertex only"},
    {"prism fetch and ray setup", "ppom stop at fetch", "ppom hull view"},
    {"ray / rasterized prism: entry and exit", "ppom stop at exit", "ppom stop at fetch"},
    {"the trace after that: first hits, the walk", "ppom stop at trace", "ppom stop at exit"},
    {"of which walk hops (the prisms after the first: exits and hits)", "ppom", "ppom no hops", true},
    {"of which max-mip cell tests", "ppom no patch solve", "ppom no cell walk", true},
    {"of which bilinear patch solves (over a chord test)", "ppom", "ppom no patch solve", true},
    {"of which the search from behind the surface (open shells)", "ppom", "ppom no emergence", true},
    {"the hit: depth, material textures, BRDF", "ppom", "ppom stop at trace"},
    {"of which shading (material textures, BRDF)", "ppom", "ppom no shading", true},
};
const std::vector<Stage> kPrismExtras = {
    {"shadows (added)", "ppom shadows", "ppom"},
    {"AO, 4 directions (added)", "ppom ao4", "ppom"},
};
const std::vector<Stage> kPomStages = {
    {"frame overhead (clear, submission, base vertices)", "base vertex only", nullptr},
    {"rasterization, triangle fetch, one height read", "base no shading", "base vertex only"},
    {"march", "pom no shading no refinement", "base no shading"},
    {"secant refinement", "pom no shading", "pom no shading no refinement"},
    {"shading (material textures, BRDF)", "pom", "pom no shading"},
};

// PPOM_BENCH_CONFIGS="ppom,pom" (configuration names) draws only those, for quick A/B runs of a
// shader change: the ratio of the two is printed, no tables written.
std::vector<Config> selectedConfigs()
{
    std::vector<Config> out;
    for (const Config& c : configs())
        if (selected("PPOM_BENCH_CONFIGS", c.name, true)) out.push_back(c);
    return out;
}

std::map<std::string, Measured> measure(const CookedScene& scene, const Camera& camera, int size, int rounds)
{
    std::string error;
    auto renderer = GlRenderer::create(scene, error);
    if (!renderer) failWith(error);
    tools::OffscreenTarget target(size, size);
    target.bind();
    std::map<std::string, Measured> out;
    std::map<std::string, std::vector<double>> times;
    FrameStats stats;
    auto draw = [&](const Config& c, bool counters) {
        RenderSettings s = c.settings;
        s.counters = counters;
        if (!renderer->render(camera, DirectionalLight{}, s, size, size, &stats, error)) failWith(c.name + ": " + error);
    };
    for (const Config& c : selectedConfigs()) {  // compiles every program, and the counted frames
        draw(c, false);
        draw(c, true);
        Measured& m = out[c.name];
        m.counted = stats;
        m.image = {size, size, target.readColor(), tools::viewDepth(target.readDepth(), camera.nearPlane, camera.farPlane)};
        for (size_t i = 0; i < size_t(size) * size_t(size); ++i) m.covered += m.image.covered(i);
    }
    for (int r = 0; r < rounds; ++r)
        for (const Config& c : selectedConfigs()) {
            draw(c, false);
            times[c.name].push_back(stats.cpuMilliseconds);
        }
    for (auto& [name, t] : times) {
        out[name].roundMs = t;
        std::sort(t.begin(), t.end());
        out[name].medianCpuMs = t[t.size() / 2];
    }
    return out;
}

double perCovered(uint64_t count, const Measured& m) { return double(count) / double(std::max<size_t>(m.covered, 1)); }

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// The median over the rounds of a / b in the same round.
double medianRatio(const Measured& a, const Measured& b)
{
    std::vector<double> r;
    for (size_t i = 0; i < a.roundMs.size(); ++i) r.push_back(a.roundMs[i] / std::max(b.roundMs[i], 1e-3));
    return median(r);
}

// A stage's ms: the median over the rounds of (with - without) in the same round.
double stageMs(const Stage& s, const std::map<std::string, Measured>& m)
{
    const std::vector<double>& with = m.at(s.with).roundMs;
    std::vector<double> d;
    for (size_t r = 0; r < with.size(); ++r) d.push_back(with[r] - (s.without ? m.at(s.without).roundMs[r] : 0.0));
    return median(d);
}

// The breakdown table of one method: each stage's ms and share of the full frame, and for a
// stand-in its coverage mismatch against the full frame.
std::string stageTable(const std::vector<Stage>& stages, const std::vector<Stage>& extras, const char* full,
                       const std::map<std::string, Measured>& m, double heightScale)
{
    const Measured& whole = m.at(full);
    std::string out = "| stage | ms | share of the frame | measured as | stand-in's mismatch / silhouette px |\n|---|---|---|---|---|\n";
    double attributed = 0;
    auto row = [&](const Stage& s, bool share) {
        double ms = stageMs(s, m);
        if (share && !s.part) attributed += ms;
        bool standIn = s.without && std::string(s.without).find(" no ") != std::string::npos;  // not a ladder rung
        std::string mismatch =
            standIn ? std::to_string(compare::compareRenders(whole.image, m.at(s.without).image, heightScale).mismatchPerSilhouette).substr(0, 5) : "";
        std::string shareText = share ? std::to_string(int(std::lround(100.0 * ms / whole.medianCpuMs))) + " %" : "";
        std::string measuredAs = std::string(s.with) + (s.without ? std::string(" - ") + s.without : "");
        char line[512];
        std::snprintf(line, sizeof line, "| %s%s | %.2f | %s | %s | %s |\n", s.part ? "&nbsp;&nbsp;" : "", s.name, ms, shareText.c_str(),
                      measuredAs.c_str(), mismatch.c_str());
        out += line;
    };
    for (const Stage& s : stages) row(s, true);
    char line[256];
    std::snprintf(line, sizeof line, "| **the frame** | **%.2f** | 100 %% (stages add up to %.2f) | %s | |\n", whole.medianCpuMs, attributed, full);
    out += line;
    for (const Stage& s : extras) row(s, false);
    return out;
}

std::string countsRow(const char* scene, const char* config, const std::map<std::string, Measured>& m)
{
    const Measured& x = m.at(config);
    const FrameStats& s = x.counted;
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %s | %.2f | %.2f | %.1f | %.2f | %.2f | %.2f |\n", scene, config,
                  m.at(config).medianCpuMs, perCovered(s.fragmentInvocations, x), perCovered(s.marchSteps, x),
                  perCovered(s.cellTests, x), perCovered(s.patchSolves, x), perCovered(s.neighborHops, x));
    return line;
}

}  // namespace

int main(int argc, char** argv)
{
    std::string outMarkdown = argc > 1 ? argv[1] : "cost-breakdown.md";
    const int size = 256, rounds = 11;
    std::string error;
    auto context = tools::HeadlessContext::create(error);
    if (!context) failWith(error);
    char folder[] = "/tmp/ppom-cost-XXXXXX";
    if (!mkdtemp(folder)) failWith("cannot make a temporary folder");
    std::string md = "## Where the frame goes\n\nGenerated by `bench/cost_breakdown.sh` on " + context->renderer() + ", " +
                     std::to_string(size) + "x" + std::to_string(size) +
                     ", the 45-degree view of the table above. Each stage is taken out of the frame by a cost probe "
                     "(`RenderSettings::costProbe`, the `PPOM_COST_*` switches of `shaders/frame/ppom_fragment.h`) or a setting; "
                     "its cost is the frame CPU time that saves, the median over " +
                     std::to_string(rounds) +
                     " rounds (each draws every configuration once in turn, counters compiled out) of the difference within a round. The stages in "
                     "plain type are a ladder (each rung stops the fragment later) and add up to the frame; the parts (\"of which\") have stand-ins: no cell "
                     "walk = the hit from the segment's two ends, no patch solve = cells walked, each patch's "
                     "crossing from the chord of its two ends, no hops = the walk capped at the rasterized prism. A stand-in changes the picture, "
                     "and so a little of the work after it: its coverage mismatch against the full frame is in the last column.\n\n";
    std::string counts = "### Work per covered pixel\n\nOne frame of each with the counters in: fragment invocations, height "
                         "reads (texel fetches: 4 a patch, 1 a cell bound, 1 a march sample), max-mip cell tests, patch solves "
                         "and walk hops, per covered pixel of that frame.\n\n| scene | configuration | frame CPU ms | invocations | "
                         "height reads | cell tests | patch solves | hops |\n|---|---|---|---|---|---|---|---|\n";
    std::string summary = "| scene | ppom ms | classic POM ms | ppom / POM | largest ppom stages |\n|---|---|---|---|---|\n";
    std::string tables;
    for (const SceneSpec& spec : speedErrorScenes()) {
        if (!selected("PPOM_BENCH_SCENES", spec.name, true)) continue;
        CookedScene scene = cookScene(spec, folder);
        Camera camera = orbit(scene, 45, 30, 2.6f);
        std::map<std::string, Measured> m = measure(scene, camera, size, rounds);
        if (std::getenv("PPOM_BENCH_CONFIGS")) {  // a quick A/B run: the ratio and the counts
            if (m.count("ppom") && m.count("pom"))
                std::printf("%s ppom %.2f ms, pom %.2f ms, ppom / pom %.3f (median of per-round ratios %.3f)\n", spec.name,
                            m.at("ppom").medianCpuMs, m.at("pom").medianCpuMs, m.at("ppom").medianCpuMs / m.at("pom").medianCpuMs,
                            medianRatio(m.at("ppom"), m.at("pom")));
            for (auto& [name, x] : m) std::printf("%s", countsRow(spec.name, name.c_str(), m).c_str());
            continue;
        }
        tables += std::string("### ") + spec.name + "\n\nPrism POM:\n\n" + stageTable(kPrismStages, kPrismExtras, "ppom", m, spec.scale) +
                  "\nClassic POM (1 step a texel):\n\n" + stageTable(kPomStages, {}, "pom", m, spec.scale) + "\n";
        for (const char* c : {"ppom", "ppom no hops", "ppom no cell walk", "ppom no patch solve", "ppom no emergence", "pom"})
            counts += countsRow(spec.name, c, m);
        std::vector<std::pair<double, std::string>> largest;
        for (const Stage& s : kPrismStages)
            if (s.part) largest.push_back({stageMs(s, m), s.name + 9});  // the parts, without "of which ": what a cut aims at
        std::sort(largest.rbegin(), largest.rend());
        char line[768];
        double ppomMs = m.at("ppom").medianCpuMs, pomMs = m.at("pom").medianCpuMs;
        std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.2f | %s %d %%, %s %d %% |\n", spec.name, ppomMs, pomMs, ppomMs / pomMs,
                      largest[0].second.c_str(), int(std::lround(100 * largest[0].first / ppomMs)), largest[1].second.c_str(),
                      int(std::lround(100 * largest[1].first / ppomMs)));
        summary += line;
        std::fprintf(stderr, "%s", line);
    }
    md += summary + "\n" + tables + counts;
    std::ofstream(outMarkdown) << md;
    std::string cleanup = std::string("rm -rf ") + folder;
    return std::system(cleanup.c_str()) == 0 ? 0 : 4;
}
