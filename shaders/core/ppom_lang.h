// ppom_lang.h - the few spellings that differ between C++, GLSL and HLSL, so the math
// (ppom_core.h) and the frame layer (../frame/) are written once (the bgfx idea, reduced to what
// they use).
//
// Shared code uses GLSL names (vec3, mix, fract, inversesqrt); HLSL maps them here. Out parameters
// are written PPOM_OUT(type) name; vector constructors from one scalar are PPOM_VEC3(x), PPOM_VEC4(x).
//
// GLSL ES 3.00 (WebGL 2) is one more spelling of the GLSL branch, taken under PPOM_GLSL_ES (below).
//
// The target API (the entry points' build picks one; GLSL compiled for Vulkan by glslang -V
// defines VULKAN, which selects PPOM_API_VULKAN):
//   PPOM_API_GL      OpenGL 4.5 (the default for GLSL, and for HLSL cross-compiled to GLSL)
//   PPOM_API_VULKAN  Vulkan 1.2, from GLSL or HLSL
//   PPOM_API_D3D12   Direct3D 12 (the default for HLSL: register() spaces, for DXC)
// It decides where resources bind (ppom_bindings.h: GL binding points, or Vulkan set/binding and
// D3D12 register space/index) and the clip-depth convention.
//
// Resources (declared by ../frame/ppom_resources.h only), each named by its entry R of ppom_bindings.h:
//   PPOM_UNIFORM_BLOCK(Type, R, instance)  a std140 block of struct Type, read as instance.m
//   PPOM_BUFFER(Block, R, T, name)         a read-only array, read as PPOM_LOAD(name, i)
//   PPOM_COUNTER_BUFFER(Block, R, name)    uints that shaders add to atomically
//   PPOM_TEXTURE2D(name, R)                a filtered 2D texture with mip levels
// Operations on them:
//   PPOM_LOAD(buffer, i)              element i of a read-only array: every storage-buffer read goes
//                                     through it (a target without storage buffers reads a data
//                                     texture instead)
//   PPOM_WINDOW_DEPTH(clip)           window depth of a clip-space point, in the API's convention
//   PPOM_VERTEX_INDEX                 (GLSL entry points) the vertex's index in the draw
//   PPOM_PRECISE                      a declaration's qualifier: no contraction (fma) of its value's
//                                     arithmetic, so every variant computes it alike (none in ES 3.00)
//   PPOM_XY(v), PPOM_XYZ(v)           the leading components of a vector (glm has no swizzles)
//   PPOM_MUL(M, v)                    matrix times column vector, as GLSL's M * v
//   PPOM_ATOMIC_ADD(counters, i, n)   counters[i] += n, atomically
//   PPOM_ATOMIC_MIN(counters, i, n, original)  (a statement) counters[i] = min(counters[i], n),
//                                     atomically; `original`, a uint, gets the value before
//   PPOM_SAMPLE_LOD(tex, uv, lod)     filtered sample of level lod, a vec4
//   PPOM_GATHER_RED(tex, uv)          the red channel of the 2x2 level-0 texels a bilinear sample at uv
//                                     reads, unfiltered: (0,1) (1,1) (1,0) (0,0), as GLSL and HLSL order them
//   PPOM_SAMPLE_GRAD(tex, uv, dx, dy) filtered, mipmapped sample with explicit UV derivatives
//   PPOM_TEXEL_FETCH(tex, p)          texel p (an ivec2) of level 0, unfiltered (shaders only)
//   PPOM_DDX(v), PPOM_DDY(v)          screen-space derivatives of a fragment value (0 in C++: one
//                                     point has no neighbours, so C++ samples level 0)
//   PPOM_HELPER_INVOCATION            true in a fragment that runs only for its quad's derivatives
//                                     (GLSL 4.50, HLSL shader model 6.6); false where the language
//                                     cannot tell (C++, GLSL ES 3.00, glslang's HLSL)
//
// In C++ the resources are thread_local variables that the caller points at its data (see
// ppom_cpu.h): the CPU tracer then runs exactly the fetch, decode and trace code the GPU runs.
#ifndef PPOM_LANG_H
#define PPOM_LANG_H

#if defined(__cplusplus)
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
namespace ppom::core {
using glm::clamp;
using glm::cross;
using glm::dot;
using glm::fract;
using glm::inversesqrt;
using glm::ivec2;
using glm::ivec4;
using glm::mat4;
using glm::length;
using glm::max;
using glm::min;
using glm::mix;
using glm::normalize;
using glm::vec2;
using glm::vec3;
using glm::vec4;
using std::abs;
using std::atan;
using std::ceil;
using std::cos;
using std::exp2;
using std::log2;
using std::floor;
using std::sin;
using std::sqrt;
using uint = unsigned int;
}  // namespace ppom::core
#include <ppom_cpu.h>  // angle brackets: the GLSL include resolvers leave it alone
#define PPOM_CORE_BEGIN namespace ppom::core {
#define PPOM_PRECISE
#define PPOM_CORE_END }
#define PPOM_INLINE inline
#define PPOM_OUT(T) T&
#define PPOM_INOUT(T) T&
#define PPOM_VEC2(x) vec2(x)
#define PPOM_VEC3(x) vec3(x)
#define PPOM_VEC4(x) vec4(x)
#define PPOM_UNIFORM_BLOCK(Type, R, instance) inline thread_local Type instance;
#define PPOM_BUFFER(Block, R, T, name) inline thread_local CpuBuffer<T> name;
#define PPOM_COUNTER_BUFFER(Block, R, name) inline thread_local CpuCounters name;
#define PPOM_TEXTURE2D(name, R) inline thread_local CpuTexture name;
#define PPOM_LOAD(buffer, i) (buffer)[i]
// The C++ tracer reproduces the OpenGL backend's depth.
#define PPOM_WINDOW_DEPTH(clip) (0.5f * (clip).z / (clip).w + 0.5f)
#define PPOM_XY(v) vec2(v)
#define PPOM_XYZ(v) vec3(v)
#define PPOM_MUL(M, v) ((M) * (v))
#define PPOM_ATOMIC_ADD(counters, i, n) (counters).add((i), (n))
#define PPOM_SAMPLE_LOD(tex, uv, lod) cpuSampleLod((tex), (uv), (lod))
#define PPOM_GATHER_RED(tex, uv) cpuGatherRed((tex), (uv))
#define PPOM_SAMPLE_GRAD(tex, uv, dx, dy) cpuSampleGrad((tex), (uv), (dx), (dy))
#define PPOM_DDX(v) ((v) * 0.0f)
#define PPOM_DDY(v) ((v) * 0.0f)
#define PPOM_HELPER_INVOCATION false
#elif defined(PPOM_HLSL)
#define vec2 float2
#define vec3 float3
#define vec4 float4
#define ivec2 int2
#define ivec4 int4
#define mat4 float4x4
#define mix lerp
#define fract frac
#define PPOM_PRECISE precise
#define floatBitsToUint asuint
#define uintBitsToFloat asfloat
#define inversesqrt rsqrt
#define PPOM_CORE_BEGIN
#define PPOM_CORE_END
#define PPOM_INLINE
#define PPOM_OUT(T) out T
#define PPOM_INOUT(T) inout T
#define PPOM_VEC2(x) float2((x), (x))
#define PPOM_VEC3(x) float3((x), (x), (x))
#define PPOM_VEC4(x) float4((x), (x), (x), (x))
// The C++ side uploads column-major matrices for GLSL. Packed row-major here, an HLSL row is a
// stored GL column, so the HLSL matrix is the transpose of the GL one and mul(v, M) is the GL
// product M * v. (glslang ignores row_major on the members of a ConstantBuffer<T> struct; the
// pragma is what it honours.) glslang turns HLSL rows into SPIR-V columns, so the cross-compiled
// GLSL reads plain column-major mat4 and M * v, exactly as the native GLSL.
#pragma pack_matrix(row_major)
#if !defined(PPOM_API_GL) && !defined(PPOM_API_VULKAN) && !defined(PPOM_API_D3D12)
#define PPOM_API_D3D12 1
#endif
#define PPOM_PASTE_(a, b) a##b
#define PPOM_PASTE(a, b) PPOM_PASTE_(a, b)
// Direct3D 12: register class + index in space = set. Vulkan: [[vk::binding]] (glslang reads it,
// DXC with -spirv too). HLSL cross-compiled for OpenGL: the SPIR-V binding is the GL binding point.
#define PPOM_REGISTER(kind, R) : register(PPOM_PASTE(kind, PPOM_BINDING_##R), PPOM_PASTE(space, PPOM_SET_##R))
#if defined(PPOM_API_GL)
#define PPOM_VK_BINDING(R) [[vk::binding(PPOM_GL_##R, 0)]]
#else
#define PPOM_VK_BINDING(R) [[vk::binding(PPOM_BINDING_##R, PPOM_SET_##R)]]
#endif
#define PPOM_UNIFORM_BLOCK(Type, R, instance) PPOM_VK_BINDING(R) ConstantBuffer<Type> instance PPOM_REGISTER(b, R);
#define PPOM_BUFFER(Block, R, T, name) PPOM_VK_BINDING(R) StructuredBuffer<T> name PPOM_REGISTER(t, R);
#define PPOM_COUNTER_BUFFER(Block, R, name) PPOM_VK_BINDING(R) RWStructuredBuffer<uint> name PPOM_REGISTER(u, R);
// A texture and its sampler share the index (tN and sN are separate register classes in D3D12).
// For SPIR-V, glslang's --auto-sampled-textures merges each pair into one combined image sampler
// at the texture's binding, as Vulkan GLSL and OpenGL declare it: one descriptor per binding.
#define PPOM_TEXTURE2D(name, R) \
    PPOM_VK_BINDING(R) Texture2D<float4> name PPOM_REGISTER(t, R); \
    PPOM_VK_BINDING(R) SamplerState name##Sampler PPOM_REGISTER(s, R);
#define PPOM_LOAD(buffer, i) (buffer)[i]
#if defined(PPOM_API_GL)
#define PPOM_WINDOW_DEPTH(clip) (0.5f * (clip).z / (clip).w + 0.5f)
#else
#define PPOM_WINDOW_DEPTH(clip) ((clip).z / (clip).w)
#endif
#define PPOM_XY(v) (v).xy
#define PPOM_XYZ(v) (v).xyz
#define PPOM_MUL(M, v) mul((v), (M))
#define PPOM_ATOMIC_ADD(counters, i, n) InterlockedAdd(counters[i], (n))
#define PPOM_ATOMIC_MIN(counters, i, n, original) InterlockedMin(counters[i], (n), original)
#define PPOM_SAMPLE_LOD(tex, uv, lod) tex.SampleLevel(tex##Sampler, (uv), (lod))
#define PPOM_GATHER_RED(tex, uv) tex.GatherRed(tex##Sampler, (uv))
#define PPOM_SAMPLE_GRAD(tex, uv, dx, dy) tex.SampleGrad(tex##Sampler, (uv), (dx), (dy))
#define PPOM_TEXEL_FETCH(tex, p) tex.Load(int3((p), 0))
#define PPOM_DDX(v) ddx(v)
#define PPOM_DDY(v) ddy(v)
#if defined(__SHADER_TARGET_MAJOR) && (__SHADER_TARGET_MAJOR > 6 || (__SHADER_TARGET_MAJOR == 6 && __SHADER_TARGET_MINOR >= 6))
#define PPOM_HELPER_INVOCATION IsHelperLane()
#else
#define PPOM_HELPER_INVOCATION false
#endif
#elif defined(PPOM_GLSL_ES)
// GLSL ES 3.00 (WebGL 2), taken only where the build defines PPOM_GLSL_ES (scripts/flatten-gles.mjs
// flattens the GLSL entry points into one ES source per variant and stage). ES 3.00 has no storage
// buffers, atomics, textureGather, binding= layouts or ## pasting, so:
// - uniform blocks are plain struct uniforms (`uniform PpomFrame ppomFrame;`), set by name;
// - each read-only buffer is a data texture of 32-bit texels, element i at texel
//   (i % 2048, i / 2048) of level 0, read by texelFetch: R32F for float arrays, R32UI for uint
//   arrays (rows of PPOM_GLES_DATA_WIDTH texels; WebGL 2 guarantees 2048 as the least maximum
//   texture size). The element type picks the sampler type by the block's name (no pasting to
//   derive it from T), listed below for the blocks of ppom_resources.h;
// - the counters compile out (PPOM_COUNT needs PPOM_USE_COUNTERS, refused here);
// - the height map is R32F, its texels t / 65535 exactly as the R16 unorm texture reads them.
//   With PPOM_GLES_FILTERED_HEIGHTS (OES_texture_float_linear; what ppom-three uses) the sampler
//   filters and wraps: PPOM_SAMPLE_LOD is textureLod, PPOM_GATHER_RED four level-0 samples at the
//   texel centres (weights exactly 1, so exact values). Without it, texels are fetched and
//   filtered in the shader with the map's wrap modes (ppomWrap): no float filtering needed, but
//   Chromium's SwiftShader did not finish a frame of it in 120 s (web/ppom-three/README.md);
// - window depth follows GL's -1..1 clip z.
#if defined(PPOM_USE_COUNTERS)
#error "GLSL ES 3.00 has no atomics: build the ES variants without PPOM_USE_COUNTERS"
#endif
#define PPOM_API_GL 1
#define PPOM_CORE_BEGIN
#define PPOM_CORE_END
#define PPOM_INLINE
#define PPOM_OUT(T) out T
#define PPOM_INOUT(T) inout T
#define PPOM_VEC2(x) vec2(x)
#define PPOM_VEC3(x) vec3(x)
#define PPOM_VEC4(x) vec4(x)
#define PPOM_VERTEX_INDEX gl_VertexID
#define PPOM_PRECISE
#define PPOM_WINDOW_DEPTH(clip) (0.5f * (clip).z / (clip).w + 0.5f)
#define PpomPositions sampler2D
#define PpomExtrusion sampler2D
#define PpomUvs sampler2D
#define PpomMaterialStreams sampler2D
#define PpomIndices usampler2D
#define PpomPrisms usampler2D
#define PpomBounds usampler2D
#define PpomDiagonals usampler2D
#define PpomTriangleList usampler2D
#define PpomNeighbors usampler2D
#define PpomMaxMip usampler2D
#define PPOM_UNIFORM_BLOCK(Type, R, instance) uniform Type instance;
#define PPOM_BUFFER(Block, R, T, name) uniform highp Block name;
#define PPOM_COUNTER_BUFFER(Block, R, name)
#define PPOM_TEXTURE2D(name, R) uniform highp sampler2D name;
#define PPOM_GLES_DATA_WIDTH 2048u
PPOM_INLINE ivec2 ppomDataTexel(uint i) { return ivec2(int(i % PPOM_GLES_DATA_WIDTH), int(i / PPOM_GLES_DATA_WIDTH)); }
PPOM_INLINE float ppomLoad(highp sampler2D data, uint i) { return texelFetch(data, ppomDataTexel(i), 0).r; }
PPOM_INLINE uint ppomLoad(highp usampler2D data, uint i) { return texelFetch(data, ppomDataTexel(i), 0).r; }
#define PPOM_LOAD(buffer, i) ppomLoad((buffer), uint(i))
// Defined by the frame layer (ppom_frame.h, ppom_resources.h), used by the height reads below.
int ppomWrap(int i, int n, int mode);
int ppomWrapS();
int ppomWrapT();
// Texel (x, y) of level `level`, wrapped as the height map wraps.
PPOM_INLINE float ppomHeightTexel(highp sampler2D map, int x, int y, int level, ivec2 size)
{
    return texelFetch(map, ivec2(ppomWrap(x, size.x, ppomWrapS()), ppomWrap(y, size.y, ppomWrapT())), level).r;
}
// The bilinear sample of level `lod` at uv (the GL texture's LINEAR / LINEAR_MIPMAP_NEAREST).
PPOM_INLINE vec4 ppomHeightLod(highp sampler2D map, vec2 uv, float lod)
{
    int level = int(lod + 0.5f);
    ivec2 size = textureSize(map, level);
    vec2 p = uv * vec2(size) - PPOM_VEC2(0.5f);
    vec2 f = fract(p);
    ivec2 i = ivec2(floor(p));
    float h00 = ppomHeightTexel(map, i.x, i.y, level, size), h10 = ppomHeightTexel(map, i.x + 1, i.y, level, size);
    float h01 = ppomHeightTexel(map, i.x, i.y + 1, level, size), h11 = ppomHeightTexel(map, i.x + 1, i.y + 1, level, size);
    return vec4(mix(mix(h00, h10, f.x), mix(h01, h11, f.x), f.y), 0.0f, 0.0f, 1.0f);
}
// The 2x2 level-0 texels of a bilinear sample at uv in textureGather's order (0,1) (1,1) (1,0) (0,0).
PPOM_INLINE vec4 ppomHeightGather(highp sampler2D map, vec2 uv)
{
    ivec2 size = textureSize(map, 0);
    ivec2 i = ivec2(floor(uv * vec2(size) - PPOM_VEC2(0.5f)));
    return vec4(ppomHeightTexel(map, i.x, i.y + 1, 0, size), ppomHeightTexel(map, i.x + 1, i.y + 1, 0, size),
                ppomHeightTexel(map, i.x + 1, i.y, 0, size), ppomHeightTexel(map, i.x, i.y, 0, size));
}
#define PPOM_XY(v) (v).xy
#define PPOM_XYZ(v) (v).xyz
#define PPOM_MUL(M, v) ((M) * (v))
#define PPOM_ATOMIC_ADD(counters, i, n)
#if defined(PPOM_GLES_FILTERED_HEIGHTS)
// The four texels as level-0 samples at their centres, where the bilinear weights are exactly
// (1, 0, 0, 0): exact values, wrapped by the sampler as a gather is.
PPOM_INLINE vec4 ppomHeightCentres(highp sampler2D map, vec2 uv)
{
    vec2 size = vec2(textureSize(map, 0));
    vec2 c = (floor(uv * size - PPOM_VEC2(0.5f)) + PPOM_VEC2(0.5f)) / size, t = PPOM_VEC2(1.0f) / size;
    return vec4(textureLod(map, c + vec2(0.0f, t.y), 0.0f).r, textureLod(map, c + t, 0.0f).r,
                textureLod(map, c + vec2(t.x, 0.0f), 0.0f).r, textureLod(map, c, 0.0f).r);
}
#define PPOM_SAMPLE_LOD(tex, uv, lod) textureLod(tex, (uv), (lod))
#define PPOM_GATHER_RED(tex, uv) ppomHeightCentres(tex, (uv))
#else
#define PPOM_SAMPLE_LOD(tex, uv, lod) ppomHeightLod(tex, (uv), (lod))
#define PPOM_GATHER_RED(tex, uv) ppomHeightGather(tex, (uv))
#endif
#define PPOM_SAMPLE_GRAD(tex, uv, dx, dy) textureGrad(tex, (uv), (dx), (dy))
#define PPOM_TEXEL_FETCH(tex, p) texelFetch(tex, (p), 0)
#define PPOM_DDX(v) dFdx(v)
#define PPOM_DDY(v) dFdy(v)
#define PPOM_HELPER_INVOCATION false
#else  // GLSL
#define PPOM_CORE_BEGIN
#define PPOM_CORE_END
#define PPOM_INLINE
#define PPOM_OUT(T) out T
#define PPOM_INOUT(T) inout T
#define PPOM_VEC2(x) vec2(x)
#define PPOM_VEC3(x) vec3(x)
#define PPOM_VEC4(x) vec4(x)
#if defined(VULKAN) && !defined(PPOM_API_VULKAN)
#define PPOM_API_VULKAN 1
#endif
#if defined(PPOM_API_VULKAN)
#define PPOM_LAYOUT(R) set = PPOM_SET_##R, binding = PPOM_BINDING_##R
#define PPOM_VERTEX_INDEX gl_VertexIndex
#define PPOM_WINDOW_DEPTH(clip) ((clip).z / (clip).w)
#else
#define PPOM_API_GL 1
#define PPOM_LAYOUT(R) binding = PPOM_GL_##R
#define PPOM_VERTEX_INDEX gl_VertexID
#define PPOM_WINDOW_DEPTH(clip) (0.5f * (clip).z / (clip).w + 0.5f)
#endif
#define PPOM_PRECISE precise
#define PPOM_UNIFORM_BLOCK(Type, R, instance) layout(std140, PPOM_LAYOUT(R)) uniform Type##Block { Type instance; };
#define PPOM_BUFFER(Block, R, T, name) layout(std430, PPOM_LAYOUT(R)) readonly buffer Block { T name[]; };
#define PPOM_COUNTER_BUFFER(Block, R, name) layout(std430, PPOM_LAYOUT(R)) buffer Block { uint name[]; };
#define PPOM_TEXTURE2D(name, R) layout(PPOM_LAYOUT(R)) uniform sampler2D name;
#define PPOM_LOAD(buffer, i) (buffer)[i]
#define PPOM_XY(v) (v).xy
#define PPOM_XYZ(v) (v).xyz
#define PPOM_MUL(M, v) ((M) * (v))
#define PPOM_ATOMIC_ADD(counters, i, n) atomicAdd(counters[i], (n))
#define PPOM_ATOMIC_MIN(counters, i, n, original) original = atomicMin(counters[i], (n))
#define PPOM_SAMPLE_LOD(tex, uv, lod) textureLod(tex, (uv), (lod))
#define PPOM_GATHER_RED(tex, uv) textureGather(tex, (uv), 0)
#define PPOM_SAMPLE_GRAD(tex, uv, dx, dy) textureGrad(tex, (uv), (dx), (dy))
#define PPOM_TEXEL_FETCH(tex, p) texelFetch(tex, (p), 0)
#define PPOM_DDX(v) dFdx(v)
#define PPOM_DDY(v) dFdy(v)
#define PPOM_HELPER_INVOCATION gl_HelperInvocation
#endif

#endif
