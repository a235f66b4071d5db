// bench_scenes.h - the speed-versus-error scenes (bench/speed_error.cpp, bench/cost_breakdown.cpp):
// six objects with their height maps, cooked the same way, seen from the same orbit view.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <ppom/runtime.h>

#include "micromesh.h"
#include "sample.h"

namespace ppom::bench {

[[noreturn]] inline void failWith(const std::string& error)
{
    std::fprintf(stderr, "Error: %s\n", error.c_str());
    std::exit(3);
}

struct SceneSpec {
    const char* name;
    samples::Mesh mesh;
    samples::Height height;
    double scale, offset, referenceTexels;
};

// One-texel spikes on a flat base, one every 8 texels: the features a fixed-step march steps over.
inline samples::Height spikes(int width, int height)
{
    samples::Height h;
    h.width = width, h.height = height;
    h.texels.assign(size_t(width) * size_t(height), 0);
    for (int y = 4; y < height; y += 8)
        for (int x = 4; x < width; x += 8) h.texels[size_t(y) * size_t(width) + size_t(x)] = 65535;
    return h;
}

inline std::vector<SceneSpec> speedErrorScenes()
{
    return {
        {"sphere-bricks", samples::uvSphere(25, 11, 1.0f), samples::bricks(512, 512, 8, 16), 0.08, -0.04, 0.5},
        {"cylinder-thin", samples::cylinder(70, 50, 0.5f, 2.0f), samples::thinFeatures(128, 128), 0.05, 0.0, 0.25},
        {"torus-noise", samples::torus(48, 24, 0.75f, 0.3f), samples::noise(256, 256, 7), 0.06, -0.03, 0.5},
        {"lowpoly-sphere-tall", samples::uvSphere(12, 6, 1.0f), samples::bricks(256, 256, 4, 8), 0.3, -0.1, 0.5},
        // Shell about as thick as a triangle edge (edges ~0.2, relief 0.2): rays cross many prisms.
        {"torus-bricks-thick", samples::torus(32, 16, 0.75f, 0.3f), samples::bricks(256, 256, 8, 8), 0.2, -0.1, 0.5},
        // One-texel spikes: what falls between two march samples.
        {"plane-spikes", samples::plane(16, 1.0f), spikes(128, 128), 0.08, 0.0, 0.25},
    };
}

// The scene cooked into `dir` (source glTF, height PNG, cooked GLB) and loaded.
inline CookedScene cookScene(const SceneSpec& spec, const std::string& dir)
{
    std::string source = dir + "/" + spec.name + ".source.glb", height = dir + "/" + spec.name + ".png";
    cook::writeAsset(cook::meshAsset(spec.mesh, spec.name, {0.7f, 0.5f, 0.4f}), source);
    cook::HeightImage image;
    image.width = spec.height.width, image.height = spec.height.height, image.texels = spec.height.texels;
    cook::saveHeightImagePng(image, height);
    cook::Settings s;
    s.input = source;
    s.output = dir + "/" + spec.name + ".glb";
    s.heights = {{"", height}};
    s.heightScale = spec.scale;
    s.heightOffset = spec.offset;
    cook::CookResult r = cook::cook(s);
    LoadResult loaded = loadCookedScene(s.output);
    if (r.status != cook::Status::Ok || !loaded.ok) {
        std::fprintf(stderr, "Error: cannot cook %s\n", spec.name);
        std::exit(2);
    }
    return loaded.scene;
}

// The camera on an orbit about the scene's box centre (degrees; 45-degree field of view).
inline Camera orbit(const CookedScene& scene, float yaw, float pitch, float distance)
{
    Camera c;
    for (int i = 0; i < 3; ++i) c.target[i] = 0.5f * (scene.boundsMin[i] + scene.boundsMax[i]);
    float y = yaw * 3.14159265f / 180.0f, p = pitch * 3.14159265f / 180.0f;
    c.eye[0] = c.target[0] + distance * std::cos(p) * std::sin(y);
    c.eye[1] = c.target[1] + distance * std::sin(p);
    c.eye[2] = c.target[2] + distance * std::cos(p) * std::cos(y);
    c.fovYDegrees = 45.0f;
    c.nearPlane = 0.1f;
    c.farPlane = 10.0f;
    return c;
}

// PPOM_BENCH_SCENES="a,b" (scene names) and PPOM_BENCH_METHODS="ppom 1.00,exact" (substrings of
// the method labels) narrow a run for quick comparisons; the reports in docs/ are full runs.
inline bool selected(const char* variable, const std::string& name, bool exact)
{
    const char* list = std::getenv(variable);
    if (!list || !*list) return true;
    std::string all = list;
    for (size_t start = 0; start <= all.size();) {
        size_t end = std::min(all.find(',', start), all.size());
        std::string item = all.substr(start, end - start);
        if (!item.empty() && (exact ? name == item : name.find(item) != std::string::npos)) return true;
        start = end + 1;
    }
    return false;
}

}  // namespace ppom::bench
