// ppom_bindings.h - where the shader pack expects its resources: one table for C++, GLSL and HLSL
// alike (preprocessor definitions only), from which ppom_lang.h spells each API's declaration.
// An engine binds by these; the build checks every compiled SPIR-V module against them, and
// installs the table as JSON (share/ppom/shaders/ppom_bindings.json, made by ppom-bindings).
//
// Every resource R has one unique place per API:
//   PPOM_SET_R, PPOM_BINDING_R  Vulkan descriptor set and binding; Direct3D 12 register space and
//                               index (register(bN) for uniform blocks, tN for read-only buffers and
//                               textures, uN for the read-write counters, sN for a texture's sampler)
//   PPOM_GL_R                   the OpenGL binding point in its own namespace (uniform-buffer
//                               binding, shader-storage-buffer binding or texture unit)
// Set 0 changes per draw (an instance of a primitive) and per pass; set 1 per primitive.
#ifndef PPOM_BINDINGS_H
#define PPOM_BINDINGS_H

#define PPOM_SET_DRAW 0
#define PPOM_SET_PRIMITIVE 1

// -- set 0: per draw -----------------------------------------------------------------------------
// uniform block PpomFrame (ppom_resources.h): camera, light, transform, height and march settings
#define PPOM_SET_FRAME 0
#define PPOM_BINDING_FRAME 0
#define PPOM_GL_FRAME 0
// R16 unorm texture, mip levels = the max-mip chain; level 0 sampled bilinearly and gathered
#define PPOM_SET_HEIGHT_MAP 0
#define PPOM_BINDING_HEIGHT_MAP 1
#define PPOM_GL_HEIGHT_MAP 0
// uint: the max-mip levels >= 1 for the exact hit (layout: ppom_frame.h; filled by ppom::packMaxMip)
#define PPOM_SET_MAX_MIP 0
#define PPOM_BINDING_MAX_MIP 2
#define PPOM_GL_MAX_MIP 12
// uint x6, read-write: the PPOM_COUNTER_* slots (only variants built with PPOM_USE_COUNTERS)
#define PPOM_SET_COUNTERS 0
#define PPOM_BINDING_COUNTERS 3
#define PPOM_GL_COUNTERS 8
// uint per drawn triangle (base passes): every triangle, or those without a prism
#define PPOM_SET_TRIANGLE_LIST 0
#define PPOM_BINDING_TRIANGLE_LIST 4
#define PPOM_GL_TRIANGLE_LIST 9
// Hidden-fragment culling (RenderSettings::cullHiddenFragments; read by the prism variants
// PPOM_USE_CULL_NEAREST and PPOM_USE_CULL_BEHIND and the resolve program only): window depth in R,
// one texel per pixel.
// The nearest boundary-hull depth of the frame's culled prisms (the hull-depth phase)
#define PPOM_SET_NEAREST_HULL_DEPTH 0
#define PPOM_BINDING_NEAREST_HULL_DEPTH 5
#define PPOM_GL_NEAREST_HULL_DEPTH 6
// The depth after the nearest-fragment phase
#define PPOM_SET_FIRST_PASS_DEPTH 0
#define PPOM_BINDING_FIRST_PASS_DEPTH 6
#define PPOM_GL_FIRST_PASS_DEPTH 7
// uint per pixel, row by row (the target's width: PpomFrame::wrap.z): the nearest hit's window
// depth, as float bits (positive floats order as their bits), that the culling phases found; then
// as many: the pixel's hull fragments, counted by the hull-depth phase. The frame fills the first
// half with 1.0f, the second with 0
#define PPOM_SET_HIT_DEPTH 0
#define PPOM_BINDING_HIT_DEPTH 7
#define PPOM_GL_HIT_DEPTH 13

// -- set 1: per primitive ------------------------------------------------------------------------
// float x3 per vertex: base positions, object space
#define PPOM_SET_POSITIONS 1
#define PPOM_BINDING_POSITIONS 0
#define PPOM_GL_POSITIONS 1
// float x3 per vertex: welded extrusion directions (the normals for a primitive without a shell)
#define PPOM_SET_EXTRUSION 1
#define PPOM_BINDING_EXTRUSION 1
#define PPOM_GL_EXTRUSION 2
// float x2 per vertex: height-map texture coordinates
#define PPOM_SET_UVS 1
#define PPOM_BINDING_UVS 2
#define PPOM_GL_UVS 3
// uint x3 per triangle
#define PPOM_SET_INDICES 1
#define PPOM_BINDING_INDICES 3
#define PPOM_GL_INDICES 4
// uint per prism: its base triangle
#define PPOM_SET_PRISMS 1
#define PPOM_BINDING_PRISMS 4
#define PPOM_GL_PRISMS 5
// uint per prism: height-bound texels, lo | hi << 16
#define PPOM_SET_BOUNDS 1
#define PPOM_BINDING_BOUNDS 5
#define PPOM_GL_BOUNDS 6
// uint per prism: slab split bits
#define PPOM_SET_DIAGONALS 1
#define PPOM_BINDING_DIAGONALS 6
#define PPOM_GL_DIAGONALS 7
// uint x3 per prism: links (prism << 2 | edge) or sentinels
#define PPOM_SET_NEIGHBORS 1
#define PPOM_BINDING_NEIGHBORS 7
#define PPOM_GL_NEIGHBORS 10
// float: the material's vertex streams packed (PpomMaterial's offsets)
#define PPOM_SET_MATERIAL_STREAMS 1
#define PPOM_BINDING_MATERIAL_STREAMS 8
#define PPOM_GL_MATERIAL_STREAMS 11
// uniform block PpomMaterial (ppom_resources.h)
#define PPOM_SET_MATERIAL 1
#define PPOM_BINDING_MATERIAL 9
#define PPOM_GL_MATERIAL 1
// The material maps (ppom_material.h), RGBA8 with mip levels and the glTF sampler. An absent slot
// binds a 1x1 white texture, so one shader variant serves every material.
#define PPOM_SET_BASE_COLOR_MAP 1  // sRGB
#define PPOM_BINDING_BASE_COLOR_MAP 10
#define PPOM_GL_BASE_COLOR_MAP 1
#define PPOM_SET_METALLIC_ROUGHNESS_MAP 1  // linear: G roughness, B metallic
#define PPOM_BINDING_METALLIC_ROUGHNESS_MAP 11
#define PPOM_GL_METALLIC_ROUGHNESS_MAP 2
#define PPOM_SET_NORMAL_MAP 1  // linear: tangent-space normal
#define PPOM_BINDING_NORMAL_MAP 12
#define PPOM_GL_NORMAL_MAP 3
#define PPOM_SET_OCCLUSION_MAP 1  // linear: R occlusion
#define PPOM_BINDING_OCCLUSION_MAP 13
#define PPOM_GL_OCCLUSION_MAP 4
#define PPOM_SET_EMISSIVE_MAP 1  // sRGB
#define PPOM_BINDING_EMISSIVE_MAP 14
#define PPOM_GL_EMISSIVE_MAP 5
#define PPOM_MATERIAL_SLOTS 5  // slot order: base colour, metallic-roughness, normal, occlusion, emissive

// Slots of the counter buffer.
#define PPOM_COUNTER_MARCH_STEPS 0
#define PPOM_COUNTER_SHADED_FRAGMENTS 1
#define PPOM_COUNTER_FRAGMENT_INVOCATIONS 2
#define PPOM_COUNTER_HOPS 3  // prisms entered from a neighbour by the walk
#define PPOM_COUNTER_CELL_TESTS 4    // the exact hit's max-mip cell tests (bound reads)
#define PPOM_COUNTER_PATCH_SOLVES 5  // and its bilinear patches intersected
#define PPOM_COUNTER_SLOTS 6

#endif
