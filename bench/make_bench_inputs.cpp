// make_bench_inputs: writes the cooker benchmark's inputs into a folder: a 1,000,000-triangle
// sphere (.glb) and 4096^2 and 8192^2 16-bit brick height maps (.png).
#include <cstdio>
#include <filesystem>

#include "sample.h"

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_bench_inputs FOLDER\n");
        return 1;
    }
    namespace fs = std::filesystem;
    using namespace ppom;
    fs::path dir(argv[1]);
    fs::create_directories(dir);
    samples::Mesh mesh = samples::uvSphere(1000, 501, 1.0f);  // 2 * 1000 * 500 triangles
    cook::writeAsset(cook::meshAsset(mesh, "stone", {0.6f, 0.5f, 0.4f}), (dir / "sphere-1m.glb").string());
    for (int size : {4096, 8192}) {
        samples::Height h = samples::bricks(size, size, 64, 128);
        cook::HeightImage image;
        image.width = h.width, image.height = h.height, image.texels = std::move(h.texels);
        cook::saveHeightImagePng(image, (dir / ("bricks-" + std::to_string(size) + ".png")).string());
    }
    std::printf("%zu triangles\n", mesh.indices.size() / 3);
    return 0;
}
