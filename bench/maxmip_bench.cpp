// maxmip_bench: max-mip chain generation against a memcpy of the same bytes, side by side,
// median of several runs (a ratio, since absolute times on shared machines are noise).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "cook.h"

namespace {
double seconds(const std::function<void()>& f)
{
    auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv)
{
    using namespace ppom::cook;
    int threads = argc > 1 ? std::atoi(argv[1]) : 0;
    for (int size : {4096, 8192}) {
        MipLevel image;
        image.width = image.height = size;
        image.texels.resize(size_t(size) * size_t(size));
        for (size_t i = 0; i < image.texels.size(); ++i) image.texels[i] = uint16_t((i * 2654435761u) >> 16);
        std::vector<uint16_t> copy(image.texels.size());
        std::vector<double> mip, cpy;
        size_t sink = 0;
        for (int run = 0; run < 5; ++run) {
            cpy.push_back(seconds([&] { std::memcpy(copy.data(), image.texels.data(), copy.size() * 2); }));
            MipLevel input = image;  // the chain takes ownership of level 0; copy outside the timing
            mip.push_back(seconds([&] { sink += buildMaxMip(std::move(input), Wrap::Repeat, Wrap::Repeat, threads).size(); }));
        }
        std::printf("max-mip %dx%d: %.1f ms, memcpy of the same bytes: %.1f ms, ratio %.2f (median of 5, %d threads)\n",
                    size, size, median(mip) * 1e3, median(cpy) * 1e3, median(mip) / median(cpy),
                    resolveThreads(threads));
        if (sink == 0) return 1;
    }
    return 0;
}
