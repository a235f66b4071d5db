// load_time: ppom::loadCookedScene on each file N times, runs interleaved (run 1 of every file,
// then run 2, ...) so that the machine's load drifts alike over all files; prints the median and
// the minimum milliseconds per file. Compare files of one run with each other (a ratio): absolute
// times on a shared machine are noise. bench/bytes.sh runs it on plain, R8 and --meshopt cooks.
// --draw-lists also times ppom::drawLists over every primitive after each load (what a backend
// derives at upload: the boundary hull's index buffer, the flat triangles), reported on its own.
// Usage: load_time [-n N] [--draw-lists] FILE...   (N default 9; one warm-up load per file is not counted)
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

double msSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// One load in milliseconds, and the draw lists of every primitive after it (0 without
// `drawLists`); false (with the loader's message on stderr) when the file fails.
bool timedLoad(const std::string& path, bool drawLists, double& ms, double& listsMs)
{
    auto t0 = std::chrono::steady_clock::now();
    ppom::LoadResult result = ppom::loadCookedScene(path);
    ms = msSince(t0);
    listsMs = 0.0;
    if (!result.ok) {
        std::fprintf(stderr, "Error: %s\n", result.error.c_str());
        return false;
    }
    if (drawLists) {
        t0 = std::chrono::steady_clock::now();
        for (const ppom::Primitive& p : result.scene.primitives) ppom::drawLists(result.scene, p);
        listsMs = msSince(t0);
    }
    return true;
}
}  // namespace

int main(int argc, char** argv)
{
    int runs = 9;
    bool drawLists = false;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "-n") == 0 && i + 1 < argc) runs = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--draw-lists") == 0) drawLists = true;
        else files.emplace_back(argv[i]);
    }
    if (files.empty() || runs < 1) {
        std::fprintf(stderr, "usage: load_time [-n N] [--draw-lists] FILE...\n");
        return 1;
    }
    std::vector<std::vector<double>> times(files.size()), listTimes(files.size());
    double ms = 0.0, listsMs = 0.0;
    for (const std::string& file : files)  // warm-up: the page cache and the allocator
        if (!timedLoad(file, drawLists, ms, listsMs)) return 2;
    for (int run = 0; run < runs; ++run)
        for (size_t f = 0; f < files.size(); ++f) {
            if (!timedLoad(files[f], drawLists, ms, listsMs)) return 2;
            times[f].push_back(ms);
            listTimes[f].push_back(listsMs);
        }
    std::printf(drawLists ? "file\tmedian_ms\tmin_ms\truns\tdraw_lists_median_ms\tdraw_lists_min_ms\n" : "file\tmedian_ms\tmin_ms\truns\n");
    for (size_t f = 0; f < files.size(); ++f) {
        std::printf("%s\t%.3f\t%.3f\t%d", files[f].c_str(), median(times[f]), *std::min_element(times[f].begin(), times[f].end()),
                    runs);
        if (drawLists)
            std::printf("\t%.3f\t%.3f", median(listTimes[f]), *std::min_element(listTimes[f].begin(), listTimes[f].end()));
        std::printf("\n");
    }
    return 0;
}
