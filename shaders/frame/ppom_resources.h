// ppom_resources.h - the shader pack's resources, declared once for GLSL, HLSL and C++: the
// frame block (camera, light, march settings), the material block, the prism and material streams
// read by vertex pulling, the counters, the height map with its max-mip chain and the material maps. Bindings: ppom_bindings.h.
//
// The C++ renderer uploads PpomFrame as it is: only mat4 and 16-byte vectors, so the C++ layout
// is the std140 one.
#ifndef PPOM_RESOURCES_H
#define PPOM_RESOURCES_H

#include "../core/ppom_lang.h"
#include "ppom_bindings.h"

PPOM_CORE_BEGIN

struct PpomFrame {
    mat4 model;         // object -> world
    mat4 viewProj;      // world -> clip
    vec4 cameraObj;     // camera position, object space
    vec4 lightObj;      // direction toward the light, object space (unit)
    vec4 baseColor;
    vec4 height;        // height scale, offset (object units per unit texel value); level-0 width, height
    vec4 uvOffsetRot;   // KHR_texture_transform offset.xy, rotation; unused
    vec4 uvScale;       // KHR_texture_transform scale.xy; unused x2
    ivec4 steps;        // min steps, max steps, refinement steps, mip levels
    ivec4 switches;     // shadows, AO, AO directions; unused
    vec4 tuning;        // steps per texel, fade distance, shadow softness (radians), horizon samples
    ivec4 wrap;         // wrapS, wrapT (0 repeat, 1 clamp, 2 mirror), as the height map's sampler wraps; unused x2
    ivec4 walk;         // hop cap of the walk into neighbours; 1: the hulls are the shell's boundary only; 1: linear march (the C++ tracer; shaders: PPOM_USE_LINEAR_MARCH); unused
};

// The glTF metallic-roughness material of the drawn primitive, filled once per primitive
// (runtime/src/frame_block.cpp). Slot k (PPOM_MATERIAL_SLOTS order) reads its UVs from the stream
// at streams[k] floats into bMaterialStreams (2 per vertex; < 0: absent, UV 0) and transforms them
// by the 3x2 matrix of rows uvRow[2k], uvRow[2k + 1] (KHR_texture_transform): u' = row . (u, v, 1).
struct PpomMaterial {
    vec4 baseColor;     // baseColorFactor (linear RGBA)
    vec4 emissive;      // emissiveFactor; w: alphaCutoff under MASK, else -1
    vec4 pbr;           // metallicFactor, roughnessFactor, normalTexture.scale, occlusionTexture.strength
    ivec4 flags;        // alphaMode (0 opaque, 1 mask, 2 blend), doubleSided, has a normal map, bit k: slot k has a texture
    ivec4 streams;      // UV stream offsets of slots 0..3
    ivec4 streams2;     // slot 4's; COLOR_0 (4 per vertex); TANGENT (4 per vertex); unused (< 0: absent)
    vec4 uvRow[10];     // the slots' UV transforms
};

PPOM_UNIFORM_BLOCK(PpomFrame, PPOM_BINDING_FRAME, ppomFrame)
PPOM_UNIFORM_BLOCK(PpomMaterial, PPOM_BINDING_MATERIAL, ppomMaterial)

PPOM_BUFFER(PpomPositions, PPOM_BINDING_POSITIONS, float, bPositions)
PPOM_BUFFER(PpomExtrusion, PPOM_BINDING_EXTRUSION, float, bExtrusion)
PPOM_BUFFER(PpomUvs, PPOM_BINDING_UVS, float, bUvs)
PPOM_BUFFER(PpomIndices, PPOM_BINDING_INDICES, uint, bIndices)
PPOM_BUFFER(PpomPrisms, PPOM_BINDING_PRISMS, uint, bPrismTriangles)
PPOM_BUFFER(PpomBounds, PPOM_BINDING_BOUNDS, uint, bBounds)
PPOM_BUFFER(PpomDiagonals, PPOM_BINDING_DIAGONALS, uint, bDiagonals)
PPOM_BUFFER(PpomTriangleList, PPOM_BINDING_TRIANGLE_LIST, uint, bTriangleList)
PPOM_BUFFER(PpomNeighbors, PPOM_BINDING_NEIGHBORS, uint, bNeighbors)
PPOM_BUFFER(PpomMaxMip, PPOM_BINDING_MAX_MIP, uint, bMaxMip)
PPOM_COUNTER_BUFFER(PpomCounters, PPOM_BINDING_COUNTERS, bCounters)
PPOM_BUFFER(PpomMaterialStreams, PPOM_BINDING_MATERIAL_STREAMS, float, bMaterialStreams)
PPOM_TEXTURE2D(uHeightMap, PPOM_BINDING_HEIGHT_MAP)
PPOM_TEXTURE2D(uBaseColorMap, PPOM_BINDING_BASE_COLOR_MAP)
PPOM_TEXTURE2D(uMetallicRoughnessMap, PPOM_BINDING_METALLIC_ROUGHNESS_MAP)
PPOM_TEXTURE2D(uNormalMap, PPOM_BINDING_NORMAL_MAP)
PPOM_TEXTURE2D(uOcclusionMap, PPOM_BINDING_OCCLUSION_MAP)
PPOM_TEXTURE2D(uEmissiveMap, PPOM_BINDING_EMISSIVE_MAP)

PPOM_CORE_END

#endif
