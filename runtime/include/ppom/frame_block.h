// ppom/frame_block.h - the shaders' blocks and buffers that the CPU fills (layouts in
// shaders/frame/ppom_resources.h and ppom_frame.h): the frame block of one draw, the max-mip
// buffer of a height map, a primitive's material streams and material block. API-free: every
// backend uploads these bytes as they are, and the CPU tracer of the tests binds them, so all run
// the frame layer on the same values.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <ppom/render.h>
#include <ppom/runtime.h>
#include <ppom_bindings.h>
#include <ppom_resources.h>

namespace ppom {

// What the frame block needs of a height map (not its texels).
struct HeightMapShape {
    int width = 1, height = 1, levels = 1;
    Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
};

inline HeightMapShape shapeOf(const HeightMap& map)
{
    return {int(map.levels[0].width), int(map.levels[0].height), int(map.levels.size()), map.wrapS, map.wrapT};
}

// What the frame block is made of. `map` may be null (no height map: flat, no relief).
struct FrameInputs {
    glm::mat4 model{1.0f};
    glm::mat4 viewProj{1.0f};
    glm::vec3 eye{0.0f};           // world space
    glm::vec3 towardLight{0.0f, 1.0f, 0.0f};  // world space, any length
    const Material* material = nullptr;
    const HeightMapShape* map = nullptr;
    const RenderSettings* settings = nullptr;  // required
    int targetHeight = 0;                      // pixels: the per-pixel AO rotation counts rows from the bottom
    int targetWidth = 0;                       // pixels: the culling phases' hit-depth buffer is row by row
    uint32_t innerHullPrisms = 0;              // prisms of an open shell (PrimitiveResources::openShell) whose inner side the boundary hull draws; 0: none
    bool hullIndexed = false;                  // the boundary hull is drawn from DrawLists::hullIndices (ppomHullSlotVertex)
    // The relief LOD's fade (RenderSettings::reliefLodFadeBand): this draw keeps the 4x4-pixel
    // blocks whose dither threshold lies in [lodDropBelow, 1 - lodDropAbove); 0, 0: every block.
    float lodDropBelow = 0.0f, lodDropAbove = 0.0f;
};

core::PpomFrame makeFrameBlock(const FrameInputs& in);

// The max-mip buffer the exact hit reads its bounds from (PPOM_BINDING_MAX_MIP; layout in
// shaders/frame/ppom_frame.h): a header of level offsets and sizes, then levels >= 1 of the chain
// as 16-bit texels, two to a word. Level 0 stays in the texture only.
std::vector<uint32_t> packMaxMip(const HeightMap& map);
// A primitive's material streams packed into one float array (bMaterialStreams), and where each
// lies: per slot (PPOM_MATERIAL_SLOTS order) the UV set it reads, COLOR_0, TANGENT; -1 absent.
struct MaterialStreams {
    std::vector<float> values;
    int slotOffset[PPOM_MATERIAL_SLOTS] = {-1, -1, -1, -1, -1};
    int colorOffset = -1, tangentOffset = -1;
};
// `material` may be null (the glTF default material: no texture, so only COLOR_0).
MaterialStreams packMaterialStreams(const Primitive& p, const Material* material);

// The material block for `material` (null: glTF's default material) over `streams`.
core::PpomMaterial makeMaterialBlock(const Material* material, const MaterialStreams& streams);

// The slots of a Material in PPOM_MATERIAL_SLOTS order.
inline const TextureSlot* materialSlot(const Material& m, int k)
{
    const TextureSlot* slots[PPOM_MATERIAL_SLOTS] = {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture,
                                                      &m.occlusionTexture, &m.emissiveTexture};
    return slots[k];
}

}  // namespace ppom
