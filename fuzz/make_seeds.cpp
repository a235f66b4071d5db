// make_seeds.cpp - seeds for fuzz_cook and fuzz_load, from every test scene (tests/scenes.h: the
// accuracy scenes) and the built-in sample (sphere, cylinder): each scene's mesh with its own
// height map cut down to at most 32 x 32 texels (small seeds keep libFuzzer fast), cooked by the
// real cooker. Writes OUT/cook/SCENE-OPTIONS.bin in fuzz_cook's input layout and
// OUT/load/SCENE.glb, plus an embedded .gltf and a Draco .glb of the first scene.
// Usage: ppom_fuzz_seeds OUT_DIR
#include <gtest/gtest.h>  // tests/scenes.h reports a failed cook through it

#include <cstdio>
#include <filesystem>

#include "cook.h"
#include "sample_scenes.h"
#include "scenes.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using namespace ppom;

struct SeedScene {
    std::string name;
    samples::Mesh mesh;
    samples::Height height;
    double scale, offset;
};

std::vector<SeedScene> seedScenes()
{
    std::vector<SeedScene> out;
    for (const test::Scene& s : test::accuracyScenes()) out.push_back({s.name, s.mesh(), s.height(), s.scale, s.offset});
    out.push_back({"sample-sphere", samples::uvSphere(25, 11, 1.0f), samples::bricks(512, 512, 8, 16), 0.08, -0.04});
    out.push_back({"sample-cylinder", samples::cylinder(70, 50, 0.5f, 2.0f), samples::thinFeatures(512, 512), 0.05, 0.0});
    return out;
}

// Nearest-texel copy at no more than `limit` texels a side.
cook::HeightImage shrink(const samples::Height& h, int limit)
{
    cook::HeightImage out;
    out.width = std::min(h.width, limit);
    out.height = std::min(h.height, limit);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            out.texels.push_back(h.texels[size_t(y * h.height / out.height) * size_t(h.width) + size_t(x * h.width / out.width)]);
    return out;
}

// fuzz_cook's layout: options byte, 32-bit little-endian glTF length, glTF, height map.
void writeCookSeed(const std::string& path, uint8_t options, const std::vector<uint8_t>& gltf, const std::vector<uint8_t>& height)
{
    std::vector<uint8_t> seed{options};
    for (int i = 0; i < 4; ++i) seed.push_back(uint8_t(gltf.size() >> (8 * i)));
    seed.insert(seed.end(), gltf.begin(), gltf.end());
    seed.insert(seed.end(), height.begin(), height.end());
    test::writeBytes(path, seed);
}

bool cookTo(const cook::Settings& base, const std::string& output, bool embed, bool draco)
{
    cook::Settings s = base;
    s.output = output;
    s.embedBuffers = embed;
    s.dracoOutput = draco;
    cook::CookResult r = cook::cook(s);
    if (r.status != cook::Status::Ok) std::fprintf(stderr, "ppom_fuzz_seeds: %s\n", r.message.c_str());
    return r.status == cook::Status::Ok;
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: ppom_fuzz_seeds OUT_DIR\n");
        return 2;
    }
    const fs::path out = argv[1];
    fs::create_directories(out / "cook");
    fs::create_directories(out / "load");
    test::TempDir work;
    bool ok = true, first = true;
    for (const SeedScene& scene : seedScenes()) {
        const std::string source = work.file(scene.name + ".glb"), height = work.file(scene.name + ".png");
        cook::writeAsset(cook::meshAsset(scene.mesh, scene.name, {0.7f, 0.5f, 0.4f}), source);
        cook::saveHeightImagePng(shrink(scene.height, 32), height);
        // Options: .glb; .gltf embedded with clamp wrap; Draco with mirror wrap, degenerate skipped.
        for (uint8_t options : {uint8_t(0), uint8_t(1 | 4 | 8 | 32), uint8_t(2 | 16 | 64 | 128)}) {
            if (!first && options) continue;  // every option set once, on the first scene
            writeCookSeed((out / "cook" / (scene.name + "-" + std::to_string(options) + ".bin")).string(), options,
                          test::readBytes(source), test::readBytes(height));
        }
        cook::Settings s;
        s.input = source;
        s.heights = {{"", height}};
        s.heightScale = scene.scale;
        s.heightOffset = scene.offset;
        ok &= cookTo(s, (out / "load" / (scene.name + ".glb")).string(), false, false);
        if (first) {
            ok &= cookTo(s, (out / "load" / (scene.name + "-embedded.gltf")).string(), true, false);
            ok &= cookTo(s, (out / "load" / (scene.name + "-draco.glb")).string(), false, true);
        }
        first = false;
    }
    return ok ? 0 : 1;
}
