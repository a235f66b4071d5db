// frame_block.cpp - see frame_block.h.
#include <ppom/frame_block.h>

#include <cmath>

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
        f.uvScale = {m->uvTransform.scale[0], m->uvTransform.scale[1], in.lodDropBelow, in.lodDropAbove};
        f.wrap = {int(map->wrapS), int(map->wrapT), in.targetWidth, 0};
    } else {
        f.height = {0.0f, 0.0f, 1.0f, 1.0f};
        f.uvScale = {1.0f, 1.0f, in.lodDropBelow, in.lodDropAbove};
        f.wrap = {0, 0, in.targetWidth, 0};
    }
    f.steps = {s.minSteps, s.maxSteps, s.refinementSteps, map ? map->levels : 1};
    f.switches = {s.shadows && map, s.ambientOcclusion && map, s.aoDirections, in.targetHeight};
    f.tuning = {s.stepsPerTexel, s.fadeDistance, s.shadowSoftness, float(s.horizonSamples)};
    f.walk = {s.neighborTraversal, s.boundaryHull ? (in.hullIndexed ? 2 : 1) : 0, s.linearMarch ? 1 : 0, s.boundaryHull ? int(in.innerHullPrisms) : 0};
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

MaterialStreams packMaterialStreams(const Primitive& p, const Material* material)
{
    MaterialStreams out;
    std::vector<int> setOffset(p.texCoords.size(), -1);
    auto append = [&](const std::vector<float>& v) {
        int at = int(out.values.size());
        out.values.insert(out.values.end(), v.begin(), v.end());
        return at;
    };
    if (material)
        for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) {
            const TextureSlot* slot = materialSlot(*material, k);
            size_t set = size_t(slot->texCoord);
            if (slot->texture < 0 || set >= p.texCoords.size() || p.texCoords[set].empty()) continue;  // UV 0
            if (setOffset[set] < 0) setOffset[set] = append(p.texCoords[set]);  // a set shared by slots is stored once
            out.slotOffset[k] = setOffset[set];
        }
    if (!p.colors.empty()) out.colorOffset = append(p.colors);
    if (!p.tangents.empty() && material && material->normalTexture.texture >= 0) out.tangentOffset = append(p.tangents);
    return out;
}

// KHR_texture_transform as a 3x2 matrix T * R * S: rows (a, b, c) with u' = a u + b v + c (the
// extension's rotation turns UVs clockwise in image space: u' = cos u + sin v, v' = -sin u + cos v).
static void uvRows(const UvTransform& t, glm::vec4& row0, glm::vec4& row1)
{
    float c = std::cos(t.rotation), s = std::sin(t.rotation);
    row0 = {c * t.scale[0], s * t.scale[1], t.offset[0], 0.0f};
    row1 = {-s * t.scale[0], c * t.scale[1], t.offset[1], 0.0f};
}

core::PpomMaterial makeMaterialBlock(const Material* material, const MaterialStreams& streams)
{
    static const Material kDefault;  // glTF 2.0's default material
    const Material& m = material ? *material : kDefault;
    core::PpomMaterial b{};
    b.baseColor = glm::make_vec4(m.baseColor);
    b.emissive = {m.emissive[0], m.emissive[1], m.emissive[2], m.alphaMode == AlphaMode::Mask ? m.alphaCutoff : -1.0f};
    b.pbr = {m.metallic, m.roughness, m.normalTexture.scale, m.occlusionTexture.texture >= 0 ? m.occlusionTexture.scale : 0.0f};
    int textured = 0;
    for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) textured |= materialSlot(m, k)->texture >= 0 ? 1 << k : 0;
    b.flags = {int(m.alphaMode), m.doubleSided ? 1 : 0, m.normalTexture.texture >= 0 ? 1 : 0, textured};
    b.streams = {streams.slotOffset[0], streams.slotOffset[1], streams.slotOffset[2], streams.slotOffset[3]};
    b.streams2 = {streams.slotOffset[4], streams.colorOffset, streams.tangentOffset, 0};
    for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) uvRows(materialSlot(m, k)->transform, b.uvRow[2 * k], b.uvRow[2 * k + 1]);
    return b;
}

}  // namespace ppom
