// ppom_resources.h - the shader pack's resources, declared once for GLSL, HLSL and C++: the
// frame block (camera, light, material, march settings), the prism streams read by vertex
// pulling, the counters and the height map with its max-mip chain. Bindings: ppom_bindings.h.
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

PPOM_UNIFORM_BLOCK(PpomFrame, PPOM_BINDING_FRAME, ppomFrame)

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
PPOM_TEXTURE2D(uHeightMap, PPOM_BINDING_HEIGHT_MAP)

PPOM_CORE_END

#endif
