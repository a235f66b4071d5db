// util.cpp - small helpers shared by the stages.
#include <algorithm>
#include <thread>

#include <ppom/format.h>

#include "cook.h"

namespace ppom::cook {

int resolveThreads(int requested)
{
    if (requested > 0) return requested;
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

// Splits [0, count) into one contiguous range per thread. Stages write results by index, so the
// output does not depend on the thread count.
void parallelFor(size_t count, int threads, const std::function<void(size_t, size_t)>& body)
{
    size_t workers = std::min<size_t>(size_t(std::max(1, threads)), std::max<size_t>(1, count / 256));
    if (workers <= 1) {
        body(0, count);
        return;
    }
    std::vector<std::thread> pool;
    size_t chunk = (count + workers - 1) / workers;
    for (size_t w = 0; w < workers; ++w) {
        size_t begin = w * chunk, end = std::min(count, begin + chunk);
        if (begin < end) pool.emplace_back(body, begin, end);
    }
    for (auto& t : pool) t.join();
}

// An integer member in [0, 2^31), else `fallback`: Json::value() would convert 1e30 to int (UB).
int smallIntOr(const Json& object, const char* key, int fallback)
{
    auto it = object.find(key);
    if (it == object.end() || !it->is_number_integer() || it->get<int64_t>() < 0 || it->get<int64_t>() > INT32_MAX)
        return fallback;
    return int(it->get<int64_t>());
}

int wrapGltfEnum(Wrap wrap)
{
    switch (wrap) {
    case Wrap::Repeat: return format::kWrapRepeat;
    case Wrap::Clamp: return format::kWrapClampToEdge;
    case Wrap::Mirror: return format::kWrapMirroredRepeat;
    }
    return format::kWrapRepeat;
}

}  // namespace ppom::cook
