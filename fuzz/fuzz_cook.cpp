// fuzz_cook.cpp - libFuzzer target for the whole pipeline: cook() on a fuzzed glTF or GLB with a
// fuzzed height map, then the runtime's loader on what it wrote. Input layout (fuzz/make-corpus.sh
// writes seeds in it): one options byte, a 32-bit little-endian length L, L bytes of glTF, the
// rest the height map.
//
// Properties: cook() never throws; a failure has a message and leaves no output file; a success
// from an input the runtime loads writes a file that it loads too (the cooker adds no problem the
// input did not have), with every invariant validateScene checks and no more prisms than the cook
// reported. (An input the runtime refuses, e.g. a node graph with a cycle, passes through the
// cooker's JSON as it is: refusing it is the runtime's part.)
#include <cstdint>
#include <cstring>
#include <filesystem>

#include <ppom/runtime.h>

#include "cook.h"
#include "fuzz_util.h"

namespace {

namespace cook = ppom::cook;

// Options byte: bit 0 .gltf output (else .glb), 1 Draco, 2 embedded buffers, 3-4 wrap s, 5-6 wrap
// t, 7 skip degenerate triangles.
cook::Settings settingsFor(uint8_t options, const std::string& input, const std::string& height, const std::string& folder)
{
    const cook::Wrap wraps[] = {cook::Wrap::Repeat, cook::Wrap::Clamp, cook::Wrap::Mirror, cook::Wrap::Repeat};
    cook::Settings s;
    s.input = input;
    s.output = folder + ((options & 1) ? "/out.gltf" : "/out.glb");
    s.heights = {{"", height}};
    s.heightScale = 0.1;
    s.heightOffset = -0.05;
    s.dracoOutput = (options & 2) != 0;
    s.embedBuffers = (options & 4) != 0;
    s.wrapS = wraps[(options >> 3) & 3];
    s.wrapT = wraps[(options >> 5) & 3];
    s.skipDegenerate = (options & 128) != 0;
    s.threads = 1;
    s.memoryBudget = 64ull << 20;  // --memory-budget 64: well under libFuzzer's malloc limit
    return s;
}

void checkCooked(const cook::Settings& s, const cook::CookResult& r)
{
    ppom::LoadOptions options;
    options.memoryBudget = s.memoryBudget;
    if (!ppom::loadCookedScene(s.input, options).ok) return;
    ppom::LoadResult loaded = ppom::loadCookedScene(s.output, options);
    if (!loaded.ok) {
        if (!loaded.unsupported) __builtin_trap();  // the cooker wrote a file its runtime refuses
        return;
    }
    if (!ppom::validateScene(loaded.scene).empty()) __builtin_trap();
    uint64_t prisms = 0;
    for (const ppom::Primitive& p : loaded.scene.primitives) prisms += p.prismCount();
    if (prisms > r.stats.prisms) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size < 5) return 0;
    uint32_t length;
    std::memcpy(&length, data + 1, 4);
    const size_t gltfSize = std::min<size_t>(length, size - 5);
    const ppom::fuzz::ScratchDir& dir = ppom::fuzz::scratch();
    // GLB or JSON is told by the magic, a height map's format by its first bytes: names do not matter.
    const std::string input = dir.write("in.gltf", data + 5, gltfSize);
    const std::string height = dir.write("height.img", data + 5 + gltfSize, size - 5 - gltfSize);
    const std::string folder = std::filesystem::path(input).parent_path().string();
    cook::Settings s = settingsFor(data[0], input, height, folder);
    std::error_code ec;
    for (const char* name : {"/out.glb", "/out.gltf", "/out.bin"}) std::filesystem::remove(folder + name, ec);

    cook::CookResult r = cook::cook(s);  // never throws: a throw is a finding
    const bool written = std::filesystem::exists(s.output, ec);
    if (r.status != cook::Status::Ok) {
        if (r.message.empty() || written) __builtin_trap();  // an error says what, and writes nothing
        return 0;
    }
    if (!written) __builtin_trap();
    checkCooked(s, r);
    return 0;
}
