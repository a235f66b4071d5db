// frame_block.cpp - see frame_block.h.
#include "frame_block.h"

#include <glm/gtc/type_ptr.hpp>

namespace ppom {

core::PpomFrame makeFrameBlock(const FrameInputs& in)
{
    const RenderSettings& s = *in.settings;
    const Material* m = in.material;
    const HeightMapShape* map = m && in.map ? in.map : nullptr;
    core::PpomFrame f{};
    f.model = in.model;
    f.viewProj = in.viewProj;
    f.cameraObj = glm::inverse(in.model) * glm::vec4(in.eye, 1.0f);
    // Directions go to object space by the inverse transpose's inverse transpose: the transpose.
    f.lightObj = glm::vec4(glm::normalize(glm::mat3(glm::transpose(in.model)) * glm::normalize(in.towardLight)), 0.0f);
    f.baseColor = m ? glm::make_vec4(m->baseColor) : glm::vec4(1.0f);
    if (map) {
        f.height = {m->heightScale, m->heightOffset, float(map->width), float(map->height)};
        f.uvOffsetRot = {m->uvTransform.offset[0], m->uvTransform.offset[1], m->uvTransform.rotation, 0.0f};
        f.uvScale = {m->uvTransform.scale[0], m->uvTransform.scale[1], 0.0f, 0.0f};
        f.wrap = {int(map->wrapS), int(map->wrapT), 0, 0};
    } else {
        f.height = {0.0f, 0.0f, 1.0f, 1.0f};
        f.uvScale = {1.0f, 1.0f, 0.0f, 0.0f};
    }
    f.steps = {s.minSteps, s.maxSteps, s.refinementSteps, map ? map->levels : 1};
    f.switches = {s.shadows && map, s.ambientOcclusion && map, s.aoDirections, 0};
    f.tuning = {s.stepsPerTexel, s.fadeDistance, s.shadowSoftness, float(s.horizonSamples)};
    f.walk = {s.neighborTraversal, s.boundaryHull ? 1 : 0, s.linearMarch ? 1 : 0, 0};
    return f;
}

std::vector<uint32_t> packMaxMip(const HeightMap& map)
{
    const uint32_t header = 64, slots = 32;  // the loader admits at most 17 levels
    std::vector<uint32_t> offsets(slots, 0);
    uint32_t texels = 0;
    for (size_t k = 1; k < map.levels.size() && k < slots; ++k) {
        offsets[k] = texels;
        texels += map.levels[k].width * map.levels[k].height;
    }
    std::vector<uint32_t> out(header + (texels + 1) / 2, 0);
    for (size_t k = 0; k < map.levels.size() && k < slots; ++k) {
        out[k] = offsets[k];
        out[slots + k] = (map.levels[k].width & 0xFFFFu) | (map.levels[k].height & 0xFFFFu) << 16;
    }
    for (size_t k = 1; k < map.levels.size() && k < slots; ++k)
        for (size_t i = 0; i < map.levels[k].texels.size(); ++i) {
            uint32_t at = offsets[k] + uint32_t(i);
            out[header + at / 2] |= uint32_t(map.levels[k].texels[i]) << (16 * (at & 1));
        }
    return out;
}

}  // namespace ppom
