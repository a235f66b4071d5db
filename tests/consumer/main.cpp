// Loads a cooked file through the installed runtime and prints what an engine would upload, plus
// one call into the installed portable core (ppom::core) to show its headers are found and compile.
#include <cstdio>

#include <ppom/runtime.h>
#include <ppom/render_plan.h>
#ifdef PPOM_CONSUMER_GL
#include <ppom/gl_renderer.h>
#endif
#ifdef PPOM_CONSUMER_VK
#include <ppom/vk_renderer.h>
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
    // The draw plan an engine replays, from the installed neutral layer.
    ppom::SceneResources resources = ppom::prepareScene(r.scene);
    ppom::FramePlan plan = ppom::planFrame(r.scene, resources, ppom::Camera{}, ppom::DirectionalLight{}, ppom::RenderSettings{},
                                           64, 64, ppom::ClipDepth::ZeroToOne);
    std::printf("plan: %zu draws, %zu variants\n", plan.draws.size(), plan.variants.size());
#ifdef PPOM_CONSUMER_GL
    (void)&ppom::GlRenderer::create;  // the GL backend links too
#endif
#ifdef PPOM_CONSUMER_VK
    std::string error;
    auto vk = ppom::VkRenderer::create(r.scene, {}, error);
    if (!vk) {
        std::fprintf(stderr, "Error: %s\n", error.c_str());
        return 3;
    }
    if (!vk->render(ppom::Camera{}, ppom::DirectionalLight{}, ppom::RenderSettings{}, 64, 64, nullptr, error)) {
        std::fprintf(stderr, "Error: %s\n", error.c_str());
        return 3;
    }
    size_t covered = 0;
    std::vector<uint8_t> rgba = vk->readColor();
    for (size_t i = 3; i < rgba.size(); i += 4) covered += rgba[i] > 0;
    std::printf("vulkan: %zu covered pixels\n", covered);
#endif
    return prisms > 0 ? 0 : 1;
}
