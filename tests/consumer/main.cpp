// Loads a cooked file through the installed runtime and prints what an engine would upload.
#include <cstdio>

#include <ppom/gl_renderer.h>
#include <ppom/runtime.h>

int main(int argc, char** argv)
{
    if (argc != 2) return 2;
    ppom::LoadResult r = ppom::loadCookedScene(argv[1]);
    if (!r.ok) {
        std::fprintf(stderr, "Error: %s\n", r.error.c_str());
        return 1;
    }
    size_t prisms = 0;
    for (const auto& p : r.scene.primitives) prisms += p.prismCount();
    std::printf("prisms: %zu, height maps: %zu\n", prisms, r.scene.heightMaps.size());
    (void)&ppom::GlRenderer::create;  // the GL backend links too
    return prisms > 0 ? 0 : 1;
}
