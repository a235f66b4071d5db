// load_time: ppom::loadCookedScene on each file N times, runs interleaved (run 1 of every file,
// then run 2, ...) so that the machine's load drifts alike over all files; prints the median and
// the minimum milliseconds per file. Compare files of one run with each other (a ratio): absolute
// times on a shared machine are noise. bench/bytes.sh runs it on plain, R8 and --meshopt cooks.
// Usage: load_time [-n N] FILE...   (N default 9; one warm-up load per file is not counted)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <ppom/runtime.h>

namespace {
double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// One load in milliseconds; false (with the loader's message on stderr) when the file fails.
bool timedLoad(const std::string& path, double& ms)
{
    auto t0 = std::chrono::steady_clock::now();
    ppom::LoadResult result = ppom::loadCookedScene(path);
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!result.ok) std::fprintf(stderr, "Error: %s\n", result.error.c_str());
    return result.ok;
}
}  // namespace

int main(int argc, char** argv)
{
    int runs = 9;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "-n") == 0 && i + 1 < argc) runs = std::atoi(argv[++i]);
        else files.emplace_back(argv[i]);
    }
    if (files.empty() || runs < 1) {
        std::fprintf(stderr, "usage: load_time [-n N] FILE...\n");
        return 1;
    }
    std::vector<std::vector<double>> times(files.size());
    double ms = 0.0;
    for (const std::string& file : files)  // warm-up: the page cache and the allocator
        if (!timedLoad(file, ms)) return 2;
    for (int run = 0; run < runs; ++run)
        for (size_t f = 0; f < files.size(); ++f) {
            if (!timedLoad(files[f], ms)) return 2;
            times[f].push_back(ms);
        }
    std::printf("file\tmedian_ms\tmin_ms\truns\n");
    for (size_t f = 0; f < files.size(); ++f)
        std::printf("%s\t%.3f\t%.3f\t%d\n", files[f].c_str(), median(times[f]),
                    *std::min_element(times[f].begin(), times[f].end()), runs);
    return 0;
}
