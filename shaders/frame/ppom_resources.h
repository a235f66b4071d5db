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
    vec4 uvScale;       // KHR_texture_transform scale.xy; the relief LOD's dither window: drop below z, drop above 1 - w (ppomLodDropped)
    ivec4 steps;        // min steps, max steps, refinement steps, mip levels
    ivec4 switches;     // shadows, AO, AO directions; the render target's height in pixels
    vec4 tuning;        // steps per texel, fade distance, shadow softness (radians), horizon samples
    ivec4 wrap;         // wrapS, wrapT (0 repeat, 1 clamp, 2 mirror), as the height map's sampler wraps; the render target's width in pixels; unused
    ivec4 walk;         // hop cap of the walk into neighbours; 1: the hulls are the shell's boundary only (2: drawn indexed, ppom_hull.h); 1: linear march (the C++ tracer; shaders: PPOM_USE_LINEAR_MARCH); an open shell's prism count, whose inner side the boundary hull draws too (0: a closed shell)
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

PPOM_UNIFORM_BLOCK(PpomFrame, FRAME, ppomFrame)
PPOM_UNIFORM_BLOCK(PpomMaterial, MATERIAL, ppomMaterial)

PPOM_BUFFER(PpomPositions, POSITIONS, float, bPositions)
PPOM_BUFFER(PpomExtrusion, EXTRUSION, float, bExtrusion)
PPOM_BUFFER(PpomUvs, UVS, float, bUvs)
PPOM_BUFFER(PpomIndices, INDICES, uint, bIndices)
PPOM_BUFFER(PpomPrisms, PRISMS, uint, bPrismTriangles)
PPOM_BUFFER(PpomBounds, BOUNDS, uint, bBounds)
PPOM_BUFFER(PpomDiagonals, DIAGONALS, uint, bDiagonals)
PPOM_BUFFER(PpomTriangleList, TRIANGLE_LIST, uint, bTriangleList)
PPOM_BUFFER(PpomNeighbors, NEIGHBORS, uint, bNeighbors)
PPOM_BUFFER(PpomMaxMip, MAX_MIP, uint, bMaxMip)
PPOM_COUNTER_BUFFER(PpomCounters, COUNTERS, bCounters)
PPOM_BUFFER(PpomMaterialStreams, MATERIAL_STREAMS, float, bMaterialStreams)
PPOM_TEXTURE2D(uHeightMap, HEIGHT_MAP)
PPOM_TEXTURE2D(uBaseColorMap, BASE_COLOR_MAP)
PPOM_TEXTURE2D(uMetallicRoughnessMap, METALLIC_ROUGHNESS_MAP)
PPOM_TEXTURE2D(uNormalMap, NORMAL_MAP)
PPOM_TEXTURE2D(uOcclusionMap, OCCLUSION_MAP)
PPOM_TEXTURE2D(uEmissiveMap, EMISSIVE_MAP)
#if defined(PPOM_USE_CULL_HULL_DEPTH) || defined(PPOM_USE_CULL_NEAREST) || defined(PPOM_USE_CULL_BEHIND) || defined(PPOM_USE_RESOLVE)
#define PPOM_CULLING 1
PPOM_TEXTURE2D(uNearestHullDepth, NEAREST_HULL_DEPTH)
PPOM_TEXTURE2D(uFirstPassDepth, FIRST_PASS_DEPTH)
PPOM_COUNTER_BUFFER(PpomHitDepth, HIT_DEPTH, bHitDepth)
#endif

// Named reads of the blocks' packed components: the frame layer reads the blocks only through
// these (and the whole matrices and vectors), so a member's meaning is written once, here.
PPOM_INLINE vec3 ppomCameraObj() { return PPOM_XYZ(ppomFrame.cameraObj); }
PPOM_INLINE vec3 ppomLightObj() { return PPOM_XYZ(ppomFrame.lightObj); }
PPOM_INLINE float ppomHeightScale() { return ppomFrame.height.x; }
PPOM_INLINE float ppomHeightOffset() { return ppomFrame.height.y; }
PPOM_INLINE vec2 ppomHeightMapSize() { return vec2(ppomFrame.height.z, ppomFrame.height.w); }  // level 0, texels
PPOM_INLINE vec2 ppomUvOffset() { return PPOM_XY(ppomFrame.uvOffsetRot); }
PPOM_INLINE float ppomUvRotation() { return ppomFrame.uvOffsetRot.z; }
PPOM_INLINE vec2 ppomUvScale() { return PPOM_XY(ppomFrame.uvScale); }
PPOM_INLINE int ppomMinSteps() { return ppomFrame.steps.x; }
PPOM_INLINE int ppomMaxSteps() { return ppomFrame.steps.y; }
PPOM_INLINE int ppomRefinementSteps() { return ppomFrame.steps.z; }
PPOM_INLINE int ppomMipLevels() { return ppomFrame.steps.w; }
PPOM_INLINE bool ppomShadowsOn() { return ppomFrame.switches.x != 0; }
PPOM_INLINE bool ppomAmbientOcclusionOn() { return ppomFrame.switches.y != 0; }
PPOM_INLINE int ppomAoDirections() { return ppomFrame.switches.z; }
PPOM_INLINE float ppomTargetHeight() { return float(ppomFrame.switches.w); }
PPOM_INLINE int ppomTargetWidth() { return ppomFrame.wrap.z; }
PPOM_INLINE float ppomStepsPerTexel() { return ppomFrame.tuning.x; }
PPOM_INLINE float ppomFadeDistance() { return ppomFrame.tuning.y; }
PPOM_INLINE float ppomShadowSoftness() { return ppomFrame.tuning.z; }
PPOM_INLINE int ppomHorizonSamples() { return int(ppomFrame.tuning.w); }
PPOM_INLINE int ppomWrapS() { return ppomFrame.wrap.x; }
PPOM_INLINE int ppomWrapT() { return ppomFrame.wrap.y; }
PPOM_INLINE int ppomHopCap() { return ppomFrame.walk.x; }
PPOM_INLINE bool ppomBoundaryHullOnly() { return ppomFrame.walk.y != 0; }
PPOM_INLINE bool ppomBoundaryHullIndexed() { return ppomFrame.walk.y == 2; }  // ppomHullSlotVertex
PPOM_INLINE int ppomLinearMarchOn() { return ppomFrame.walk.z; }
PPOM_INLINE uint ppomInnerHullPrisms() { return uint(ppomFrame.walk.w); }

PPOM_INLINE vec3 ppomEmissiveFactor() { return PPOM_XYZ(ppomMaterial.emissive); }
PPOM_INLINE float ppomAlphaCutoff() { return ppomMaterial.emissive.w; }
PPOM_INLINE float ppomMetallicFactor() { return ppomMaterial.pbr.x; }
PPOM_INLINE float ppomRoughnessFactor() { return ppomMaterial.pbr.y; }
PPOM_INLINE float ppomNormalScale() { return ppomMaterial.pbr.z; }
PPOM_INLINE float ppomOcclusionStrength() { return ppomMaterial.pbr.w; }
PPOM_INLINE int ppomAlphaMode() { return ppomMaterial.flags.x; }
PPOM_INLINE bool ppomHasNormalMap() { return ppomMaterial.flags.z != 0; }
PPOM_INLINE int ppomTexturedSlots() { return ppomMaterial.flags.w; }  // bit k: slot k has a texture
PPOM_INLINE int ppomColorStream() { return ppomMaterial.streams2.y; }
PPOM_INLINE int ppomTangentStream() { return ppomMaterial.streams2.z; }

PPOM_CORE_END

#endif
