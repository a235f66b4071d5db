// fuzz_util.h - what the libFuzzer targets share: the loaders take file paths, so each input is
// written to a file in a private per-process folder (removed at exit). The folder holds nothing
// else, so a URI in the input can only reach the input itself or fail.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace ppom::fuzz {

class ScratchDir {
public:
    ScratchDir()
    {
        path_ = std::filesystem::temp_directory_path() / ("ppom-fuzz-" + std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    // Writes the bytes to `name` in the folder (replacing it) and returns the file's path.
    std::string write(const std::string& name, const uint8_t* data, size_t size) const
    {
        std::string file = (path_ / name).string();
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
        if (!out) std::abort();  // a harness problem, not a finding
        return file;
    }

private:
    std::filesystem::path path_;
};

// One folder per process (libFuzzer's -fork/-jobs workers are separate processes).
inline const ScratchDir& scratch()
{
    static const ScratchDir dir;
    return dir;
}

}  // namespace ppom::fuzz
