// ppom_bindings.h - where the shader pack expects its resources, for C++, GLSL and HLSL alike
// (preprocessor definitions only). An engine that takes the installed shaders binds by these.
//
// OpenGL: PPOM_BINDING_FRAME is a uniform-buffer binding, PPOM_BINDING_HEIGHT_MAP a texture unit,
// every other binding a shader-storage-buffer binding. HLSL through SPIR-V: the same numbers are
// the [[vk::binding]] slots.
#ifndef PPOM_BINDINGS_H
#define PPOM_BINDINGS_H

#define PPOM_BINDING_FRAME 0          // uniform block PpomFrame (ppom_resources.h)
#define PPOM_BINDING_HEIGHT_MAP 0     // R16 texture, mip levels = the max-mip chain
#define PPOM_BINDING_POSITIONS 1      // float x3 per vertex: base positions, object space
#define PPOM_BINDING_EXTRUSION 2      // float x3 per vertex: welded extrusion directions
#define PPOM_BINDING_UVS 3            // float x2 per vertex: height-map texture coordinates
#define PPOM_BINDING_INDICES 4        // uint x3 per triangle
#define PPOM_BINDING_PRISMS 5         // uint per prism: its base triangle
#define PPOM_BINDING_BOUNDS 6         // uint per prism: height-bound texels, lo | hi << 16
#define PPOM_BINDING_DIAGONALS 7      // uint per prism: slab split bits
#define PPOM_BINDING_COUNTERS 8       // uint x4, read-write: the PPOM_COUNTER_* slots
#define PPOM_BINDING_TRIANGLE_LIST 9  // uint per drawn triangle (base passes)
#define PPOM_BINDING_NEIGHBORS 10     // uint x3 per prism: links (prism << 2 | edge) or sentinels
#define PPOM_BINDING_MATERIAL_STREAMS 11  // float: the material's vertex streams packed (PpomMaterial's offsets)
#define PPOM_BINDING_MAX_MIP 12       // uint: the max-mip levels >= 1 for the exact hit (layout: ppom_frame.h)

// The material (ppom_material.h): a uniform block and five texture units. An absent slot binds a
// 1x1 white texture, so one shader variant serves every material.
#define PPOM_BINDING_MATERIAL 1             // uniform block PpomMaterial (ppom_resources.h)
#define PPOM_BINDING_BASE_COLOR_MAP 1       // sRGB RGBA8, mipmapped, the glTF sampler
#define PPOM_BINDING_METALLIC_ROUGHNESS_MAP 2  // linear: G roughness, B metallic
#define PPOM_BINDING_NORMAL_MAP 3           // linear: tangent-space normal
#define PPOM_BINDING_OCCLUSION_MAP 4        // linear: R occlusion
#define PPOM_BINDING_EMISSIVE_MAP 5         // sRGB
#define PPOM_MATERIAL_SLOTS 5               // slot order: base colour, metallic-roughness, normal, occlusion, emissive

// Slots of the counter buffer.
#define PPOM_COUNTER_MARCH_STEPS 0
#define PPOM_COUNTER_SHADED_FRAGMENTS 1
#define PPOM_COUNTER_FRAGMENT_INVOCATIONS 2
#define PPOM_COUNTER_HOPS 3  // prisms entered from a neighbour by the walk
#define PPOM_COUNTER_SLOTS 4

#endif
