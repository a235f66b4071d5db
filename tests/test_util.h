// test_util.h - helpers shared by the tests: temporary folders, a reference bilinear sampler,
// seeded random maps.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "cook.h"

namespace ppom::test {

inline std::vector<uint8_t> readBytes(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
}

inline void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes)
{
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// A fresh folder under the system temp dir, removed when the object dies.
class TempDir {
public:
    TempDir()
    {
        static int counter = 0;
        path_ = std::filesystem::temp_directory_path() /
                ("ppom-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline cook::MipLevel randomLevel(int width, int height, uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> value(0, 65535);
    cook::MipLevel level{width, height, std::vector<uint16_t>(size_t(width) * size_t(height))};
    for (auto& t : level.texels) t = uint16_t(value(rng));
    return level;
}

// Reference bilinear filter (GL conventions) in double, at UV.
inline double bilinear(const cook::MipLevel& level, cook::Wrap wrapS, cook::Wrap wrapT, double u, double v)
{
    double x = u * level.width - 0.5, y = v * level.height - 0.5;
    double fx = std::floor(x), fy = std::floor(y);
    int x0 = int(fx), y0 = int(fy);
    double ax = x - fx, ay = y - fy;
    auto texel = [&](int i, int j) {
        return double(level.texels[size_t(cook::wrapTexel(j, level.height, wrapT)) * size_t(level.width) +
                                   size_t(cook::wrapTexel(i, level.width, wrapS))]);
    };
    return (1 - ay) * ((1 - ax) * texel(x0, y0) + ax * texel(x0 + 1, y0)) +
           ay * ((1 - ax) * texel(x0, y0 + 1) + ax * texel(x0 + 1, y0 + 1));
}

}  // namespace ppom::test
