// replay_main.cpp - a libFuzzer target's LLVMFuzzerTestOneInput run on fixed files, with no
// fuzzing engine: the deterministic half of fuzzing. CTest runs each target this way over its
// reproducers (fuzz/regressions/TARGET), the campaign's minimized corpus (fuzz/corpus/TARGET)
// and the generated seeds, in the normal build and under ASan + UBSan, so a fixed finding that
// comes back fails CI every time. The targets signal a broken property with __builtin_trap.
//
// Usage: replay_TARGET PATH...   (files, or folders read recursively, in sorted order)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

#if defined(__SANITIZE_ADDRESS__)
#define PPOM_REPLAY_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PPOM_REPLAY_UNDER_ASAN 1
#endif
#endif

#ifndef PPOM_REPLAY_UNDER_ASAN
// libFuzzer stops on any single allocation over its malloc limit (2 GiB in fuzz/run-fuzzers.sh);
// replaying without it, the same finding must fail too: operator new over 1 GiB aborts. Under
// ASan, ASAN_OPTIONS=max_allocation_size_mb does it (set by CTest) and ASan's new must stay.
namespace {
constexpr size_t kAllocationLimit = size_t(1) << 30;
void* allocate(size_t size)
{
    if (size > kAllocationLimit) {
        std::fprintf(stderr, "replay: FINDING: one allocation of %zu bytes (over the 1 GiB limit)\n", size);
        std::abort();
    }
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
}  // namespace
void* operator new(size_t size) { return allocate(size); }
void* operator new[](size_t size) { return allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
#endif

namespace {

std::vector<std::string> inputFiles(int argc, char** argv)
{
    namespace fs = std::filesystem;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        const fs::path path = argv[i];
        if (fs::is_regular_file(path)) {
            files.push_back(path.string());
        } else if (fs::is_directory(path)) {
            std::vector<std::string> found;
            for (const auto& entry : fs::recursive_directory_iterator(path))
                if (entry.is_regular_file()) found.push_back(entry.path().string());
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        } else {
            std::fprintf(stderr, "replay: %s: no such file or folder\n", argv[i]);
            std::exit(2);
        }
    }
    return files;
}

}  // namespace

int main(int argc, char** argv)
{
    const std::vector<std::string> files = inputFiles(argc, argv);
    if (files.empty()) {
        std::fprintf(stderr, "replay: no inputs (a replay of nothing proves nothing)\n");
        return 2;
    }
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    for (const std::string& file : files) {
        std::ifstream in(file, std::ios::binary);
        const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        // Named before it runs: a crash or sanitizer report follows the name of its input.
        std::fprintf(stderr, "replay: %s (%zu bytes)\n", file.c_str(), bytes.size());
        LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    }
    std::printf("replay: %zu inputs, no finding\n", files.size());
    return 0;
}
