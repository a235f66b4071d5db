// fuzz_heightmap.cpp - libFuzzer target for height-map decoding: the same bytes through
// cook::loadHeightImage once as a .png file and once as a .exr file (OpenImageIO picks the reader
// by extension and falls back to the others by content), then the max-mip chain of what decodes.
// Every failure must be a cook::CookError with a message; the decoded image must have the size
// it claims.
#include <cstdint>

#include <OpenImageIO/imageio.h>

#include "cook.h"
#include "fuzz_util.h"

namespace {

void decode(const std::string& path, size_t seed)
{
    ppom::cook::Settings settings;
    settings.memoryBudget = 16ull << 20;  // --memory-budget 16: keeps libFuzzer fast and far from its RSS limit
    try {
        ppom::cook::HeightImage image = ppom::cook::loadHeightImage(path, 0, settings);
        if (image.width <= 0 || image.height <= 0 ||
            image.texels.size() != size_t(image.width) * size_t(image.height))
            __builtin_trap();
        if (image.texels.size() <= (1u << 16)) {
            const ppom::cook::Wrap wraps[] = {ppom::cook::Wrap::Repeat, ppom::cook::Wrap::Clamp, ppom::cook::Wrap::Mirror};
            auto levels = ppom::cook::buildMaxMip({image.width, image.height, std::move(image.texels)}, wraps[seed % 3],
                                                  wraps[(seed / 3) % 3], 1);
            if (levels.back().width != 1 || levels.back().height != 1) __builtin_trap();
        }
    } catch (const ppom::cook::CookError& e) {
        if (e.message.empty()) __builtin_trap();
    }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    OIIO::attribute("threads", 1);  // deterministic, and no worker threads between inputs
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    decode(ppom::fuzz::scratch().write("height.png", data, size), size);
    decode(ppom::fuzz::scratch().write("height.exr", data, size), size + 1);
    return 0;
}
