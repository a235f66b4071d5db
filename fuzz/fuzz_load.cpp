// fuzz_load.cpp - libFuzzer target for the runtime, from bytes to what a GPU backend uploads:
// loadCookedScene (with a memory budget) on arbitrary bytes, then drawLists for every primitive.
// It must never throw, never read outside its buffers (ASan), and whatever it accepts must
// satisfy every invariant runtime.h documents (validateScene, re-checked here together with the
// array sizes a renderer indexes with). Seeds: cooked outputs of every sample and test scene.
#include <cstdint>

#include <ppom/runtime.h>

#include "fuzz_util.h"

namespace {

void check(const ppom::CookedScene& scene)
{
    if (!ppom::validateScene(scene).empty()) __builtin_trap();
    for (const ppom::Primitive& p : scene.primitives) {
        if (!p.prismTriangles.empty() && p.extrusion.size() != p.positions.size()) __builtin_trap();
        if (p.material >= int(scene.materials.size())) __builtin_trap();
        const ppom::DrawLists lists = ppom::drawLists(scene, p);
        if (lists.allTriangles.size() != p.triangleCount()) __builtin_trap();
        if (lists.flatTriangles.size() + p.prismCount() != p.triangleCount()) __builtin_trap();
    }
    for (const ppom::Instance& i : scene.instances)
        if (i.primitive >= scene.primitives.size()) __builtin_trap();
    for (const ppom::Material& m : scene.materials)
        if (m.heightMap >= int(scene.heightMaps.size())) __builtin_trap();
    for (const ppom::HeightMap& map : scene.heightMaps) {
        if (map.levels.empty() || map.levels.back().width != 1 || map.levels.back().height != 1) __builtin_trap();
        for (const ppom::HeightLevel& level : map.levels)
            if (level.texels.size() != size_t(level.width) * level.height) __builtin_trap();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string path = ppom::fuzz::scratch().write("scene.gltf", data, size);
    ppom::LoadOptions options;
    options.memoryBudget = 64ull << 20;  // --memory-budget 64: well under libFuzzer's malloc limit
    ppom::LoadResult result = ppom::loadCookedScene(path, options);  // noexcept in practice: a throw is a finding
    if (result.ok) {
        check(result.scene);
    } else {
        if (result.error.find(path) == std::string::npos) __builtin_trap();  // errors name the file
        for (const std::string& problem : result.problems)
            if (problem.find(path) == std::string::npos) __builtin_trap();
        if (!result.scene.primitives.empty() || !result.scene.heightMaps.empty()) __builtin_trap();
    }
    return 0;
}
