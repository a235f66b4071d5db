// ppom/bindings.h - the shader pack's resource table (shaders/frame/ppom_bindings.h) as data, for
// backends that build their binding layouts from it (the Vulkan backend's descriptor set layouts)
// and for tools. The build checks every SPIR-V module against the same table
// (scripts/binding-table.py) and installs it as share/ppom/shaders/ppom_bindings.json.
#pragma once

#include <ppom_bindings.h>

namespace ppom {

enum class ResourceKind {
    UniformBlock,     // std140 uniform block (Vulkan: uniform buffer; D3D12: CBV, register b)
    ReadOnlyBuffer,   // std430 read-only array (Vulkan: storage buffer; D3D12: SRV, register t)
    ReadWriteBuffer,  // std430 array written atomically (Vulkan: storage buffer; D3D12: UAV, register u)
    Texture           // sampled 2D texture (Vulkan: combined image sampler; D3D12: SRV t + sampler s)
};

struct ResourceBinding {
    const char* name;  // the shader variable (GLSL and HLSL alike)
    int set, binding;  // Vulkan set/binding; D3D12 register space/index
    int glBinding;     // OpenGL binding point in its kind's namespace
    ResourceKind kind;
    const char* filledBy;  // where its contents come from
};

#define PPOM_RESOURCE(name, R, kind, filledBy) {name, PPOM_SET_##R, PPOM_BINDING_##R, PPOM_GL_##R, ResourceKind::kind, filledBy}
inline constexpr ResourceBinding kResourceBindings[] = {
    PPOM_RESOURCE("ppomFrame", FRAME, UniformBlock, "Draw::frame (planFrame; makeFrameBlock)"),
    PPOM_RESOURCE("uHeightMap", HEIGHT_MAP, Texture, "CookedScene::heightMaps[Draw::heightMap], every level; heightMapSampler"),
    PPOM_RESOURCE("bMaxMip", MAX_MIP, ReadOnlyBuffer, "SceneResources::maxMip[Draw::heightMap] (packMaxMip)"),
    PPOM_RESOURCE("bCounters", COUNTERS, ReadWriteBuffer, "4 zeroed uints per frame; readShaderCounters"),
    PPOM_RESOURCE("bTriangleList", TRIANGLE_LIST, ReadOnlyBuffer, "PrimitiveBuffer::AllTriangles or FlatTriangles (Pass::triangles)"),
    PPOM_RESOURCE("uNearestHullDepth", NEAREST_HULL_DEPTH, Texture, "the depth after Phase::HullDepth (Pass::phase; FramePlan::cullHiddenFragments)"),
    PPOM_RESOURCE("uFirstPassDepth", FIRST_PASS_DEPTH, Texture, "the depth after Phase::Main (Pass::phase; FramePlan::cullHiddenFragments)"),
    PPOM_RESOURCE("bHitDepth", HIT_DEPTH, ReadWriteBuffer, "width x height uints, 0x3F800000 (1.0f) before each culling frame (FramePlan::cullHiddenFragments)"),
    PPOM_RESOURCE("bPositions", POSITIONS, ReadOnlyBuffer, "PrimitiveBuffer::Positions"),
    PPOM_RESOURCE("bExtrusion", EXTRUSION, ReadOnlyBuffer, "PrimitiveBuffer::Extrusion"),
    PPOM_RESOURCE("bUvs", UVS, ReadOnlyBuffer, "PrimitiveBuffer::Uvs"),
    PPOM_RESOURCE("bIndices", INDICES, ReadOnlyBuffer, "PrimitiveBuffer::Indices"),
    PPOM_RESOURCE("bPrismTriangles", PRISMS, ReadOnlyBuffer, "PrimitiveBuffer::Prisms"),
    PPOM_RESOURCE("bBounds", BOUNDS, ReadOnlyBuffer, "PrimitiveBuffer::Bounds"),
    PPOM_RESOURCE("bDiagonals", DIAGONALS, ReadOnlyBuffer, "PrimitiveBuffer::Diagonals"),
    PPOM_RESOURCE("bNeighbors", NEIGHBORS, ReadOnlyBuffer, "PrimitiveBuffer::Neighbors"),
    PPOM_RESOURCE("bMaterialStreams", MATERIAL_STREAMS, ReadOnlyBuffer, "PrimitiveBuffer::MaterialStreams"),
    PPOM_RESOURCE("ppomMaterial", MATERIAL, UniformBlock, "PrimitiveResources::materialBlock"),
    PPOM_RESOURCE("uBaseColorMap", BASE_COLOR_MAP, Texture, "SceneResources::textures[PrimitiveResources::maps[0]] or 1x1 white"),
    PPOM_RESOURCE("uMetallicRoughnessMap", METALLIC_ROUGHNESS_MAP, Texture, "SceneResources::textures[maps[1]] or 1x1 white"),
    PPOM_RESOURCE("uNormalMap", NORMAL_MAP, Texture, "SceneResources::textures[maps[2]] or 1x1 white"),
    PPOM_RESOURCE("uOcclusionMap", OCCLUSION_MAP, Texture, "SceneResources::textures[maps[3]] or 1x1 white"),
    PPOM_RESOURCE("uEmissiveMap", EMISSIVE_MAP, Texture, "SceneResources::textures[maps[4]] or 1x1 white"),
};
#undef PPOM_RESOURCE

}  // namespace ppom
