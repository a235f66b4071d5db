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
    f.switches = {s.shadows && map, s.ambientOcclusion && map, s.aoDirections, s.maxMipSkipping};
    f.tuning = {s.stepsPerTexel, s.fadeDistance, s.shadowSoftness, float(s.horizonSamples)};
    f.walk = {s.neighborTraversal, s.boundaryHull ? 1 : 0, s.exactHit ? 1 : 0, 0};
    return f;
}

}  // namespace ppom
