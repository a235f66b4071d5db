// Loads a cooked file through the installed runtime and prints what an engine would upload, plus
// one call into the installed portable core (ppom::core) to show its headers are found and compile.
#include <cstdio>

#include <ppom/runtime.h>
#ifdef PPOM_CONSUMER_GL
#include <ppom/gl_renderer.h>
#endif

#include <ppom_core.h>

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
    // The slab over edge (0,0,0) -> (1,0,0) with directions leaning apart: the cooker's diagonal rule.
    bool split = ppom::core::slabSplitsBottomStartToTopEnd({0, 0, 0}, {1, 0, 0}, {-0.3f, 0, 1}, {0.3f, 0, 1});
    std::printf("core: slab split %d\n", int(split));
#ifdef PPOM_CONSUMER_GL
    (void)&ppom::GlRenderer::create;  // the GL backend links too
#endif
    return prisms > 0 ? 0 : 1;
}
