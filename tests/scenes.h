// scenes.h - the accuracy scenes of issue 4: meshes, height maps, height ranges and views, cooked
// in-process through the real cooker into a temporary folder.
#pragma once

#include <functional>

#include "sample.h"
#include "test_util.h"

namespace ppom::test {

struct View {
    const char* name;
    float yaw, pitch, distance;
};

struct Scene {
    const char* name;
    double referenceTexelsPerEdge;  // the ground truth converges for this micro-triangle size (tested)
    std::function<samples::Mesh()> mesh;
    std::function<samples::Height()> height;
    double scale, offset;
    bool curved;  // POM cannot follow the outline
    std::vector<View> views;
};

inline std::vector<Scene> accuracyScenes()
{
    const View front{"front", 0, 5, 2.6f}, oblique{"45deg", 45, 30, 2.6f}, grazing{"grazing", 20, 82, 2.6f};
    return {
        {"sphere-bricks", 1.0, [] { return samples::uvSphere(25, 11, 1.0f); }, [] { return samples::bricks(512, 512, 8, 16); }, 0.08, -0.04, true,
         {front, oblique, grazing}},
        {"cylinder-thin", 0.25, [] { return samples::cylinder(70, 50, 0.5f, 2.0f); }, [] { return samples::thinFeatures(128, 128); }, 0.05, 0.0, true,
         {front, oblique}},
        {"torus-noise", 1.0, [] { return samples::torus(48, 24, 0.75f, 0.3f); }, [] { return samples::noise(256, 256, 7); }, 0.06, -0.03, true,
         {front, oblique, grazing}},
        {"cube-checker", 0.25, [] { return samples::cube(0.6f); }, [] { return samples::checker(128, 128, 8); }, 0.05, 0.0, false,
         {front, oblique}},
        {"plane-noise-grazing", 1.0, [] { return samples::plane(16, 1.0f); }, [] { return samples::noise(256, 256, 3); }, 0.08, 0.0, false,
         {{"grazing", 30, 8, 2.2f}, {"45deg", 30, 45, 2.2f}}},
        {"lowpoly-sphere-tall", 1.0, [] { return samples::uvSphere(12, 6, 1.0f); }, [] { return samples::bricks(256, 256, 4, 8); }, 0.3, -0.1, true,
         {front, oblique}},
    };
}

// Cooks a scene into dir/<name>.glb and returns the path.
inline std::string cookScene(const Scene& scene, const TempDir& dir)
{
    std::string source = dir.file(std::string(scene.name) + ".source.glb"), height = dir.file(std::string(scene.name) + ".png");
    cook::writeAsset(cook::meshAsset(scene.mesh(), scene.name, {0.7f, 0.5f, 0.4f}), source);
    samples::Height h = scene.height();
    cook::HeightImage image;
    image.width = h.width, image.height = h.height, image.texels = std::move(h.texels);
    cook::saveHeightImagePng(image, height);
    cook::Settings s;
    s.input = source;
    s.output = dir.file(std::string(scene.name) + ".glb");
    s.heights = {{"", height}};
    s.heightScale = scene.scale;
    s.heightOffset = scene.offset;
    cook::CookResult r = cook::cook(s);
    if (r.status != cook::Status::Ok) ADD_FAILURE() << r.message;
    return s.output;
}

}  // namespace ppom::test
